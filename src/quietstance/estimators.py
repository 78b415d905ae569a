"""Identification of a discrete-time linear system from its unperturbed output.

The model is Lee, Zhang & Hogan, Eq. (1)::

    x[t+1] = A x[t] + G w[t]
    z[t]   = H x[t] + v[t]

with white, mutually uncorrelated process noise ``w`` and measurement noise ``v`` of
unknown strength. Two estimators of ``A`` are provided:

* :func:`cr_estimate` -- the correlation estimator CR(m) of Eq. (9), built from
  autocorrelation matrices at non-zero lags only, which the measurement noise does not
  reach (Eq. 2), and therefore asymptotically unbiased;
* :func:`ols_estimate` -- ordinary least squares of ``z[t+1]`` on ``z[t]`` (Eq. 21,
  appendix "Ordinary Least Squares"), biased by measurement noise (Eq. 17).

Array convention: a recording is ``z`` of shape ``(..., n_trials, n_samples, n_z)``;
leading axes are a batch (for example a grid of systems and Monte Carlo iterations) and
every function broadcasts over them. Scalar series may be given as
``(..., n_trials, n_samples)`` to the ``scalar_*`` helpers.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = [
    "autocorrelation",
    "cr_estimate",
    "cr_estimate_from_data",
    "ols_estimate",
    "ols_from_autocorrelation",
    "scalar_autocorrelation",
    "scalar_cr_estimate",
    "scalar_ols_estimate",
    "scalar_ols_expected",
    "yule_walker_var",
    "yule_walker_order",
]

FloatArray = NDArray[np.float64]


def _as_series(z: ArrayLike, name: str = "z") -> FloatArray:
    arr = np.asarray(z, dtype=float)
    if arr.ndim < 3:
        raise ValueError(
            f"{name} must have shape (..., n_trials, n_samples, n_z); got shape {arr.shape}"
        )
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} contains NaN or infinite values")
    return arr


def autocorrelation(z: ArrayLike, max_lag: int) -> FloatArray:
    """Trial-averaged autocorrelation matrices R_zz(k), k = 0 .. max_lag.

    Implements the estimator below Eq. (7) of Lee et al., averaged over trials::

        R_zz(k) = 1/n_T sum_i 1/(N - k) sum_{t=k+1}^{N} z_t^(i) z_{t-k}^(i)T

    Parameters
    ----------
    z
        Measurements, shape ``(..., n_trials, n_samples, n_z)``, in the units of the
        measurement (the estimators are invariant to that unit). The series are used
        as given: remove the mean beforehand if the recording is not zero-mean.
    max_lag
        Largest lag k (samples), ``0 <= max_lag < n_samples``.

    Returns
    -------
    ndarray, shape ``(..., max_lag + 1, n_z, n_z)``
        ``R[..., k, :, :]`` is R_zz(k) = E{z_t z_{t-k}^T}.
    """
    arr = _as_series(z)
    n_samples = arr.shape[-2]
    max_lag = int(max_lag)
    if not 0 <= max_lag < n_samples:
        raise ValueError(
            f"max_lag must satisfy 0 <= max_lag < n_samples = {n_samples}; got {max_lag}"
        )
    lags = []
    for k in range(max_lag + 1):
        lead = arr[..., k:, :]
        lagged = arr[..., : n_samples - k, :]
        # (..., n_trials, n_z, n_z): sum over time of z_t z_{t-k}^T (a BLAS product)
        s = np.swapaxes(lead, -1, -2) @ lagged
        lags.append(s.mean(axis=-3) / (n_samples - k))
    return np.stack(lags, axis=-3)


def _apply_h(core: FloatArray, h: ArrayLike | None) -> FloatArray:
    """Return H^{-1} core H (the change of coordinates of Eqs. 8, 9 and 21)."""
    if h is None:
        return core
    h_arr = np.asarray(h, dtype=float)
    n = core.shape[-1]
    if h_arr.ndim == 0:
        h_arr = h_arr * np.eye(n)
    if h_arr.shape[-2:] != (n, n):
        raise ValueError(f"H must be square of size {n}; got shape {h_arr.shape}")
    h_inv = np.linalg.inv(h_arr)
    return h_inv @ core @ h_arr


def cr_estimate(r: ArrayLike, m: int, h: ArrayLike | None = None) -> FloatArray:
    """Correlation estimator CR(m) of the system matrix, Lee et al. Eq. (9).

    ::

        A_CR(m) = H^{-1} [R(2), ..., R(m+1)] [R(1), ..., R(m)]^+ H

    where ``^+`` is the Moore-Penrose pseudo-inverse: the least-squares solution of
    H^{-1} R(k+1) = A H^{-1} R(k) over k = 1 .. m.

    Parameters
    ----------
    r
        Autocorrelation matrices, shape ``(..., n_lags, n_z, n_z)`` with
        ``n_lags >= m + 2`` (lag 0 is present but unused), as from
        :func:`autocorrelation`.
    m
        Number of lag pairs, ``m >= 1`` (the paper's hyper-parameter).
    h
        Invertible measurement matrix H (``n_z x n_z``, or a scalar); identity if None.

    Returns
    -------
    ndarray, shape ``(..., n_z, n_z)``
        The estimate of A (dimensionless, per sample).
    """
    r_arr = np.asarray(r, dtype=float)
    m = int(m)
    if m < 1:
        raise ValueError(f"m must be >= 1; got {m}")
    if r_arr.ndim < 3 or r_arr.shape[-3] < m + 2:
        raise ValueError(
            f"CR({m}) needs autocorrelations at lags 0..{m + 1}; got shape {r_arr.shape}"
        )
    num = np.concatenate([r_arr[..., k, :, :] for k in range(2, m + 2)], axis=-1)
    den = np.concatenate([r_arr[..., k, :, :] for k in range(1, m + 1)], axis=-1)
    core = num @ np.linalg.pinv(den)
    return _apply_h(core, h)


def cr_estimate_from_data(z: ArrayLike, m: int, h: ArrayLike | None = None) -> FloatArray:
    """CR(m) estimate of A from measurements ``z`` (..., n_trials, n_samples, n_z).

    Convenience for :func:`cr_estimate` applied to :func:`autocorrelation`.
    """
    return cr_estimate(autocorrelation(z, int(m) + 1), m, h)


def ols_estimate(z: ArrayLike, h: ArrayLike | None = None) -> FloatArray:
    """Ordinary least-squares estimate of A, Lee et al. Eq. (21).

    The least-squares solution of ``z[t+1] = Phi^T z[t]`` over all consecutive pairs of
    every trial (trials pooled, no intercept)::

        A_OLS = H^{-1} (sum z_{t+1} z_t^T) (sum z_t z_t^T)^{-1} H,   t = 1 .. N-1

    which is R(1) R(0)^{-1} with both sums taken over the N - 1 regression pairs, exactly
    as in the appendix's derivation; it equals a VAR(1) fit without trend.

    Parameters
    ----------
    z
        Measurements, shape ``(..., n_trials, n_samples, n_z)``.
    h
        Invertible measurement matrix H; identity if None.

    Returns
    -------
    ndarray, shape ``(..., n_z, n_z)``
    """
    arr = _as_series(z)
    if arr.shape[-2] < 2:
        raise ValueError("OLS needs at least two samples per trial")
    lead = arr[..., 1:, :]
    lagged = arr[..., :-1, :]
    s1 = (np.swapaxes(lead, -1, -2) @ lagged).sum(axis=-3)
    s0 = (np.swapaxes(lagged, -1, -2) @ lagged).sum(axis=-3)
    # core = s1 s0^{-1}  <=>  core^T = solve(s0^T, s1^T); s0 is symmetric
    core = np.swapaxes(np.linalg.solve(s0, np.swapaxes(s1, -1, -2)), -1, -2)
    return _apply_h(core, h)


def ols_from_autocorrelation(r: ArrayLike, h: ArrayLike | None = None) -> FloatArray:
    """OLS in its autocorrelation form, Lee et al. Eq. (21): H^{-1} R(1) R(0)^{-1} H.

    Given exact autocorrelations this is the large-sample limit of :func:`ols_estimate`,
    and so exposes its bias: R(0) contains Sigma_v (Eq. 3) while R(1) does not (Eq. 2).

    Parameters
    ----------
    r
        Autocorrelation matrices, shape ``(..., n_lags >= 2, n_z, n_z)``.
    h
        Invertible measurement matrix H; identity if None.
    """
    r_arr = np.asarray(r, dtype=float)
    if r_arr.ndim < 3 or r_arr.shape[-3] < 2:
        raise ValueError(f"OLS needs autocorrelations at lags 0 and 1; got shape {r_arr.shape}")
    r0, r1 = r_arr[..., 0, :, :], r_arr[..., 1, :, :]
    core = np.swapaxes(np.linalg.solve(np.swapaxes(r0, -1, -2), np.swapaxes(r1, -1, -2)), -1, -2)
    return _apply_h(core, h)


def yule_walker_var(
    z: ArrayLike | None, p: int, r: ArrayLike | None = None
) -> tuple[FloatArray, FloatArray]:
    """Multivariate Yule-Walker estimate of a VAR(p) (Lee et al., appendix).

    Solves r = Phi R with r = [R(1), ..., R(p)] and the block-Toeplitz R whose block
    (i, j) is R(j - i) for j >= i and R(i - j)^T otherwise, from the trial-averaged
    autocorrelations of :func:`autocorrelation`.

    Parameters
    ----------
    z
        Measurements (n_trials, n_samples, n_z) (no batch axes).
    p
        Model order, >= 1.
    r
        Precomputed autocorrelations (n_lags > p, n_z, n_z); then ``z`` is not used.

    Returns
    -------
    coefs, sigma_u
        ``coefs[j - 1]`` is A_j (n_z x n_z), and sigma_u = R(0) - sum_j A_j R(j)^T the
        innovation covariance.
    """
    p = int(p)
    if p < 1:
        raise ValueError(f"the VAR order p must be >= 1; got {p}")
    r = autocorrelation(z, p) if r is None else np.asarray(r, dtype=float)
    n = r.shape[-1]
    big = np.empty((n * p, n * p))
    for i in range(p):
        for j in range(p):
            block = r[j - i] if j >= i else r[i - j].T
            big[i * n : (i + 1) * n, j * n : (j + 1) * n] = block
    rhs = np.concatenate([r[k] for k in range(1, p + 1)], axis=-1)
    phi = np.linalg.solve(big.T, rhs.T).T  # phi @ big = rhs
    coefs = np.stack([phi[:, j * n : (j + 1) * n] for j in range(p)])
    sigma = r[0] - sum(coefs[j] @ r[j + 1].T for j in range(p))
    return coefs, sigma


def yule_walker_order(z: ArrayLike, max_order: int) -> tuple[int, FloatArray]:
    """The VAR order in 1..max_order minimising AIC = ln det(Sigma_u) + 2 p n_z^2 / N.

    N is the number of samples of all trials together; Sigma_u is the Yule-Walker
    innovation covariance. Returns (order, the AIC of every order).
    """
    arr = _as_series(z)
    n_obs = arr.shape[-3] * arr.shape[-2]
    n = arr.shape[-1]
    aic = np.empty(int(max_order))
    r = autocorrelation(arr, int(max_order))
    for p in range(1, int(max_order) + 1):
        _, sigma = yule_walker_var(None, p, r=r)
        aic[p - 1] = np.linalg.slogdet(sigma)[1] + 2.0 * p * n * n / n_obs
    return int(np.argmin(aic)) + 1, aic


# --------------------------------------------------------------------------- scalar


def scalar_autocorrelation(z: ArrayLike, max_lag: int) -> FloatArray:
    """Trial-averaged autocorrelation of scalar series, shape (..., max_lag + 1).

    ``z`` has shape ``(..., n_trials, n_samples)``. Same estimator as
    :func:`autocorrelation` with n_z = 1.
    """
    arr = np.asarray(z, dtype=float)
    if arr.ndim < 2:
        raise ValueError(f"z must have shape (..., n_trials, n_samples); got {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError("z contains NaN or infinite values")
    n_samples = arr.shape[-1]
    max_lag = int(max_lag)
    if not 0 <= max_lag < n_samples:
        raise ValueError(
            f"max_lag must satisfy 0 <= max_lag < n_samples = {n_samples}; got {max_lag}"
        )
    # A specialised path (a dot product per lag) that is much faster than the einsum
    # of the vector form on a large batch of scalar series.
    lags = [
        np.einsum("...t,...t->...", arr[..., k:], arr[..., : n_samples - k]).mean(axis=-1)
        / (n_samples - k)
        for k in range(max_lag + 1)
    ]
    return np.stack(lags, axis=-1)


def scalar_cr_estimate(r: ArrayLike, m: int, h: float = 1.0) -> FloatArray:
    """CR(m) estimate of the scalar a from autocorrelations r (..., n_lags), Eq. (9).

    For m = 1 this is R(2)/R(1) (Eq. 16). ``h`` cancels for a scalar system and is
    accepted for symmetry with the vector form.
    """
    r_arr = np.asarray(r, dtype=float)
    return cr_estimate(r_arr[..., None, None], m, None if h == 1.0 else h)[..., 0, 0]


def scalar_ols_estimate(z: ArrayLike) -> FloatArray:
    """OLS estimate of the scalar a (Eqs. 15 and 21) from z (..., n_trials, n_samples)."""
    arr = np.asarray(z, dtype=float)
    if arr.ndim < 2 or arr.shape[-1] < 2:
        raise ValueError(f"z must have shape (..., n_trials, n_samples >= 2); got {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError("z contains NaN or infinite values")
    s1 = np.einsum("...t,...t->...", arr[..., 1:], arr[..., :-1]).sum(axis=-1)
    s0 = np.einsum("...t,...t->...", arr[..., :-1], arr[..., :-1]).sum(axis=-1)
    return s1 / s0


def scalar_ols_expected(
    a: ArrayLike,
    sigma_w: ArrayLike,
    sigma_v: ArrayLike,
    g: float = 1.0,
    h: float = 1.0,
) -> FloatArray:
    """Large-sample limit of the OLS estimate of a, Lee et al. Eq. (17).

    ::

        a_OLS -> R(1)/R(0) = a / (1 + (1 - a^2) sigma_v^2 / (h^2 g^2 sigma_w^2))

    Parameters are broadcast; ``sigma_w > 0``, ``|a| < 1``.
    """
    a_arr = np.asarray(a, dtype=float)
    ratio = np.asarray(sigma_v, dtype=float) ** 2 / (
        h**2 * g**2 * np.asarray(sigma_w, dtype=float) ** 2
    )
    return a_arr / (1.0 + (1.0 - a_arr**2) * ratio)
