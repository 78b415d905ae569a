"""The Gram-matrix engine of model 2's fits: its columns, their sums and the solve.

Tools layer: imports NumPy and :mod:`.regressors`; knows no study. Model 2 itself and its
single fit are in :mod:`.controller`; the fits over a grid of sensor noise or of 1/wn
in :mod:`.grid_fits`. Both call this module.

Every estimator of model 2 (OLS and the lagged-instrument IV of :mod:`.controller`)
needs only second moments of a few columns per trial: the five regressors
(:func:`.regressors.delayed_pid_columns`), the torque and the instruments (lagged lean and torque).
:func:`gram_of_parts` sums, over trials, the centred Gram matrix of these columns for
signals given as parts (e.g. the noise-free lean and a unit sensor noise), one
intercept per trial by demeaning (Frisch-Waugh); :func:`fit_from_gram` solves OLS
and/or IV for any weighting of the parts from that one matrix.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from .._checks import choices, integer, real
from .regressors import GAINS, delay_steps, delayed_pid_columns, max_theta_lag

__all__ = [
    "ControllerFit",
    "FitSetup",
    "fit_from_gram",
    "fit_setup",
    "gram_of_parts",
    "solve_normal",
]

FloatArray = NDArray[np.float64]

MIN_ROWS = 10
"""Rows beyond a trial's first usable sample that model 2's fits ask of it."""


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


class FitSetup(NamedTuple):
    """What a model-2 fit uses of each trial, from :func:`fit_setup`.

    Attributes
    ----------
    estimators : tuple of str
        The estimators, "ols" and/or "iv".
    start : int
        The first sample used (after the discarded start, the delay and the lags).
    theta_lags, torque_lags : list of int
        The instruments' lags (samples).

    Examples
    --------
    >>> FitSetup(("ols",), 110, [3, 4], [1]).start
    110
    """

    estimators: tuple[str, ...]
    start: int
    theta_lags: list[int]
    torque_lags: list[int]


def fit_setup(
    estimators: Sequence[str],
    fs: float,
    tau: float,
    discard_s: float,
    theta_lags: Sequence[int] | None,
    torque_lags: Sequence[int],
    *,
    hold: str = "foh",
) -> FitSetup:
    """Check a model-2 fit's estimator, delay and instrument lags.

    Parameters
    ----------
    estimators : sequence of {"ols", "iv"}
        The estimators, one or both.
    fs : float
        Sampling rate (Hz).
    tau : float
        Neural delay (s); ``tau * fs`` a whole number.
    discard_s : float
        Start of each trial left out (s), >= 0.
    theta_lags : sequence of int or None
        Lean instrument lags, each in 3..:func:`.regressors.max_theta_lag` (tau fs - 1
        with the first-order hold, tau fs with the ZOH); None: all of them.
    torque_lags : sequence of int
        Torque instrument lags, each >= 1.
    hold : {"foh", "zoh"}, default "foh"
        The regressors' NMS discretisation (:data:`.regressors.HOLDS`).

    Returns
    -------
    FitSetup
        The estimators, the first sample used and the lags.

    Raises
    ------
    ValueError
        If an estimator or the hold is unknown, tau fs is not a whole number, a lag is
        out of range, or IV has fewer instruments than gains.

    Examples
    --------
    >>> s = fit_setup(("iv",), 100.0, 0.08, 1.0, None, (1, 2))
    >>> s.start, s.theta_lags, s.torque_lags  # 100 discarded + 8 delay + 3
    (111, [3, 4, 5, 6, 7], [1, 2])
    >>> fit_setup(("iv",), 100.0, 0.08, 1.0, None, (1, 2), hold="zoh").theta_lags[-1]
    8
    """
    estimators = choices("estimators", estimators, ("ols", "iv"))
    n_delay = delay_steps(tau, fs)
    longest = max_theta_lag(n_delay, hold)
    lags_th = [
        integer("theta lag", lag, minimum=3)
        for lag in (range(3, longest + 1) if theta_lags is None else theta_lags)
    ]
    lags_tq = [integer("torque lag", lag, minimum=1) for lag in torque_lags]
    if any(lag > longest for lag in lags_th):
        held = " - 1, the first-order hold" if longest < n_delay else ""
        raise ValueError(
            f"theta instrument lags must lie in 3..{longest} (tau fs{held}): a shorter or "
            "longer lag shares its sensor noise with the regressors"
        )
    start = (
        int(round(real("discard_s", discard_s, minimum=0) * fs)) + n_delay + 3
    )  # the delayed second-order rate
    start = max(start, max([*lags_th, *lags_tq, 0]) + 1)
    if "iv" in estimators and len(lags_th) + len(lags_tq) < len(GAINS):
        raise ValueError(
            f"the instrumental estimator needs at least {len(GAINS)} instruments for the "
            f"{len(GAINS)} gains; got {len(lags_th)} lean lags and {len(lags_tq)} torque lags"
        )
    return FitSetup(estimators, start, lags_th, lags_tq)


def _fill_lagged(dst: FloatArray, x: FloatArray, lag: int) -> None:
    """Write x delayed by ``lag`` samples into ``dst`` (the first ``lag`` repeat x[0])."""
    if lag:
        dst[:lag] = x[0]
        dst[lag:] = x[:-lag]
    else:
        dst[:] = x


def gram_of_parts(
    theta_parts: Sequence[FloatArray],
    torque_parts: Sequence[FloatArray],
    fs: float,
    tau: float,
    inv_omega_n: float,
    start: int,
    lags: tuple[list[int], list[int]] | None,
    *,
    hold: str = "foh",
) -> tuple[FloatArray, int, tuple[int, int]]:
    """Sum over trials of the centred Gram matrix of [X(theta_p), T_q, Z(theta_p), Z(T_q)].

    One intercept per trial, by demeaning each trial (Frisch-Waugh): the sums are those
    of the stacked design with per-trial dummies, without building it.

    Parameters
    ----------
    theta_parts, torque_parts : sequence of ndarray, each shape (n_parts, m_i)
        Per trial: the lean parts (rad) and torque parts (N m); every trial has the
        same numbers of parts p and q.
    fs, tau, inv_omega_n : float
        As :func:`.regressors.delayed_pid_columns`.
    start : int
        The first sample used (:attr:`FitSetup.start`).
    lags : (list of int, list of int) or None
        The lean and torque instrument lags; None: no instrument columns.
    hold : {"foh", "zoh"}, default "foh"
        The regressors' NMS discretisation (:data:`.regressors.HOLDS`).

    Returns
    -------
    gram : ndarray, shape (c, c)
        c = 5 p + q (+ p and q times the lean and torque lags): the five regressors of
        each lean part, the torque parts, then each part's lagged copies.
    n_used : int
        Samples summed over.
    parts : (int, int)
        (p, q).

    Raises
    ------
    ValueError
        If a trial's parts differ in length or number, a trial is too short or its
        torque not finite, or there is no trial.

    Examples
    --------
    >>> theta = np.sin(np.arange(500) / 20.0)[None]
    >>> gram, n_used, parts = gram_of_parts([theta], [theta], 100.0, 0.08, 0.1, 11, None)
    >>> gram.shape, n_used, parts
    ((6, 6), 489, (1, 1))
    """
    gram, n_used, shape = None, 0, None
    lags_th, lags_tq = lags if lags is not None else ([], [])
    for t, (th, tq) in enumerate(zip(theta_parts, torque_parts, strict=True)):
        if th.ndim != 2 or tq.ndim != 2 or th.shape[1] != tq.shape[1]:
            raise ValueError(f"trial {t}: theta and torque differ in length")
        if shape is not None and (len(th), len(tq)) != shape:
            raise ValueError(f"trial {t} has {(len(th), len(tq))} parts; trial 0 {shape}")
        shape = (p, q) = (len(th), len(tq))
        m = th.shape[1]
        if m <= start + MIN_ROWS:
            raise ValueError(f"trial {t} has {m} samples; it needs more than {start + MIN_ROWS}")
        if not np.isfinite(tq).all():
            raise ValueError(f"trial {t}: the torque is not finite")
        # the columns, written in place: [X(theta_p)], [T_q], [Z(theta_p)], [Z(T_q)]
        w = np.empty((m, 5 * p + q + p * len(lags_th) + q * len(lags_tq)), order="F")
        for i, x in enumerate(th):
            cols = w[:, 5 * i : 5 * i + 5]
            delayed_pid_columns(x, fs, tau, inv_omega_n, cols, True, hold=hold)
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


def fit_from_gram(
    gram: FloatArray,
    weights: tuple[FloatArray, FloatArray],
    n_lags: tuple[int, int],
    n_used: int,
    n_trials: int,
    estimators: tuple[str, ...],
    inv_omega_n: float,
) -> dict[str, ControllerFit]:
    """Solve OLS and/or IV from the Gram matrix of parts, for one cell's weights.

    The cell's lean is sum_p a_p theta_p and its torque sum_q b_q T_q; its columns are
    the same weighted sums of the parts' columns, so its second moments are S' G S with
    S the selection of :func:`gram_of_parts`'s columns by the weights.

    Parameters
    ----------
    gram : ndarray, shape (c, c)
        :func:`gram_of_parts`'s matrix.
    weights : (ndarray, ndarray)
        The lean weights a (one per lean part) and torque weights b.
    n_lags : (int, int)
        Numbers of lean and torque instrument lags in ``gram`` (0, 0 without).
    n_used, n_trials : int
        Samples and trials summed over (for the residual's degrees of freedom).
    estimators : tuple of str
        "ols" and/or "iv".
    inv_omega_n : float
        The regressors' 1/wn (s), recorded in each fit.

    Returns
    -------
    dict of str to ControllerFit
        One fit per estimator, keyed by its name.

    Raises
    ------
    ValueError
        If the design is singular (no sway).

    Examples
    --------
    >>> from quietstance.identification.regressors import delayed_pid_columns
    >>> rng = np.random.default_rng(0)
    >>> theta = np.cumsum(rng.normal(0, 1e-4, 3000))[None]
    >>> x = np.empty((3000, 5))
    >>> torque = delayed_pid_columns(theta[0], 100.0, 0.08, 0.1, x, True) @ [600, 5, 100, 50, 200]
    >>> gram, n, _ = gram_of_parts([theta], [torque[None]], 100.0, 0.08, 0.1, 111, None)
    >>> fit = fit_from_gram(gram, (np.ones(1), np.ones(1)), (0, 0), n, 1, ("ols",), 0.1)
    >>> round(fit["ols"].gains["kp"], 6)
    100.0
    """
    (a, b), k = weights, len(GAINS)
    p, q = len(a), len(b)
    sx = np.zeros((len(gram), k))
    sx[: k * p] = np.kron(a[:, None], np.eye(k))
    sy = np.zeros(len(gram))
    sy[k * p : k * p + q] = b
    xtx, xty, yty = sx.T @ gram @ sx, sx.T @ gram @ sy, float(sy @ gram @ sy)
    fits = {}
    for m in estimators:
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
        beta, sigma2 = solve_normal(normal, rhs, xtx, xty, yty, n_used - k - n_trials)
        fits[m] = ControllerFit(
            gains={g: float(beta[i]) for i, g in enumerate(GAINS)},
            cov=sigma2 * np.linalg.inv(normal),
            residual_sd=float(np.sqrt(sigma2)),
            n=int(n_used),
            inv_omega_n=float(inv_omega_n),
        )
    return fits


def solve_normal(
    normal: FloatArray,
    rhs: FloatArray,
    xtx: FloatArray,
    xty: FloatArray,
    yty: float,
    dof: int,
) -> tuple[FloatArray, float]:
    """Solve normal beta = rhs; return beta and the residual variance of y - X beta.

    Parameters
    ----------
    normal, rhs : ndarray, shapes (k, k) and (k,)
        The estimator's normal equations (X'X, X'y for OLS).
    xtx, xty : ndarray, shapes (k, k) and (k,)
        X'X and X'y, for the residual sum of squares.
    yty : float
        y'y.
    dof : int
        Degrees of freedom of the residual (at least 1 is used).

    Returns
    -------
    beta : ndarray, shape (k,)
        The estimate.
    sigma2 : float
        RSS / dof, RSS = y'y - 2 beta'X'y + beta'X'X beta (clipped at 0).

    Raises
    ------
    ValueError
        If ``normal`` is singular (condition number above 1e14).

    Examples
    --------
    >>> beta, s2 = solve_normal(np.eye(2), np.ones(2), np.eye(2), np.ones(2), 3.0, 1)
    >>> beta.tolist(), s2  # RSS = 3 - 2 * 2 + 2
    ([1.0, 1.0], 1.0)
    """
    if np.linalg.cond(normal) > 1e14:
        raise ValueError("the design is singular: no sway to identify the controller from")
    beta = np.linalg.solve(normal, rhs)
    rss = max(yty - 2.0 * float(beta @ xty) + float(beta @ xtx @ beta), 0.0)
    return beta, rss / max(dof, 1)
