"""Identify a single inverted pendulum's balance controller from unperturbed sway.

Tools layer: imports NumPy, :mod:`.gram` and :mod:`quietstance.models.neuromuscular`;
knows no study. Model 1 is in :mod:`.delay_free`; the Gram-matrix engine that both this
module's fit and :mod:`.grid_fits` solve from is :mod:`.gram`.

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
   the delay in samples and NMS(q) a discretisation of wn^2 / (s + wn)^2: by default
   the first-order (triangle) hold, which describes a continuous body sampled at fs
   (on Masani's loop integrated in continuous time and recorded at 100 Hz through a
   10 Hz low-pass, every gain within 0.2 %, a test), or, for a loop simulated at the
   sampling step, the zero-order hold that is exact there (the same recordings give
   K +9 %, Kp -52 %, B -47 % with it: the ZOH acts half a sample late on a smooth
   lean); one intercept per trial absorbs the integral's
   unknown start and each trial's torque offset (:func:`pid_nms_regressors`,
   :func:`fit_delayed_pid`). OLS is consistent when v is white and theta is measured
   without noise; sensor noise on theta biases it (errors in variables). The
   instrumental estimator uses as instruments theta lagged by 3..n samples (their
   noise is in no regressor: the direct terms hold the noise of samples k-2..k, the
   delayed ones of samples <= k-n-1, or <= k-n with the first-order hold, whose lean
   instruments then stop at n-1: :func:`.regressors.max_theta_lag`) and the torque
   lagged by 1 or more samples (its sensor noise enters the left side only), so it is
   consistent under white sensor noise on both, as CR(m) is for model 1. Neither is
   consistent when v is coloured: then the regression mixes the controller with the
   inverse of the plant, which relates the same two signals. A lab's low-pass colours
   v too: torque noise seen by the plate (Masani's n3) makes both inconsistent on a
   filtered recording, however white it was at the ankle (the oracle of
   tests/test_continuous_identification.py: K off by hundreds of %).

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

from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._checks import array, real, trials
from ..models.neuromuscular import nms_discrete
from .gram import MIN_ROWS, ControllerFit, fit_from_gram, fit_setup, gram_of_parts
from .regressors import GAINS, HOLDS, delay_steps, delayed_pid_columns

__all__ = [
    "GAINS",
    "ControllerFit",
    "fit_delayed_pid",
    "nms_filter",
    "pid_nms_regressors",
]

FloatArray = NDArray[np.float64]


def nms_filter(
    inv_omega_n: float, fs: float, *, hold: str = "foh"
) -> tuple[FloatArray, FloatArray]:
    """Return the first- or zero-order-hold discretisation of wn^2 / (s + wn)^2 as (b, a).

    The filter of model 2's delayed regressors at the sampling rate ``fs``:
    :func:`quietstance.models.neuromuscular.nms_discrete` at dt = 1/fs.

    Parameters
    ----------
    inv_omega_n : float
        1/wn (s), > 0.
    fs : float
        Sampling rate (Hz), > 0.
    hold : {"foh", "zoh"}, default "foh"
        First-order hold (a continuous body) or zero-order hold (a loop stepped at
        1/fs): :data:`~quietstance.identification.regressors.HOLDS`.

    Returns
    -------
    b, a : ndarray
        ``scipy.signal.lfilter`` coefficients; b[0] = 0 with the ZOH (a one-sample
        delay).

    Examples
    --------
    >>> b, a = nms_filter(0.1, 100.0)
    >>> round(float(b.sum() / a.sum()), 12)  # unit gain at zero frequency
    1.0
    >>> float(nms_filter(0.1, 100.0, hold="zoh")[0][0])
    0.0
    """
    inv_omega_n = real("inv_omega_n", inv_omega_n, minimum=0, strict=True)
    fs = real("fs", fs, minimum=0, strict=True)
    if hold not in HOLDS:
        raise ValueError(f"hold must be one of {HOLDS}; got {hold!r}")
    return nms_discrete(inv_omega_n, 1.0 / fs, form="transfer_function", hold=hold)


def pid_nms_regressors(
    theta: ArrayLike, fs: float, tau: float, inv_omega_n: float, *, hold: str = "foh"
) -> FloatArray:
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
    hold : {"foh", "zoh"}, default "foh"
        The NMS filter's discretisation (:func:`nms_filter`).

    Returns
    -------
    ndarray, shape (n, 5)
        Columns theta, theta' (second-order backward difference; 0 at the first
        sample, first-order at the second), NMS q^-n theta, NMS q^-n int theta and NMS
        q^-n theta' (:func:`quietstance.identification.regressors.delayed_pid_columns`). The
        first ``tau fs + 2`` samples and the filter's start-up are not valid: discard
        them.

    Examples
    --------
    >>> x = pid_nms_regressors(np.ones(200), 100.0, 0.08, 0.1)
    >>> x[-1].round(6).tolist()  # a constant lean: no rate; the integral, delayed, grows
    [1.0, 0.0, 1.0, 1.71, 0.0]
    """
    th = np.ascontiguousarray(array("theta", theta, ndim=1))
    n_delay = delay_steps(tau, fs)
    if th.size <= n_delay + 3:
        raise ValueError(
            f"theta has {th.size} samples; the regressors need more than tau fs + 3 = "
            f"{n_delay + 3} (the delay, then the delayed second-order rate and the NMS "
            "filter's first sample): no row would be valid"
        )
    return delayed_pid_columns(th, fs, tau, inv_omega_n, np.empty((th.size, 5)), True, hold=hold)


def fit_delayed_pid(
    thetas: Sequence[ArrayLike],
    torques: Sequence[ArrayLike],
    fs: float,
    tau: float,
    inv_omega_n: float,
    *,
    estimator: str = "ols",
    discard_s: float = 1.0,
    theta_lags: Sequence[int] | None = None,
    torque_lags: Sequence[int] = (1, 2, 3, 5, 8, 13),
    hold: str = "foh",
) -> ControllerFit:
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
    estimator : {"ols", "iv"}, default "ols"
        Ordinary least squares, or two-stage least squares on the lagged instruments
        (IV). For both from one pass over the data, use
        :func:`~quietstance.identification.grid_fits.fit_delayed_pid_grid` with one
        cell of unit weights.
    discard_s : float, default 1
        Start of each trial left out (s), beyond the delay and the longest lag.
    theta_lags : sequence of int, optional
        Instrument lags of theta (samples), each in 3..tau fs (3..tau fs - 1 with the
        first-order hold); default all of them.
    torque_lags : sequence of int, default (1, 2, 3, 5, 8, 13)
        Instrument lags of the torque (samples), each >= 1.
    hold : {"foh", "zoh"}, default "foh"
        The NMS filter's discretisation (:func:`nms_filter`): "foh" for recordings of
        a body that moves between samples (any lab's), "zoh" for a loop simulated at
        the sampling step.

    Returns
    -------
    ControllerFit
        The gains, their covariance and the residual SD.

    Raises
    ------
    ValueError
        If the estimator is unknown, the trials are too short, lengths differ, an
        instrument lag is outside its range, or the design is singular (no sway).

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
    thetas, torques = trials("thetas", thetas), trials("torques", torques)
    if not isinstance(estimator, str) or estimator not in ("ols", "iv"):
        raise ValueError(  # the second clause is fit_setup's, for a batch of estimators
            f"estimator must be 'ols' or 'iv' (estimators must be distinct names among 'ols', "
            f"'iv'); got {estimator!r}"
        )
    estimators, start, lags_th, lags_tq = fit_setup(
        (estimator,), fs, tau, discard_s, theta_lags, torque_lags, hold=hold
    )
    if len(thetas) != len(torques):
        raise ValueError(
            f"thetas and torques must hold one torque series per lean series; got "
            f"{len(thetas)} and {len(torques)}"
        )
    _check_lengths(thetas, fs, tau, discard_s, start, [*lags_th, *lags_tq])
    as_part = [x.reshape(1, -1) for x in (*thetas, *torques)]
    gram, n_used, _ = gram_of_parts(
        as_part[: len(thetas)],
        as_part[len(thetas) :],
        fs,
        tau,
        inv_omega_n,
        start,
        (lags_th, lags_tq) if "iv" in estimators else None,
        hold=hold,
    )
    one = (np.ones(1), np.ones(1))
    fits = fit_from_gram(
        gram, one, (len(lags_th), len(lags_tq)), n_used, len(thetas), estimators, inv_omega_n
    )
    return fits[estimator]


def _check_lengths(thetas, fs, tau, discard_s, start, lags) -> None:
    """Refuse a trial with no more than ``start + MIN_ROWS`` samples, naming it and why.

    The first usable sample ``start`` is the later of discard_s fs + tau fs + 3 (the
    delay, then the delayed second-order rate and the NMS filter's first sample) and
    the longest instrument lag + 1.
    """
    need = start + MIN_ROWS
    for i, th in enumerate(thetas):
        if th.size <= need:
            n_delay = delay_steps(tau, fs)
            discard = int(round(discard_s * fs))
            why = (
                f"the longest instrument lag + 1 = {start}"
                if start > discard + n_delay + 3
                else f"discard_s fs = {discard}, tau fs = {n_delay} and 3 (the delayed "
                "second-order rate and the NMS filter's first sample)"
            )
            raise ValueError(
                f"thetas[{i}] has {th.size} samples; fit_delayed_pid needs more than {need}: "
                f"{why}, then {MIN_ROWS} rows"
            )
