"""A joint Whittle fit of lean and ankle torque: the loop from their 2 x 2 spectral matrix.

Tools layer: imports NumPy and the Whittle modules; knows no study. The univariate fit,
whose likelihood and search this one shares, is :mod:`.whittle`.

A laser (or motion capture) records the lean x = theta + e_x (rad) and a force plate
the ankle torque y = T + e_y (N m, m g COP), with independent white sensor noises of SD
``sd_sensor`` (rad) and ``sd_torque`` (N m) per sample. For a rigid inverted pendulum
T = (m g h - I s^2) theta, so the two channels are one signal seen twice. With
P(g) = m g h + I (2 pi g)^2, real on s = j 2 pi g, the recorded one-sided spectral
matrix at 0 < f < fs / 2 is (:mod:`.whittle_spectrum` gives the alias sum, the lab's
filter weight W, the same on both channels, and S_theta)::

    S_xx = 2 sum_k W_k S_theta,k + 2 sd_sensor^2 / fs
    S_xy = 2 sum_k W_k P_k S_theta,k
    S_yy = 2 sum_k W_k P_k^2 S_theta,k + 2 sd_torque^2 / fs

(a filter run after sampling multiplies all three, the sensor terms included). Without
the sensor noises (and the aliases' differing P_k) the matrix has rank one: where both
channels stand above their sensor floors, the torque repeats the lean and adds nothing
on the loop; what the second channel adds is where one of them sinks into its sensor
noise (the lean above 2-3 Hz, where P lifts the torque by (I w^2)^2) and the telling
of each sensor's floor from the loop's own spectrum. Both sensor SDs must be > 0: at 0
the matrix is singular.

The fit works on the torque turned into a lean, y~ = y / P, by the DFT of each whole
(mirrored) trial (:mod:`.whittle_joint_data`), and on S~ = D S D, D = diag(1, 1 / P(f)):
the likelihood of each ordinate is the same, but the taper and the bins then act on
one signal twice, where on y itself they would break the rank one (w T - P (w theta) =
I (2 w' theta' + w'' theta), and P changes within a bin) and the sensor SDs would
absorb it. The fit refuses torques that are not the lean's (units, sign, lag).

The Whittle negative log-likelihood of the periodogram matrices I_j (2 X_j conj(Y_j) /
(fs sum w^2) of the tapered trials, of which only Re I_xy enters: S is real) is::

    -l = sum_j [log det S(f_j) + tr(S(f_j)^-1 I_j)]
       = sum_j [log det S + (S_yy I_xx + S_xx I_yy - 2 S_xy Re I_xy) / det S]

its gradient sum_j tr[(S^-1 - S^-1 I_j S^-1) dS] and its expected (Fisher) information
per ordinate tr(S^-1 dS_a S^-1 dS_b), which reduces to the univariate fit's
dlog S_a dlog S_b for one channel. The ordinates are pooled in bins, the taper's
inflation divides the information, and the search is the univariate fit's (multi-start
L-BFGS-B, then Fisher scoring: :mod:`.whittle_search`).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._checks import integer, real, trials
from .whittle import (
    DEFAULT_BOUNDS,
    DEFAULT_START,
    TORQUE_SENSOR,
    WhittleFit,
    _bins,
    _rescaled,
    _sensor_start,
)
from .whittle_bound import (
    WhittleBound,
    _band,
    _bound,
    _check_trial,
    _design,
    _inverse,
    _Problem,
    _setup,
)
from .whittle_joint_data import _check_pairing, _periodogram_matrices, pendulum_factor
from .whittle_search import limits, result, search
from .whittle_spectrum import CROSS, LOG_PARAMETERS, PARAMETERS, SpectrumModel, check_parameters

__all__ = ["JOINT_PARAMETERS", "fit_whittle_joint", "whittle_crlb_joint"]

FloatArray = NDArray[np.float64]

JOINT_PARAMETERS = (*PARAMETERS, "sd_torque")
"""The joint fit's parameters: the sway spectrum's (``sd_sensor`` the lean's, rad) and the
torque sensor's white noise SD per sample, ``sd_torque`` (N m)."""

_LOG = (*LOG_PARAMETERS, "sd_torque")
_SENSOR, _TORQUE = PARAMETERS.index("sd_sensor"), len(PARAMETERS)


class _JointModel:
    """The three spectra S_xx, S_xy, S_yy at fixed frequencies, and their derivatives."""

    def __init__(self, f: FloatArray, **const: Any) -> None:
        const = dict(const, channel="lean")
        self.lean = SpectrumModel(f, **const)
        self.torque = SpectrumModel(f, **dict(const, channel="torque"))
        self.cross = SpectrumModel(f, **dict(const, channel=CROSS))
        self.fs, self.post = self.lean.fs, self.lean.post
        # the torque as a lean (module doc): y / P, P = m g h + I (2 pi f)^2 at f
        inv_p = 1.0 / pendulum_factor(f, const["mgh"], const["inertia"])
        self.scale = np.array([np.ones_like(f), inv_p, inv_p * inv_p])

    def evaluate(self, theta: FloatArray, which: NDArray[np.int64]):
        """Return the (3, n_f) spectra xx, xy, yy and their (3, len(which), n_f) derivatives.

        ``theta`` holds :data:`JOINT_PARAMETERS`, ``which`` the indices of those the
        derivatives are by (the SDs by their logarithm).
        """
        none = np.int64(-1)  # the kernel's derivative by no parameter: 0
        lean_t, torque_t, cross_t = (theta[:_TORQUE].copy() for _ in range(3))
        torque_t[_SENSOR], cross_t[_SENSOR] = theta[_TORQUE], 0.0
        lean_w = np.where(which == _TORQUE, none, which)
        torque_w = np.where(which == _SENSOR, none, np.where(which == _TORQUE, _SENSOR, which))
        cross_w = np.where(which >= _SENSOR, none, which)
        parts = [self.lean.evaluate(lean_t, lean_w), self.cross.evaluate(cross_t, cross_w),
                 self.torque.evaluate(torque_t, torque_w)]  # fmt: skip
        spec, ds = np.array([p[0] for p in parts]), np.array([p[1] for p in parts])
        return spec * self.scale, ds * self.scale[:, None, :]


def _joint_score(spec, ds, counts, sums, info=False):
    """-l, its gradient and (``info``) F of the binned periodogram matrices (module doc).

    ``sums`` (3, n_f): each bin's sums of I_xx, Re I_xy, I_yy. A matrix not positive
    definite gives -l = 1e30 and a zero gradient.
    """
    a, c, d = spec
    det = a * d - c * c
    n_d = ds.shape[1]
    if not (np.all(np.isfinite(det)) and np.all(det > 0) and np.all(a > 0)):
        return 1e30, np.zeros(n_d), np.zeros((n_d, n_d))
    m11, m12, m22 = d / det, -c / det, a / det
    xx, xy, yy = sums
    value = float(np.sum(counts * np.log(det) + m11 * xx + 2 * m12 * xy + m22 * yy))
    r11 = m11 * m11 * xx + 2 * m11 * m12 * xy + m12 * m12 * yy  # S^-1 I S^-1
    r12 = m11 * m12 * xx + (m11 * m22 + m12 * m12) * xy + m12 * m22 * yy
    r22 = m12 * m12 * xx + 2 * m12 * m22 * xy + m22 * m22 * yy
    da, dc, dd = ds
    grad = da @ (counts * m11 - r11) + 2 * (dc @ (counts * m12 - r12)) + dd @ (counts * m22 - r22)
    fisher = np.zeros((n_d, n_d))
    if info:  # tr(X_a X_b), X = S^-1 dS
        x11, x12 = m11 * da + m12 * dc, m11 * dc + m12 * dd
        x21, x22 = m12 * da + m22 * dc, m12 * dc + m22 * dd
        fisher = (counts * x11) @ x11.T + (counts * x12) @ x21.T
        fisher += (counts * x21) @ x12.T + (counts * x22) @ x22.T
    return value, grad, fisher


def _check_values(name: str, values: Any, complete: bool) -> dict[str, float]:
    """``values`` (a mapping of :data:`JOINT_PARAMETERS`) as floats, checked."""
    rest = dict(values) if isinstance(values, Mapping) else values
    unknown = sorted(set(rest) - set(JOINT_PARAMETERS)) if isinstance(rest, dict) else []
    if unknown:
        raise ValueError(
            f"{name} has unknown parameters {unknown}; known: {list(JOINT_PARAMETERS)}"
        )
    torque = rest.pop("sd_torque", None) if isinstance(rest, dict) else None
    out = check_parameters(name, rest, complete=complete)
    if torque is not None:
        out["sd_torque"] = real(f"{name}['sd_torque']", torque, minimum=0)
    elif complete:
        raise ValueError(f"{name} lacks 'sd_torque' (the torque sensor's SD per sample, N m)")
    for sensor in ("sd_sensor", "sd_torque"):
        if out.get(sensor, 1.0) <= 0:
            raise ValueError(
                f"{name}['{sensor}'] must be > 0: without a sensor's noise the lean and the "
                "torque are one signal and their spectral matrix is singular"
            )
    return out


def _information(model, problem, x, counts):
    """Return the joint Fisher information at x: sum_f c_f tr(S^-1 dS_a S^-1 dS_b)."""
    theta, which = _theta(problem, x)
    spec, ds = model.evaluate(theta, which)
    return _joint_score(spec, ds, counts, np.zeros_like(spec), info=True)[2]


def _theta(problem, x):
    """Return :data:`JOINT_PARAMETERS`' vector at free values x, and the free indices."""
    values = problem.full(x)
    theta = np.array([values[n] for n in JOINT_PARAMETERS])
    return theta, np.array([JOINT_PARAMETERS.index(n) for n in problem.free], dtype=np.int64)


def fit_whittle_joint(
    leans: Sequence[ArrayLike],
    torques: Sequence[ArrayLike],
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
    n_alias: int = 3,
    derivative_n: float = np.inf,
    max_relative_se: float = 0.3,
    seed: int = 0,
    skip_lowest: int = 0,
) -> WhittleFit:
    """Fit the loop to trials of lean and ankle torque together, by joint Whittle likelihood.

    The bivariate form of :func:`~.whittle.fit_whittle` (the module doc): the lean and
    the torque of each trial, recorded together, give one periodogram matrix per
    ordinate; the model is their spectral matrix, rank one but for the two sensors'
    noises, which are fitted too (``sd_sensor`` of the lean, rad, and ``sd_torque``, N m,
    per sample). Starts, search, SEs and intervals as :func:`~.whittle.fit_whittle`'s.

    Parameters
    ----------
    leans, torques : sequence of array_like
        The trials' lean (rad) and ankle torque (N m; a force plate's m g COP), pairs of
        equal length at fs, each >= :data:`~.whittle_bound.MIN_DURATION` s and not
        constant.
    fs : float
        Sampling rate (Hz).
    body : Anthropometry or mapping
        m (kg), h (m), inertia (kg m^2); m g h > 0.
    noise_taus : sequence of 3 float
        The noises' time constants (s), 0 for white.
    fixed : mapping of str to float, optional
        Parameters of :data:`JOINT_PARAMETERS` held at these values (a sensor SD > 0).
    start : mapping of str to float, optional
        The first start's free values (:data:`~.whittle.DEFAULT_START`, and
        ``sd_torque`` :data:`~.whittle.TORQUE_SENSOR`'s start, by default).
    bounds : mapping of str to (low, high), optional
        Bounds replacing the defaults (``sd_torque``: :data:`~.whittle.TORQUE_SENSOR`).
    n_starts : int, default 4
        Starts run; the best log-likelihood wins.
    lowpass, filter_rate, n_alias, derivative_n
        The lab's filter (the same on both channels) and the model, as
        :func:`~.whittle_spectrum.sway_spectrum`.
    band : (low, high) or None
        Fitted band (Hz); None as :func:`~.whittle.fit_whittle`.
    bin_width, taper, max_relative_se, seed, skip_lowest
        As :func:`~.whittle.fit_whittle`.

    Returns
    -------
    WhittleFit
        As :func:`~.whittle.fit_whittle`'s, with ``sd_torque`` among the parameters.

    Raises
    ------
    ValueError or TypeError
        Naming the argument: NaN in a trial, unequal numbers or lengths of lean and
        torque trials, a trial shorter than MIN_DURATION or constant, a body with
        m g h <= 0, a sensor SD held at 0, unknown parameter names, a start outside its
        bounds; torques that are not the leans' rigid-pendulum torque: their
        cross-spectrum below 1 Hz not within a factor of 3 of P times the lean's (units,
        sign, another body), or, on trials of at least 20 s, a lag or lead of more than
        half a sample between the channels; a lean that is an exact copy of the torque
        as a lean (coherence 1: one signal twice, not two sensors). A lean computed from
        the same plate's COP by another filter is not caught: its fitted ``sd_sensor``
        comes out far below any lean sensor's (0.16 urad on an HBEDB trial).
    SingularInformationError
        The information at the estimate is singular.

    See Also
    --------
    whittle_crlb_joint : the bound of a design with both channels, no data.

    Notes
    -----
    -l = sum_j [log det S(f_j) + tr(S(f_j)^-1 I_j)] (the module doc), the bivariate
    Whittle likelihood; F_ab = sum_j tr(S^-1 dS_a S^-1 dS_b).

    Examples
    --------
    >>> rng = np.random.default_rng(0)
    >>> body = {"m": 59.2, "h": 0.846, "inertia": 55.2}
    >>> x = 1e-3 * rng.standard_normal(1000)
    >>> fit = fit_whittle_joint([x], [500.0 * x + 0.05 * rng.standard_normal(1000)], 100.0,
    ...                         body, noise_taus=[0, 0, 0], n_starts=1,
    ...                         fixed={k: v for k, v in DEFAULT_START.items() if k[:2] != "sd"}
    ...                         | {"sd_n1": 0.0, "sd_n2": 0.0})
    >>> fit.bound.free
    ('sd_n3', 'sd_sensor', 'sd_torque')
    """
    fixed_values = _check_values("fixed", fixed or {}, complete=False)
    free = tuple(n for n in JOINT_PARAMETERS if n not in fixed_values)
    if not free:
        raise ValueError("fixed holds every parameter: nothing to fit")
    const, free, max_rel = _setup(fs, body, noise_taus, lowpass, filter_rate, n_alias,
                                  derivative_n, free, max_relative_se,
                                  known=JOINT_PARAMETERS)  # fmt: skip
    fs = const["fs"]
    xs, ys = trials("leans", leans), trials("torques", torques)
    if len(xs) != len(ys):
        raise ValueError(f"leans has {len(xs)} trials but torques {len(ys)}: give them in pairs")
    for i, (x, y) in enumerate(zip(xs, ys, strict=True)):
        if x.size != y.size:
            raise ValueError(f"leans[{i}] has {x.size} samples but torques[{i}] {y.size}")
        _check_trial("leans", i, x, fs, "fit_whittle_joint")
        _check_trial("torques", i, y, fs, "fit_whittle_joint")
    lim = dict(DEFAULT_BOUNDS, sd_torque=TORQUE_SENSOR["bounds"])
    first = dict(DEFAULT_START, sd_torque=TORQUE_SENSOR["start"])
    limits(lim, first, free, bounds, JOINT_PARAMETERS, start,
           lambda name, v: _check_values(name, v, complete=False))  # fmt: skip
    width = real("bin_width", bin_width, minimum=0)
    fband = _band(fs, const["lowpass"], band)
    tp = real("taper", taper, minimum=0, maximum=1)
    skip = integer("skip_lowest", skip_lowest, minimum=0)
    f, mats, inflation = _periodogram_matrices(xs, ys, fs, fband, tp, skip, const["mgh"],
                                               const["inertia"])  # fmt: skip
    if f.size == 0:
        raise ValueError(f"no periodogram ordinate lies in the band {fband} Hz")
    _check_pairing(f, mats, fs)
    binned = [_bins(f, m, width) for m in mats[:3]]
    f, counts = binned[0][0], binned[0][1]
    sums = np.array([b[2] for b in binned])
    model = _JointModel(f, **const)
    problem = _Problem({**first, **fixed_values}, free, _LOG)

    def scored(x: FloatArray, info: bool = False):
        theta, which = _theta(problem, x)
        spec, ds = model.evaluate(theta, which)
        return _joint_score(spec, ds, counts, sums, info)

    zlo = problem.vector({n: lim[n][0] for n in free})
    zhi = problem.vector({n: lim[n][1] for n in free})

    def rescale(x0: FloatArray) -> FloatArray:
        x = _rescaled(model.lean, problem, x0, sums[0] / counts, zlo, zhi)
        if "sd_torque" in free:  # from the torque's own level, N^2 m^2 / Hz
            i = free.index("sd_torque")
            level = sums[2] / counts / model.post / model.scale[2]
            x[i] = _sensor_start(level, fs, zlo[i], zhi[i])
        return x

    runs = search(scored, problem, first, zlo, zhi, n_starts, seed, rescale)
    return WhittleFit(*result(problem, runs,
                              lambda x: _information(model, problem, x, counts) / inflation,
                              max_rel, int(counts.sum()), zlo, zhi, _LOG))  # fmt: skip


def whittle_crlb_joint(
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
    skip_lowest: int = 0,
) -> WhittleBound:
    """Return the Cramer-Rao bound of a design that records lean and torque together.

    F = n_trials sum_trials sum_j tr(S^-1 dS_a S^-1 dS_b) over each trial's ordinates
    (the module doc), S the 2 x 2 spectral matrix; the bound is F^-1. It is never above
    the bound of either channel alone (:func:`~.whittle_bound.whittle_crlb`): the joint
    data hold each channel's.

    Parameters
    ----------
    params : mapping of str to float
        Every parameter of :data:`JOINT_PARAMETERS` (both sensor SDs > 0).
    fs : float
        Sampling rate (Hz).
    body : Anthropometry or mapping
        m, h, inertia (m g h > 0).
    durations : sequence of float
        Each trial's length (s), >= :data:`~.whittle_bound.MIN_DURATION`.
    n_trials : int, default 1
        Repeats of the whole list of durations.
    free : sequence of str
        The estimated parameters (names of :data:`JOINT_PARAMETERS`).
    noise_taus, lowpass, filter_rate, band, n_alias, derivative_n, max_relative_se, skip_lowest
        As :func:`~.whittle_bound.whittle_crlb`.

    Returns
    -------
    WhittleBound

    Raises
    ------
    ValueError or TypeError
        Naming the argument, as :func:`~.whittle_bound.whittle_crlb`'s.
    SingularInformationError
        A singular information: the design cannot tell the free parameters apart.

    Notes
    -----
    F_ab = sum_j c_j tr(S(f_j)^-1 dS/da S(f_j)^-1 dS/db), the bivariate Whittle
    information (Whittle 1953).

    Examples
    --------
    >>> p = dict(k=600.0, b=5.0, kp=100.0, ki=100.0, kd=200.0, tau=0.08, inv_omega_n=0.1,
    ...          sd_n1=0.0, sd_n2=0.0, sd_n3=15.0, sd_sensor=2e-5, sd_torque=0.05)
    >>> b = whittle_crlb_joint(p, 100.0, {"m": 59.2, "h": 0.846, "inertia": 55.2},
    ...                        [300.0] * 5, free=["k", "b", "kp", "ki", "kd", "sd_n3",
    ...                        "sd_sensor", "sd_torque"], noise_taus=[0.0, 0.0, 0.0],
    ...                        lowpass={"cutoff_hz": 10.0})
    >>> bool(b.identifiable["b+kd"])
    True
    """
    values = _check_values("params", params, complete=True)
    const, chosen, max_rel = _setup(fs, body, noise_taus, lowpass, filter_rate, n_alias,
                                    derivative_n, free, max_relative_se,
                                    known=JOINT_PARAMETERS)  # fmt: skip
    f, counts, reps = _design(const, durations, n_trials, band, skip_lowest)
    for name in chosen:
        if name in _LOG and values[name] <= 0:
            raise ValueError(f"params['{name}'] must be > 0 to be free (fitted as its log)")
    model = _JointModel(f, **const)
    problem = _Problem(values, chosen, _LOG)
    info = _information(model, problem, problem.vector(values), counts * float(reps))
    return _bound(values, chosen, _inverse(info, chosen), max_rel, int(counts.sum() * reps), _LOG)
