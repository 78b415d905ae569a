"""The Whittle information of the sway spectrum, and the Cramer-Rao bound of a design.

Tools layer: imports NumPy and :mod:`.whittle_spectrum`; knows no study. The fit that
uses it is :mod:`.whittle` (whose module doc gives the likelihood and the information).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from .._checks import array, bounds, integer, names, real
from .whittle_spectrum import (
    LOG_PARAMETERS,
    PARAMETERS,
    SpectrumModel,
    _lowpass,
    body_constants,
    check_channel,
    check_parameters,
    check_taus,
)

__all__ = [
    "COMBINATIONS",
    "MIN_DURATION",
    "SingularInformationError",
    "WhittleBound",
    "whittle_crlb",
]

FloatArray = NDArray[np.float64]

COMBINATIONS = {"k+kp": ("k", "kp"), "b+kd": ("b", "kd")}
"""Sums reported beside the parameters: total stiffness K + Kp and damping B + Kd."""

MIN_DURATION = 5.0
"""Shortest trial (s): its periodogram must resolve the loop's sway below 1 Hz."""


class SingularInformationError(ValueError):
    """The Whittle information of the free parameters is singular: sway cannot tell them.

    Raised by :func:`whittle_crlb` and :func:`.whittle.fit_whittle`. It is the data's
    (or the design's) verdict, not a bad argument: the free parameters ``free`` cannot
    be told apart, and ``flat`` names those on which the spectrum does not depend at
    all (empty when the information is merely ill-conditioned, condition number
    > 1e14). A caller holds some of them fixed and fits again, or reports them "not
    identifiable".

    Parameters
    ----------
    message : str
        What is singular, naming the parameters.
    free : sequence of str
        The free parameters of the information.
    flat : sequence of str, default ()
        Those with a zero column (the spectrum does not depend on them).

    Attributes
    ----------
    free, flat : tuple of str
        As given.

    Examples
    --------
    >>> err = SingularInformationError("flat", ["k", "sd_n1"], ["sd_n1"])
    >>> isinstance(err, ValueError), err.free, err.flat
    (True, ('k', 'sd_n1'), ('sd_n1',))
    """

    def __init__(self, message: str, free: Sequence[str], flat: Sequence[str] = ()) -> None:
        super().__init__(message)
        self.free = tuple(str(n) for n in free)
        self.flat = tuple(str(n) for n in flat)


@dataclass(frozen=True)
class WhittleBound:
    """The Cramer-Rao bound (inverse Whittle information) at given parameters.

    Attributes
    ----------
    free : tuple of str
        The estimated parameters, the covariance's order.
    values : dict of str to float
        Every parameter, and each of :data:`COMBINATIONS`, where the bound is evaluated.
    covariance : ndarray, shape (len(free), len(free))
        Inverse Fisher information in the fitted coordinates: gains, tau, 1/wn in their
        units, the SDs as natural logarithms.
    se : dict of str to float
        Standard errors of the free parameters and the combinations (their units; an SD's
        by the delta method, sd * se(log sd)).
    relative_se : dict of str to float
        se / |value| (for an SD, se(log sd)); inf at a zero value.
    identifiable : dict of str to bool
        relative_se <= max_relative_se.
    max_relative_se : float
        The threshold.
    n_ordinates : int
        Periodogram ordinates the information sums over.

    Examples
    --------
    >>> p = dict(k=600.0, b=5.0, kp=100.0, ki=100.0, kd=200.0, tau=0.08, inv_omega_n=0.1,
    ...          sd_n1=0.0, sd_n2=0.0, sd_n3=15.0, sd_sensor=2e-5)
    >>> b = whittle_crlb(p, 100.0, {"m": 59.2, "h": 0.846, "inertia": 55.2}, [60.0],
    ...                  free=["k", "sd_n3"], noise_taus=[0.0, 0.0, 0.0])
    >>> b.free, sorted(b.se), b.identifiable["k"]
    (('k', 'sd_n3'), ['k', 'k+kp', 'sd_n3'], True)
    """

    free: tuple[str, ...]
    values: dict[str, float]
    covariance: FloatArray
    se: dict[str, float]
    relative_se: dict[str, float]
    identifiable: dict[str, bool]
    max_relative_se: float
    n_ordinates: int


class _Problem:
    """Transformations between a free-parameter vector and the full parameter mapping."""

    def __init__(
        self, values: dict[str, float], free: tuple[str, ...], log_names=LOG_PARAMETERS
    ) -> None:
        self.values, self.free = values, free
        self.log = np.array([n in log_names for n in free])

    def full(self, x: FloatArray) -> dict[str, float]:
        out = dict(self.values)
        natural = np.array(x, dtype=float)
        natural[self.log] = np.exp(natural[self.log])
        out.update(zip(self.free, natural, strict=True))
        return out

    def vector(self, values: Mapping[str, float]) -> FloatArray:
        v = np.array([values[n] for n in self.free], dtype=float)
        return np.where(self.log, np.log(np.maximum(v, 1e-300)), v)


def _information(model: SpectrumModel, problem: _Problem, x: FloatArray, counts: FloatArray):
    """Fisher information sum_f c_f dlogS dlogS^T, the derivatives in closed form."""
    s, ds = model.spectrum_and_gradient(problem.full(x), problem.free)
    g = ds / s
    return (g * counts) @ g.T


Z95 = 1.959963984540054  # the normal's 97.5 % quantile


def _wald95(bound: WhittleBound, log_names=LOG_PARAMETERS) -> dict[str, tuple[float, float]]:
    """Return 95 % Wald intervals of a bound's quantities at its values.

    An SD's (``log_names``) from its logarithm's, so positive; the others value +- 1.96 SE.
    """
    ci = {}
    for q, se in bound.se.items():
        value = bound.values[q]
        if q in log_names:
            r = bound.relative_se[q]
            with np.errstate(over="ignore"):  # an SD the data do not bound: (0, inf)
                ci[q] = (value * np.exp(-Z95 * r), value * np.exp(Z95 * r))
        else:
            ci[q] = (value - Z95 * se, value + Z95 * se)
    return ci


def _bound(values, free, covariance, max_relative_se, n_ordinates,
           log_names=LOG_PARAMETERS) -> WhittleBound:  # fmt: skip
    """Turn a covariance in fitted coordinates into SEs, relative SEs and flags."""
    values = dict(values)
    se, rel = {}, {}
    var = np.diag(covariance)
    for i, name in enumerate(free):
        s = float(np.sqrt(max(var[i], 0.0)))
        if name in log_names:
            se[name], rel[name] = values[name] * s, s
        else:
            se[name] = s
            rel[name] = s / abs(values[name]) if values[name] != 0 else np.inf
    for combo, parts in COMBINATIONS.items():
        values[combo] = sum(values[p] for p in parts)
        a = np.array([1.0 if n in parts else 0.0 for n in free])
        if a.any():
            s = float(np.sqrt(max(a @ covariance @ a, 0.0)))
            se[combo] = s
            rel[combo] = s / abs(values[combo]) if values[combo] != 0 else np.inf
    flags = {q: bool(r <= max_relative_se) for q, r in rel.items()}
    return WhittleBound(tuple(free), values, covariance, se, rel, flags, max_relative_se,
                        n_ordinates)  # fmt: skip


def _band(fs: float, lowpass, band: tuple[float, float] | None) -> tuple[float, float]:
    if band is not None:
        low, high = bounds("band", band, minimum=0)
        return low, min(high, fs / 2)
    return 0.0, fs / 2 if lowpass is None else min(fs / 2, 2.0 * lowpass[0])


def _ordinates(n: int, fs: float, band: tuple[float, float], skip: int = 0) -> FloatArray:
    """Frequencies f_j = j fs / n, skip < j < n / 2, inside the band (the differenced length)."""
    f = np.arange(1, (n - 1) // 2 + 1) * fs / n
    return f[(f > band[0]) & (f <= band[1]) & (np.arange(f.size) >= skip)]


def _setup(fs, body, noise_taus, lowpass, filter_rate, n_alias, derivative_n, free, max_rel,
           channel="lean", known=PARAMETERS):  # fmt: skip
    fs = real("fs", fs, minimum=0, strict=True)
    mgh, inertia = body_constants(body)
    rate = None if filter_rate is None else real("filter_rate", filter_rate, minimum=0, strict=True)
    const = dict(fs=fs, mgh=mgh, inertia=inertia, noise_taus=check_taus(noise_taus),
                 lowpass=_lowpass(lowpass), filter_rate=rate,
                 n_alias=integer("n_alias", n_alias, minimum=0),
                 derivative_n=real("derivative_n", derivative_n, minimum=0, strict=True,
                                   allow_inf=True), channel=check_channel(channel))  # fmt: skip
    free = names("free", free)
    bad = [n for n in free if n not in known]
    if bad or not free or len(set(free)) != len(free):
        raise ValueError(f"free must be distinct names among {list(known)}; got {free!r}")
    return const, free, real("max_relative_se", max_rel, minimum=0, strict=True)


def _check_trial(name: str, i: int, x: FloatArray, fs: float, caller: str) -> None:
    """Refuse trial ``name[i]`` shorter than :data:`MIN_DURATION` or constant."""
    need = int(np.ceil(MIN_DURATION * fs - 1e-9))
    if x.size < need:
        raise ValueError(
            f"{name}[{i}] has {x.size} samples ({x.size / fs:g} s at {fs:g} Hz); "
            f"{caller} needs at least {need} (MIN_DURATION = {MIN_DURATION:g} s: the "
            "periodogram must resolve the sway below 1 Hz)"
        )
    if np.ptp(x) == 0:
        raise ValueError(f"{name}[{i}] is constant: no sway to fit")


def whittle_crlb(
    params: Mapping[str, float],
    fs: float,
    body: Any,
    durations: Sequence[float],
    n_trials: int = 1,
    *,
    free: Sequence[str],
    noise_taus: Sequence[float],
    lowpass: Mapping[str, Any] | None = None,
    filter_rate: float | None = None,
    band: tuple[float, float] | None = None,
    n_alias: int = 3,
    derivative_n: float = np.inf,
    max_relative_se: float = 0.3,
    channel: str = "lean",
    skip_lowest: int = 0,
) -> WhittleBound:
    """Return the Cramer-Rao bound of a design: trials of given durations, no data.

    F = n_trials sum_trials sum_j grad log S(f_j) grad log S(f_j)^T over each trial's
    ordinates f_j = j / T in the band (the module doc); the bound is F^-1.

    Parameters
    ----------
    params : mapping of str to float
        Every parameter (:data:`~.whittle_spectrum.PARAMETERS`): the truth of the design.
    fs : float
        Sampling rate (Hz).
    body : Anthropometry or mapping
        m, h, inertia (m g h > 0).
    durations : sequence of float
        Each trial's length (s), >= :data:`MIN_DURATION`.
    n_trials : int, default 1
        Repeats of the whole list of durations.
    free : sequence of str
        The estimated parameters; the others are known.
    noise_taus, lowpass, filter_rate, n_alias, derivative_n
        As :func:`~.whittle_spectrum.sway_spectrum`.
    band : (low, high) or None
        The fitted band (Hz); None the module doc's default.
    max_relative_se : float, default 0.3
        Relative SE above which a quantity is "not identifiable".
    channel : {"lean", "torque"}, default "lean"
        The recorded channel (:func:`~.whittle_spectrum.sway_spectrum`): the lean, or the
        ankle torque (N m, m g COP), whose ``params['sd_sensor']`` is in N m.
    skip_lowest : int, default 0
        The lowest ordinates of each trial left out, as
        :func:`~.whittle.fit_whittle`'s.

    Returns
    -------
    WhittleBound

    Raises
    ------
    ValueError or TypeError
        Naming the argument (as :func:`fit_whittle`).
    SingularInformationError
        A singular information (a ValueError): it names the free parameters the
        design cannot tell apart, and carries them (``free``, ``flat``).

    Examples
    --------
    >>> p = dict(k=600.0, b=5.0, kp=100.0, ki=100.0, kd=200.0, tau=0.08, inv_omega_n=0.1,
    ...          sd_n1=0.0, sd_n2=0.0, sd_n3=15.0, sd_sensor=2e-5)
    >>> b = whittle_crlb(p, 100.0, {"m": 59.2, "h": 0.846, "inertia": 55.2}, [300.0] * 5,
    ...                  free=["k", "b", "kp", "ki", "kd", "sd_n3", "sd_sensor"],
    ...                  noise_taus=[0.0, 0.0, 0.0], lowpass={"cutoff_hz": 10.0})
    >>> 0.005 < b.relative_se["k+kp"] < 0.02, b.identifiable["b"]
    (True, False)
    """
    values = check_parameters("params", params)
    const, free, max_rel = _setup(fs, body, noise_taus, lowpass, filter_rate, n_alias,
                                  derivative_n, free, max_relative_se, channel)  # fmt: skip
    f, counts, reps = _design(const, durations, n_trials, band, skip_lowest)
    for name in free:
        if name in LOG_PARAMETERS and values[name] <= 0:
            raise ValueError(f"params['{name}'] must be > 0 to be free (fitted as its log)")
    model = SpectrumModel(f, **const)  # const: every argument of the model but f
    problem = _Problem(values, free)
    info = _information(model, problem, problem.vector(values), counts * float(reps))
    return _bound(values, free, _inverse(info, free), max_rel, int(counts.sum() * reps))


def _design(const, durations, n_trials, band, skip_lowest):
    """Return a design's ordinates: (frequencies, count per trial set, repeats), checked."""
    durations = np.atleast_1d(array("durations", durations, ndim=(0, 1), minimum=0, strict=True))
    if durations.min() < MIN_DURATION:
        raise ValueError(f"every value of durations must be >= {MIN_DURATION} s")
    reps = integer("n_trials", n_trials, minimum=1)
    skip = integer("skip_lowest", skip_lowest, minimum=0)
    fband = _band(const["fs"], const["lowpass"], band)
    f, counts = np.unique(
        np.concatenate([_ordinates(int(round(t * const["fs"])) - 1, const["fs"], fband, skip)
                        for t in durations]), return_counts=True)  # fmt: skip
    return f, counts, reps


def _inverse(info: FloatArray, free: tuple[str, ...]) -> FloatArray:
    scale = np.sqrt(np.abs(np.diag(info)))
    if np.any(scale == 0):
        flat = [n for n, s in zip(free, scale, strict=True) if s == 0]
        raise SingularInformationError(
            f"the sway spectrum does not depend on the free parameters {flat}", free, flat
        )
    corr = info / np.outer(scale, scale)
    if np.linalg.cond(corr) > 1e14:
        raise SingularInformationError(
            f"the free parameters {list(free)} cannot be told apart (singular information): "
            "hold some fixed",
            free,
        )
    return np.linalg.inv(corr) / np.outer(scale, scale)
