"""A spectral maximum-likelihood (Whittle) fit of the whole delayed-PID loop from sway.

Tools layer: imports NumPy, SciPy and :mod:`.whittle_spectrum`; knows no study.

Each trial of recorded lean x (rad, n samples at fs; or of ankle torque, N m, with
``channel="torque"``, whose spectrum :mod:`.whittle_spectrum` gives) has its mean
removed, is tapered by a Tukey window w (``taper``, the fraction tapered: 0.2 by
default) and its one-sided periodogram taken::

    I(f_j) = 2 |sum_t w_t x_t e^{-2 pi i j t / n}|^2 / (fs sum_t w_t^2),   f_j = j fs / n

for 0 < j < n / 2 (f = 0 and the Nyquist ordinate are dropped). The taper matters: the
untapered periodogram's leakage from the sway's peak (0.1-1 Hz) swamps the weak ends of
the spectrum, the integral action's low-frequency dip and the sensor-noise floor, and
biases the fit there by many SEs. With ``difference`` the lean is first differenced,
which multiplies its spectrum by D(f) = 4 sin^2(pi f / fs); by default D = 1. The
ordinates are asymptotically independent exponentials of mean D(f) S(f), S the model's
spectrum (:func:`~.whittle_spectrum.sway_spectrum`), so the Whittle negative
log-likelihood over every trial's ordinates in the band is::

    -l(theta) = sum_trials sum_j [log S_D(f_j) + I(f_j) / S_D(f_j)],   S_D = D S

and its expected (Fisher) information is, per ordinate (one-sided, so the "1/2 sum over
+-f" of the two-sided form)::

    F_ij = sum_trials sum_j d log S(f_j)/d theta_i  d log S(f_j)/d theta_j

with the derivatives of log S in closed form (of the model, never of the data:
:meth:`.SpectrumModel.spectrum_and_gradient`); the likelihood's gradient,
sum_j (1 - I_j / S_D(f_j)) d log S(f_j) / d theta, uses the same derivatives:
the same F at a design's frequencies gives its Cramer-Rao bound without data
(:func:`.whittle_bound.whittle_crlb`). The fit divides the information by the taper's
variance inflation n sum w^4 / (sum w^2)^2 (1.12 at 0.2). For speed the fit pools the
ordinates in bins of relative width ``bin_width`` (log-spaced; a bin holding one
frequency, as below 1 / (bin_width T), is exact)::

    sum_{j in b} [log S_D(f_j) + I_j / S_D(f_j)] ~ c_b log S_D(f_b) + (sum I_j) / S_D(f_b)

an error of order bin_width^2 in the log-spectrum's curvature.

The band is (0, f_max]: f_max = fs / 2 without a filter, and min(fs / 2, 2 cutoff) with
one. Above twice the cutoff the zero-phase 4th-order filter's weight is below 10^-4 and
the recorded spectrum is the sensor noise alone, whose level the band's top already
fixes; the ordinates there say nothing more of the loop.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.signal.windows import tukey

from .._checks import integer, real, trials
from .whittle_bound import (
    WhittleBound,
    _band,
    _check_trial,
    _information,
    _Problem,
    _setup,
)
from .whittle_score import whittle_score
from .whittle_search import limits, result, search
from .whittle_spectrum import LOG_PARAMETERS, PARAMETERS, SpectrumModel, check_parameters

__all__ = ["DEFAULT_BOUNDS", "DEFAULT_START", "TORQUE_SENSOR", "WhittleFit", "fit_whittle"]

FloatArray = NDArray[np.float64]

DEFAULT_START = dict(k=600.0, b=5.0, kp=100.0, ki=100.0, kd=200.0, tau=0.08, inv_omega_n=0.1,
                     sd_n1=0.005, sd_n2=4.5, sd_n3=0.2, sd_sensor=1e-5)  # fmt: skip
"""Masani et al.'s average loop and the cohort's noise SDs: the first start."""

DEFAULT_BOUNDS = dict(k=(0.0, 3000.0), b=(0.0, 500.0), kp=(0.0, 2000.0), ki=(0.0, 2000.0),
                      kd=(0.0, 1000.0), tau=(0.005, 0.3), inv_omega_n=(0.02, 0.5),
                      sd_n1=(1e-9, 1.0), sd_n2=(1e-6, 1e3), sd_n3=(1e-6, 1e3),
                      sd_sensor=(1e-9, 1e-1))  # fmt: skip
"""Bounds of each parameter (the config's gain grid, 0..1000 N m/rad, widened)."""

TORQUE_SENSOR = dict(start=0.05, bounds=(1e-6, 1e3))
"""The torque channel's ``sd_sensor`` (N m per sample): its first start (0.1 mm of COP
times m g of 50 kg, about 0.05 N m) and its bounds, in place of the lean's (rad)."""


@dataclass(frozen=True)
class WhittleFit:
    """A Whittle fit: estimates, Cramer-Rao SEs at them, 95 % intervals, the starts.

    Attributes
    ----------
    estimates : dict of str to float
        Every parameter (the fixed ones at their given values) and the combinations.
    bound : WhittleBound
        The information at the estimate: ``bound.se``, ``bound.identifiable``.
    ci95 : dict of str to tuple of float
        95 % Wald intervals of the free parameters and combinations (an SD's from its
        logarithm's, so positive).
    log_likelihood : float
        The Whittle log-likelihood at the estimate (ordinates of the band).
    starts : tuple of dict
        Each start's values ``start``, its end's ``log_likelihood``, ``converged`` and
        the optimiser's ``message``, in the order run.
    converged : bool
        The best start's optimiser converged.
    at_bound : tuple of str
        Free parameters estimated at a bound (their SE is not a valid interval).

    Examples
    --------
    >>> rng = np.random.default_rng(1)
    >>> fit = fit_whittle([1e-3 * rng.standard_normal(1000)], 100.0,
    ...                   {"m": 59.2, "h": 0.846, "inertia": 55.2}, noise_taus=[0, 0, 0],
    ...                   fixed={k: v for k, v in DEFAULT_START.items() if k[:2] != "sd"}
    ...                   | {"sd_n1": 0.0, "sd_n2": 0.0}, n_starts=1)
    >>> fit.bound.free, list(fit.table().columns[:3])
    (('sd_n3', 'sd_sensor'), ['quantity', 'estimate', 'se'])
    """

    estimates: dict[str, float]
    bound: WhittleBound
    ci95: dict[str, tuple[float, float]]
    log_likelihood: float
    starts: tuple[dict[str, Any], ...]
    converged: bool
    at_bound: tuple[str, ...] = field(default=())

    def table(self) -> Any:
        """Return a tidy table: one row per free parameter and combination.

        Columns ``quantity``, ``estimate``, ``se``, ``ci_low``, ``ci_high``,
        ``relative_se`` and ``status``: "identified", or "not identifiable" (relative SE
        above the threshold), whose estimate and interval are NaN, not printed bare.
        """
        import pandas as pd

        rows = []
        for q in self.bound.se:
            ok = self.bound.identifiable[q]
            low, high = self.ci95[q]
            rows.append({
                "quantity": q,
                "estimate": self.estimates[q] if ok else np.nan,
                "se": self.bound.se[q],
                "ci_low": low if ok else np.nan,
                "ci_high": high if ok else np.nan,
                "relative_se": self.bound.relative_se[q],
                "status": "identified" if ok else "not identifiable",
            })  # fmt: skip
        return pd.DataFrame(rows)


def _periodograms(
    thetas: list[FloatArray], fs: float, band, taper: float, difference: bool, skip: int = 0
):
    """Return the ordinates in the band, the periodogram and the taper's inflation.

    The tapered periodogram of each trial (differenced if asked), its lowest ``skip``
    ordinates left out; the inflation is n sum w^4 / (sum w^2)^2, the mean over the
    trials.
    """
    fr, pr, inflation = [], [], []
    for x in thetas:
        dx = np.diff(x) if difference else x
        n = dx.size
        w = tukey(n, taper) if taper > 0 else np.ones(n)
        f = np.arange(1, (n - 1) // 2 + 1) * fs / n
        ok = (f > band[0]) & (f <= band[1]) & (np.arange(f.size) >= skip)
        spec = 2.0 * np.abs(np.fft.rfft(w * (dx - dx.mean()))[1 : (n - 1) // 2 + 1]) ** 2
        fr.append(f[ok])
        pr.append(spec[ok] / (fs * np.sum(w * w)))
        inflation.append(n * np.sum(w**4) / np.sum(w * w) ** 2)
    return np.concatenate(fr), np.concatenate(pr), float(np.mean(inflation))


def _bins(f: FloatArray, p: FloatArray, width: float):
    """Pool ordinates in log-spaced bins: (mean frequency, count, sum of I) per bin."""
    if width == 0:
        fu, idx, counts = np.unique(f, return_inverse=True, return_counts=True)
        return fu, counts.astype(float), np.bincount(idx, p)
    idx = np.floor(np.log(f / f.min()) / np.log1p(width)).astype(int)
    _, idx = np.unique(idx, return_inverse=True)
    counts = np.bincount(idx).astype(float)
    return np.bincount(idx, f) / counts, counts, np.bincount(idx, p)


def fit_whittle(
    thetas: Sequence[ArrayLike],
    fs: float,
    body: Any,
    *,
    noise_taus: Sequence[float],
    fixed: Mapping[str, float] | None = None,
    start: Mapping[str, float] | None = None,
    bounds: Mapping[str, tuple[float, float]] | None = None,
    n_starts: int = 4,
    lowpass: Mapping[str, Any] | None = None,
    filter_rate: float | None = None,
    band: tuple[float, float] | None = None,
    bin_width: float = 0.02,
    taper: float = 0.2,
    difference: bool = False,
    n_alias: int = 3,
    derivative_n: float = np.inf,
    max_relative_se: float = 0.3,
    seed: int = 0,
    channel: str = "lean",
    skip_lowest: int = 0,
) -> WhittleFit:
    """Fit the loop's gains, delay, NMS filter and noise levels to sway trials by Whittle.

    Minimises the Whittle negative log-likelihood (the module doc) by L-BFGS-B
    (:func:`scipy.optimize.minimize`) on the free parameters, the SDs as logarithms,
    from ``n_starts`` starts: ``start`` first, then draws uniform within ``bounds`` (the
    SDs log-uniform), seeded. At each start the noise SDs are rescaled together to the
    data's power; each start's end is refined by Fisher scoring (Newton steps with the
    expected information, within the bounds), which L-BFGS-B's stop on the loop's flat
    ridges needs. The likelihood's gradient and information are in closed form
    (:meth:`~.whittle_spectrum.SpectrumModel.spectrum_and_gradient`). SEs and intervals
    come from the Whittle information at the best estimate (:class:`WhittleBound`).

    Parameters
    ----------
    thetas : sequence of array_like
        Trials of the recorded channel at fs, each >= :data:`MIN_DURATION` s, not
        constant: lean (rad), or with ``channel="torque"`` the ankle torque (N m; from a
        force plate m g COP).
    fs : float
        Sampling rate (Hz).
    body : Anthropometry or mapping
        m (kg), h (m), inertia (kg m^2); m g h > 0.
    noise_taus : sequence of 3 float
        The noises' time constants (s), 0 for white (:mod:`.whittle_spectrum`).
    fixed : mapping of str to float, optional
        Parameters held at these values; the others are estimated. An SD held at 0
        removes that noise.
    start : mapping of str to float, optional
        The first start's free values (defaults :data:`DEFAULT_START`).
    bounds : mapping of str to (low, high), optional
        Bounds replacing :data:`DEFAULT_BOUNDS`' entries.
    n_starts : int, default 4
        Starts run; the best log-likelihood wins.
    lowpass, filter_rate, n_alias, derivative_n
        The lab's filter and the model, as :func:`~.whittle_spectrum.sway_spectrum`.
    band : (low, high) or None
        Fitted band (Hz); None the module doc's default.
    bin_width : float, default 0.02
        Relative width of the pooling bins; 0 fits every ordinate.
    taper : float, default 0.2
        The Tukey taper's tapered fraction (0 none, 1 Hann), applied to each trial: it
        stops the leakage of the sway's peak into the weak ends of the spectrum (the
        integral action's low-frequency dip, the sensor floor). The information is
        divided by its variance inflation n sum w^4 / (sum w^2)^2 (1.12 at 0.2).
    difference : bool, default False
        Fit the first-differenced lean (spectrum D(f) S(f), the module doc).
    max_relative_se : float, default 0.3
        Relative SE above which a quantity is flagged "not identifiable".
    seed : int, default 0
        Seed of the random starts.
    channel : {"lean", "torque"}, default "lean"
        The recorded channel (:func:`~.whittle_spectrum.sway_spectrum`): the torque's
        spectrum is |m g h + I (2 pi f)^2|^2 times the lean's before the filter and the
        sampling, and its ``sd_sensor`` is in N m (start and bounds
        :data:`TORQUE_SENSOR` unless given).
    skip_lowest : int, default 0
        The lowest ordinates of each trial left out (f_j, j = 1..skip_lowest). The
        tapered, mean-removed periodogram's first ordinates are biased where the
        spectrum rises steeply from 0 (the integral action's dip, S ~ f^2): their
        expectation is S smoothed by the taper's window, above S(f_j). Under white
        torque noise (5 x 300 s, the default taper) that biases Ki by -0.5 SE and its
        95 % intervals cover 0.91; 1 gives -0.13 SE (0.945) and 2 -0.05 SE (0.95), at
        5 and 8 % on Ki's SE. Under slow (100 s) sensory and motor noise the lowest
        ordinates carry the noises apart (2 costs 47 % on K + Kp's SE) and Ki is not
        biased (0.00 SE, 0.94): keep 0 there. Give the same to
        :func:`~.whittle_bound.whittle_crlb` for the design's bound.

    Returns
    -------
    WhittleFit

    Raises
    ------
    ValueError or TypeError
        Naming the argument: NaN in a trial, a trial shorter than MIN_DURATION or
        constant (no sway), a body with m g h <= 0, unknown parameter names, a start
        outside its bounds, an unknown channel.
    SingularInformationError
        The information at the estimate is singular (a ValueError with ``free``, ``flat``).

    See Also
    --------
    quietstance.identification.whittle_bound.whittle_crlb : the bound of a design, no data.
    quietstance.identification.controller.fit_delayed_pid : regression from lean and torque.
    quietstance.identification.whittle_joint.fit_whittle_joint : lean and torque together.

    Examples
    --------
    >>> from quietstance.identification.whittle_spectrum import sway_spectrum
    >>> rng = np.random.default_rng(0)
    >>> truth = dict(DEFAULT_START, sd_n1=0.0, sd_n2=0.0, sd_n3=15.0, sd_sensor=2e-5)
    >>> body = {"m": 59.2, "h": 0.846, "inertia": 55.2}
    >>> fit = fit_whittle([0.001 * rng.standard_normal(6000)], 100.0, body,
    ...                   noise_taus=[0, 0, 0], fixed={k: truth[k] for k in
    ...                   ("b", "ki", "kd", "tau", "inv_omega_n", "sd_n1", "sd_n2")},
    ...                   n_starts=1)
    >>> sorted(fit.bound.free)
    ['k', 'kp', 'sd_n3', 'sd_sensor']
    """
    fixed_values = check_parameters("fixed", fixed or {}, complete=False)
    free = tuple(n for n in PARAMETERS if n not in fixed_values)
    if not free:
        raise ValueError("fixed holds every parameter: nothing to fit")
    const, free, max_rel = _setup(fs, body, noise_taus, lowpass, filter_rate, n_alias,
                                  derivative_n, free, max_relative_se, channel)  # fmt: skip
    fs = const["fs"]
    data = trials("thetas", thetas)
    for i, x in enumerate(data):
        _check_trial("thetas", i, x, fs, "fit_whittle")
    lim = dict(DEFAULT_BOUNDS)
    first = dict(DEFAULT_START)
    if const["channel"] == "torque":
        lim["sd_sensor"], first["sd_sensor"] = TORQUE_SENSOR["bounds"], TORQUE_SENSOR["start"]
    limits(lim, first, free, bounds, PARAMETERS, start,
           lambda name, v: check_parameters(name, v, complete=False))  # fmt: skip
    width = real("bin_width", bin_width, minimum=0)
    fband = _band(fs, const["lowpass"], band)
    tp = real("taper", taper, minimum=0, maximum=1)
    skip = integer("skip_lowest", skip_lowest, minimum=0)
    f, p, inflation = _periodograms(data, fs, fband, tp, bool(difference), skip)
    if f.size == 0:
        raise ValueError(f"no periodogram ordinate lies in the band {fband} Hz")
    f, counts, power = _bins(f, p, width)
    model = SpectrumModel(f, **const)  # const: every argument of the model but f
    diff = 4.0 * np.sin(np.pi * f / fs) ** 2 if difference else np.ones_like(f)
    level = power / (counts * diff)  # the lean's own periodogram, per bin
    problem = _Problem({**first, **fixed_values}, free)
    base = np.array([problem.values[n] for n in PARAMETERS])
    which = np.array([PARAMETERS.index(n) for n in free], dtype=np.int64)
    logs = which[problem.log]

    def scored(x: FloatArray, info: bool = False):
        """-l, its gradient and (with ``info``) its expected Hessian F, at x."""
        theta = base.copy()
        theta[which] = x
        theta[logs] = np.exp(theta[logs])
        s, ds = model.evaluate(theta, which)
        return whittle_score(s, ds, counts, power, diff, info)

    zlo = problem.vector({n: lim[n][0] for n in free})
    zhi = problem.vector({n: lim[n][1] for n in free})
    runs = search(scored, problem, first, zlo, zhi, n_starts, seed,
                  lambda x0: _rescaled(model, problem, x0, level, zlo, zhi))  # fmt: skip
    return WhittleFit(*result(problem, runs,
                              lambda x: _information(model, problem, x, counts) / inflation,
                              max_rel, int(counts.sum()), zlo, zhi, LOG_PARAMETERS))  # fmt: skip


def _rescaled(model, problem, x0, level, zlo, zhi) -> FloatArray:
    """Scale the free noise SDs of start x0 together so the model's power matches the data's."""
    noise = [i for i, n in enumerate(problem.free) if n in ("sd_n1", "sd_n2", "sd_n3")]
    x = x0.copy()
    if "sd_sensor" in problem.free:
        i = problem.free.index("sd_sensor")
        x[i] = _sensor_start(level / model.post, model.fs, zlo[i], zhi[i])
    if noise:
        p = problem.full(x)
        low = slice(0, max(1, level.size // 2))
        ratio = level[low].sum() / model.spectrum(p)[low].sum()
        x[noise] = np.clip(x[noise] + 0.5 * np.log(ratio), zlo[noise], zhi[noise])
    return x


def _sensor_start(level: FloatArray, fs: float, lo: float, hi: float) -> float:
    """Return the log sensor SD whose white floor 2 sd^2 / fs is the top 5 % of ``level``."""
    top = level[-max(1, level.size // 20) :].mean()
    return float(np.clip(0.5 * np.log(top * fs / 2), lo, hi))
