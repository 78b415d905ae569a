"""The Whittle negative log-likelihood, its gradient and information, compiled.

Tools layer: imports NumPy and Numba; knows no study. :mod:`.whittle` calls it with the
spectrum and derivatives of :meth:`.whittle_spectrum.SpectrumModel.evaluate`.
"""

from __future__ import annotations

import numpy as np
from numba import njit

__all__ = ["whittle_score"]


@njit(cache=True)
def whittle_score(spec, ds, counts, power, diff, info):  # pragma: no cover
    """-l = sum_b c_b log S_D + I_b / S_D, its gradient and (``info``) F = sum c g g^T.

    ``spec`` and ``ds`` from :meth:`SpectrumModel.evaluate` (g = ds / spec, the
    derivatives of log S); ``counts``, ``power`` the ordinates and periodogram sums per
    bin; ``diff`` the differencing's D(f). A spectrum not finite and positive gives
    -l = 1e30 and a zero gradient.
    """
    n_d, nf = ds.shape
    grad = np.zeros(n_d)
    fisher = np.zeros((n_d, n_d))
    g = np.empty(n_d)
    value = 0.0
    for j in range(nf):
        sd = spec[j] * diff[j]
        if not (sd > 0.0 and np.isfinite(sd)):
            return 1e30, np.zeros(n_d), fisher
        ratio = power[j] / sd
        value += counts[j] * np.log(sd) + ratio
        weight = counts[j] - ratio
        inv = 1.0 / spec[j]
        for m in range(n_d):
            g[m] = ds[m, j] * inv
            grad[m] += weight * g[m]
        if info:
            for m in range(n_d):
                cg = counts[j] * g[m]
                for n in range(m + 1):
                    fisher[m, n] += cg * g[n]
    if info:
        for m in range(n_d):
            for n in range(m):
                fisher[n, m] = fisher[m, n]
    return value, grad, fisher
