"""Identify a single inverted pendulum's balance controller from unperturbed sway.

Tools layer: imports NumPy, SciPy and Numba; knows no study. Model 1 is in :mod:`.delay_free`.

Two models of the measured ankle torque T and the body's lean theta (rad), each
estimated by ordinary least squares (OLS) and by a correlation (instrumental) estimator
that is unbiased under white sensor noise:

1. **Delay-free state feedback** (Lee, Zhang & Hogan's closed-loop method): the state
   x = (theta, theta') of x[k+1] = A x[k] + w[k] is identified by CR(m) or OLS
   (:mod:`.linear`), and the feedback gain K = (K_eff, B_eff) follows from the known
   passive pendulum, K = B^+ (A_passive - A_cl) (their Eq. 13, semi-implicit conversion):
   :func:`.delay_free.delay_free_gains`, :func:`.delay_free.fit_delay_free`. It has no
   delay and no neuromuscular filter, so on a delayed loop it returns "effective"
   values.
2. **The delayed neural PID with the neuromuscular (NMS) filter** (Masani et al.'s
   Fig. 1)::

       T[k] = K theta[k] + B theta'[k]
              + NMS(q) q^-n (Kp theta + Ki int theta + Kd theta')[k] + c_trial + v[k]

   with theta' the second-order backward difference (3 theta[k] - 4 theta[k-1] +
   theta[k-2]) / (2 dt): causal, so that torque noise at k is in no regressor, and with
   an error of order dt^2 (the first-order difference's order-dt error biases the K-Kp
   and B-Kd splits by tens of % at 100 Hz, a test); int theta the trapezoidal integral,
   n = tau fs
   the delay in samples and NMS(q) the zero-order-hold discretisation of
   wn^2 / (s + wn)^2 (one-step delay); one intercept per trial absorbs the integral's
   unknown start and each trial's torque offset (:func:`pid_nms_regressors`,
   :func:`fit_delayed_pid`). OLS is consistent when v is white and theta is measured
   without noise; sensor noise on theta biases it (errors in variables). The
   instrumental estimator uses as instruments theta lagged by 3..n samples (their
   noise is in no regressor: the direct terms hold the noise of samples k-2..k, the
   delayed ones of samples <= k-n-1) and the torque lagged by 1 or more samples (its
   sensor noise enters the left side only), so it is consistent under white sensor
   noise on both, as CR(m) is for model 1. Neither is consistent when v is coloured:
   then the regression mixes the controller with the inverse of the plant, which
   relates the same two signals.

How well the five gains can be told apart at all is a property of the loop, not of
the noise level: :func:`.information.controller_information` is the Fisher information
per second of sway of model 2 with white v (the Cramer-Rao bound on any unbiased
estimator).

Sensor noise adds to the signals, and the regressors and instruments are linear in
them, so the fits' second moments are quadratic forms in the noise levels:
:func:`.grid_fits.fit_delayed_pid_grid` fits every cell of a sensor-noise grid from one pass over
the noise-free signals and unit noises.
"""

from __future__ import annotations

import functools
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numba import njit
from numpy.typing import ArrayLike, NDArray

from .._checks import integer, real
from .._lti import zoh_tf

__all__ = [
    "GAINS",
    "ControllerFit",
    "fit_delayed_pid",
    "nms_filter",
    "pid_nms_regressors",
]

GAINS = ("k", "b", "kp", "ki", "kd")
"""Model 2's gains, in the regressors' order: K (N m/rad), B (N m s/rad), Kp (N m/rad),
Ki (N m/(rad s)), Kd (N m s/rad)."""

FloatArray = NDArray[np.float64]


def _delay_steps(tau: float, fs: float) -> int:
    """Return tau fs as an integer number of samples (it must be one)."""
    n = tau * fs
    if abs(n - round(n)) > 1e-6 or round(n) < 1:
        raise ValueError(
            f"the delay tau = {tau} s must be a whole number (>= 1) of samples at {fs} Hz"
        )
    return int(round(n))


def nms_filter(inv_omega_n: float, fs: float) -> tuple[FloatArray, FloatArray]:
    """Return the zero-order-hold discretisation of wn^2 / (s + wn)^2 as (b, a).

    Cached: the fits of a study ask for the same few filters thousands of times.

    Parameters
    ----------
    inv_omega_n : float
        1/wn (s), > 0.
    fs : float
        Sampling rate (Hz), > 0.

    Returns
    -------
    b, a : ndarray
        ``scipy.signal.lfilter`` coefficients; b[0] = 0 (a one-sample delay).

    Examples
    --------
    >>> b, a = nms_filter(0.1, 100.0)
    >>> round(float(b.sum() / a.sum()), 12)  # unit gain at zero frequency
    1.0
    """
    b, a = _nms_filter(
        real("inv_omega_n", inv_omega_n, minimum=0, strict=True),
        real("fs", fs, minimum=0, strict=True),
    )
    return b.copy(), a.copy()


@functools.lru_cache(maxsize=256)
def _nms_filter(inv_omega_n: float, fs: float) -> tuple[FloatArray, FloatArray]:
    """:func:`nms_filter`, cached."""
    wn = 1.0 / inv_omega_n
    num, den = zoh_tf([wn * wn], [1.0, 2.0 * wn, wn * wn], 1.0 / fs)  # cont2discrete's bits
    b = np.asarray(num, dtype=float).ravel()
    b[np.abs(b) < 1e-15] = 0.0
    return b, np.asarray(den, dtype=float)


def pid_nms_regressors(theta: ArrayLike, fs: float, tau: float, inv_omega_n: float) -> FloatArray:
    """Return model 2's regressors for one trial (module doc).

    Parameters
    ----------
    theta : array_like, shape (n,)
        Lean angle (rad), uniformly sampled.
    fs : float
        Sampling rate (Hz); ``tau * fs`` must be a whole number.
    tau : float
        Neural delay (s), > 0.
    inv_omega_n : float
        1/wn of the NMS filter (s), > 0.

    Returns
    -------
    ndarray, shape (n, 5)
        Columns theta, theta' (second-order backward difference; 0 at the first
        sample, first-order at the second), NMS q^-n theta, NMS q^-n int theta and NMS
        q^-n theta'. The first ``tau fs + 2`` samples and the filter's start-up are not
        valid: discard them.

    Examples
    --------
    >>> x = pid_nms_regressors(np.ones(200), 100.0, 0.08, 0.1)
    >>> x[-1].round(6).tolist()  # a constant lean: no rate; the integral, delayed, grows
    [1.0, 0.0, 1.0, 1.705, 0.0]
    """
    th = _lean(theta)
    b, a = _nms_filter(
        real("inv_omega_n", inv_omega_n, minimum=0, strict=True),
        real("fs", fs, minimum=0, strict=True),
    )
    out = np.empty((th.size, 5))
    _regressors(th, _delay_steps(tau, fs), 1.0 / fs, *b, a[1], a[2], out, True)
    return out


def _lean(theta: ArrayLike) -> FloatArray:
    """Return theta as a contiguous float series, checked: 1-D, finite, >= 3 samples."""
    th = np.ascontiguousarray(theta, dtype=float)
    if th.ndim != 1 or th.size < 3 or not np.isfinite(th).all():
        raise ValueError(f"theta must be a finite 1-D series of >= 3 samples; got shape {th.shape}")
    return th


@njit(cache=True)
def _regressors(th, n, dt, b0, b1, b2, a1, a2, out, direct):
    """Compute :func:`pid_nms_regressors` in one pass, into the columns of ``out``.

    ``direct``: out's columns are theta, theta' and the three delayed ones; else the
    three delayed ones only. The delayed filters are scipy.signal.lfilter's direct form
    II transposed: the same operations in the same order, so the same bits.
    """
    m = th.size
    rate = np.empty(m)
    rate[0], rate[1] = 0.0, (th[1] - th[0]) / dt
    for k in range(2, m):
        rate[k] = (3.0 * th[k] - 4.0 * th[k - 1] + th[k - 2]) / (2.0 * dt)
    integral = np.empty(m)
    integral[0], acc = 0.0, 0.0
    for k in range(1, m):  # the trapezoid's running sum, then times dt (as np.cumsum)
        acc += 0.5 * (th[k] + th[k - 1])
        integral[k] = acc * dt
    first = 0
    if direct:
        for k in range(m):
            out[k, 0] = th[k]
            out[k, 1] = rate[k]
        first = 2
    s = np.zeros((3, 2))  # the three filters' states
    for k in range(m):
        j = k - n if k >= n else 0  # the delay; before it, the first sample
        for c in range(3):
            x = th[j] if c == 0 else (integral[j] if c == 1 else rate[j])
            y = s[c, 0] + x * b0
            s[c, 0] = s[c, 1] + x * b1 - y * a1
            s[c, 1] = x * b2 - y * a2
            out[k, first + c] = y
    return out


@dataclass(frozen=True)
class ControllerFit:
    """Model 2's estimate: gains, their covariance and the fit's residual.

    Attributes
    ----------
    gains : dict of str to float
        K, B, Kp, Ki, Kd (keys of :data:`GAINS`).
    cov : ndarray, shape (5, 5)
        Their estimated covariance (the estimator's own formula, white residual).
    residual_sd : float
        SD of the torque residual (N m).
    n : int
        Samples used.
    inv_omega_n : float
        The 1/wn of the regressors (s).

    Examples
    --------
    >>> fit = ControllerFit(gains=dict.fromkeys(GAINS, 1.0), cov=np.eye(5), residual_sd=0.1,
    ...                     n=100, inv_omega_n=0.1)
    >>> round(fit.sum_se("k", "kp"), 4)  # sqrt(1 + 1)
    1.4142
    """

    gains: dict[str, float]
    cov: FloatArray
    residual_sd: float
    n: int
    inv_omega_n: float

    def sum_se(self, a: str, b: str) -> float:
        """Return the standard error of gains[a] + gains[b]."""
        i, j = GAINS.index(a), GAINS.index(b)
        return float(np.sqrt(max(self.cov[i, i] + self.cov[j, j] + 2 * self.cov[i, j], 0.0)))


def _fill_lagged(dst: FloatArray, x: FloatArray, lag: int) -> None:
    """Write x delayed by ``lag`` samples into ``dst`` (the first ``lag`` repeat x[0])."""
    if lag:
        dst[:lag] = x[0]
        dst[lag:] = x[:-lag]
    else:
        dst[:] = x


def _layout(
    fs: float,
    tau: float,
    discard_s: float,
    theta_lags: Sequence[int] | None,
    torque_lags: Sequence[int],
) -> tuple[int, list[int], list[int]]:
    """Check the instrument lags; return the first sample used and the lags."""
    n_delay = _delay_steps(tau, fs)
    lags_th = [
        integer("theta lag", lag, minimum=3)
        for lag in (range(3, n_delay + 1) if theta_lags is None else theta_lags)
    ]
    lags_tq = [integer("torque lag", lag, minimum=1) for lag in torque_lags]
    if any(lag > n_delay for lag in lags_th):
        raise ValueError(
            f"theta instrument lags must lie in 3..{n_delay} (tau fs): a shorter or longer "
            "lag shares its sensor noise with the regressors"
        )
    start = (
        int(round(real("discard_s", discard_s, minimum=0) * fs)) + n_delay + 3
    )  # the delayed second-order rate
    return max(start, max([*lags_th, *lags_tq, 0]) + 1), lags_th, lags_tq


def _enough_instruments(methods: tuple[str, ...], lags_th: list[int], lags_tq: list[int]) -> None:
    """Refuse an instrumental fit with fewer instruments than gains."""
    if "iv" in methods and len(lags_th) + len(lags_tq) < len(GAINS):
        raise ValueError(
            f"the instrumental estimator needs at least {len(GAINS)} instruments for the "
            f"{len(GAINS)} gains; got {len(lags_th)} lean lags and {len(lags_tq)} torque lags"
        )


def _gram(
    theta_parts: Sequence[FloatArray],
    torque_parts: Sequence[FloatArray],
    fs: float,
    tau: float,
    inv_omega_n: float,
    start: int,
    lags: tuple[list[int], list[int]] | None,
) -> tuple[FloatArray, int, tuple[int, int]]:
    """Sum over trials of the centred Gram matrix of [X(theta_p), T_q, Z(theta_p), Z(T_q)].

    One intercept per trial, by demeaning each trial (Frisch-Waugh): the sums are those
    of the stacked design with per-trial dummies, without building it. ``lags`` None:
    no instrument columns.
    """
    gram, n_used, shape = None, 0, None
    n_delay, dt = _delay_steps(tau, fs), 1.0 / fs
    b, a = _nms_filter(
        real("inv_omega_n", inv_omega_n, minimum=0, strict=True),
        real("fs", fs, minimum=0, strict=True),
    )
    lags_th, lags_tq = lags if lags is not None else ([], [])
    for t, (th, tq) in enumerate(zip(theta_parts, torque_parts, strict=True)):
        if th.ndim != 2 or tq.ndim != 2 or th.shape[1] != tq.shape[1]:
            raise ValueError(f"trial {t}: theta and torque differ in length")
        if shape is not None and (len(th), len(tq)) != shape:
            raise ValueError(f"trial {t} has {(len(th), len(tq))} parts; trial 0 {shape}")
        shape = (p, q) = (len(th), len(tq))
        m = th.shape[1]
        if m <= start + 10:
            raise ValueError(f"trial {t} has {m} samples; it needs more than {start + 10}")
        if not np.isfinite(tq).all():
            raise ValueError(f"trial {t}: the torque is not finite")
        # the columns, written in place: [X(theta_p)], [T_q], [Z(theta_p)], [Z(T_q)]
        w = np.empty((m, 5 * p + q + p * len(lags_th) + q * len(lags_tq)), order="F")
        for i, x in enumerate(th):
            _regressors(_lean(x), n_delay, dt, *b, a[1], a[2], w[:, 5 * i : 5 * i + 5], True)
        w[:, 5 * p : 5 * p + q] = tq.T
        col = 5 * p + q
        for x, lagset in [(x, lags_th) for x in th] + [(y, lags_tq) for y in tq]:
            for lag in lagset:
                _fill_lagged(w[:, col], x, lag)
                col += 1
        w = w[start:]
        w -= np.ones(len(w)) @ w / len(w)  # the trial's means (a BLAS product: fast)
        gram = w.T @ w if gram is None else gram + w.T @ w
        n_used += len(w)
    if gram is None:
        raise ValueError("give one torque series per lean series, at least one trial")
    return gram, n_used, shape


def _fit_cell(
    gram: FloatArray,
    weights: tuple[FloatArray, FloatArray],
    n_lags: tuple[int, int],
    n_used: int,
    n_trials: int,
    methods: tuple[str, ...],
    inv_omega_n: float,
) -> dict[str, ControllerFit]:
    """Solve OLS and/or IV from the Gram matrix of parts, for one cell's weights."""
    (a, b), k = weights, len(GAINS)
    p, q = len(a), len(b)
    sx = np.zeros((len(gram), k))
    sx[: k * p] = np.kron(a[:, None], np.eye(k))
    sy = np.zeros(len(gram))
    sy[k * p : k * p + q] = b
    xtx, xty, yty = sx.T @ gram @ sx, sx.T @ gram @ sy, float(sy @ gram @ sy)
    fits = {}
    for m in methods:
        if m == "ols":
            normal, rhs = xtx, xty
        else:
            sz = np.zeros((len(gram), sum(n_lags)))
            row = k * p + q
            sz[row : row + n_lags[0] * p, : n_lags[0]] = np.kron(a[:, None], np.eye(n_lags[0]))
            row += n_lags[0] * p
            sz[row : row + n_lags[1] * q, n_lags[0] :] = np.kron(b[:, None], np.eye(n_lags[1]))
            ztz, ztx, zty = sz.T @ gram @ sz, sz.T @ gram @ sx, sz.T @ gram @ sy
            proj = np.linalg.lstsq(ztz, ztx, rcond=None)[0]  # (Z'Z)^-1 Z'X
            normal, rhs = ztx.T @ proj, proj.T @ zty
        beta, sigma2 = _solve(normal, rhs, xtx, xty, yty, n_used - k - n_trials)
        fits[m] = ControllerFit(
            gains={g: float(beta[i]) for i, g in enumerate(GAINS)},
            cov=sigma2 * np.linalg.inv(normal),
            residual_sd=float(np.sqrt(sigma2)),
            n=int(n_used),
            inv_omega_n=float(inv_omega_n),
        )
    return fits


def _solve(
    normal: FloatArray,
    rhs: FloatArray,
    xtx: FloatArray,
    xty: FloatArray,
    yty: float,
    dof: int,
) -> tuple[FloatArray, float]:
    """Solve normal beta = rhs; return beta and the residual variance of y - X beta."""
    if np.linalg.cond(normal) > 1e14:
        raise ValueError("the design is singular: no sway to identify the controller from")
    beta = np.linalg.solve(normal, rhs)
    rss = max(yty - 2.0 * float(beta @ xty) + float(beta @ xtx @ beta), 0.0)
    return beta, rss / max(dof, 1)


def _methods(method: str) -> tuple[str, ...]:
    methods = ("ols", "iv") if method == "both" else (method,)
    if any(m not in ("ols", "iv") for m in methods):
        raise ValueError(f"method must be 'ols', 'iv' or 'both'; got {method!r}")
    return methods


def fit_delayed_pid(
    thetas: Sequence[ArrayLike],
    torques: Sequence[ArrayLike],
    fs: float,
    tau: float,
    inv_omega_n: float,
    *,
    method: str = "ols",
    discard_s: float = 1.0,
    theta_lags: Sequence[int] | None = None,
    torque_lags: Sequence[int] = (1, 2, 3, 5, 8, 13),
) -> ControllerFit | dict[str, ControllerFit]:
    """Estimate model 2 (module doc) from trials of lean and torque, by OLS or IV.

    Parameters
    ----------
    thetas, torques : sequence of array_like, each shape (n_i,)
        Per trial: lean angle (rad) and ankle torque (N m), uniformly sampled at ``fs``.
    fs : float
        Sampling rate (Hz).
    tau : float
        Neural delay (s); ``tau * fs`` a whole number.
    inv_omega_n : float
        1/wn of the NMS filter (s).
    method : {"ols", "iv", "both"}, default "ols"
        Ordinary least squares, two-stage least squares on the lagged instruments, or
        both from one pass over the data.
    discard_s : float, default 1
        Start of each trial left out (s), beyond the delay and the longest lag.
    theta_lags : sequence of int, optional
        Instrument lags of theta (samples), each in 3..tau fs; default all of them.
    torque_lags : sequence of int, default (1, 2, 3, 5, 8, 13)
        Instrument lags of the torque (samples), each >= 1.

    Returns
    -------
    ControllerFit or dict of str to ControllerFit
        The gains, their covariance and the residual SD; with "both", a dict keyed
        "ols" and "iv".

    Raises
    ------
    ValueError
        If the trials are too short, lengths differ, an instrument lag is outside its
        range, or the design is singular (no sway).

    Examples
    --------
    >>> rng = np.random.default_rng(0)
    >>> theta = np.cumsum(rng.normal(0, 1e-4, 6000)); theta -= theta.mean()
    >>> x = pid_nms_regressors(theta, 100.0, 0.08, 0.1)
    >>> torque = x @ [600.0, 5.0, 100.0, 50.0, 200.0] + 3.0 + rng.normal(0, 0.01, 6000)
    >>> fit = fit_delayed_pid([theta], [torque], 100.0, 0.08, 0.1)
    >>> [round(fit.gains[g]) for g in ("k", "kp", "kd")]
    [600, 100, 200]
    """
    methods = _methods(method)
    start, lags_th, lags_tq = _layout(fs, tau, discard_s, theta_lags, torque_lags)
    _enough_instruments(methods, lags_th, lags_tq)
    if len(thetas) != len(torques) or not thetas:
        raise ValueError("give one torque series per lean series, at least one trial")
    as_part = [np.asarray(x, dtype=float).reshape(1, -1) for x in (*thetas, *torques)]
    gram, n_used, _ = _gram(
        as_part[: len(thetas)],
        as_part[len(thetas) :],
        fs,
        tau,
        inv_omega_n,
        start,
        (lags_th, lags_tq) if "iv" in methods else None,
    )
    one = (np.ones(1), np.ones(1))
    fits = _fit_cell(
        gram, one, (len(lags_th), len(lags_tq)), n_used, len(thetas), methods, inv_omega_n
    )
    return fits if method == "both" else fits[method]
