"""The three unit noise sources of the loop simulation: their draws and OU recursion.

Tools layer: imports NumPy; knows no study.

Each source is a unit-variance Ornstein-Uhlenbeck (OU) process simulated by its exact
recursion n[k] = a n[k-1] + sqrt(1 - a^2) xi[k], a = exp(-dt/tc), started from its
stationary distribution. :func:`ou_innovations` draws xi; the compiled kernel
(:func:`quietstance.simulation.kernel.run_system`) runs the recursion inside its loop,
and :func:`ou_from_innovations` is its NumPy reference.
"""

from __future__ import annotations

import numpy as np

from .._checks import array, integer, real

__all__ = ["SOURCES", "ou_from_innovations", "ou_innovations"]

SOURCES = ("n1", "n2", "n3")
"""The three noise sources: sensory (rad), motor (N m), neuro-mechanical (N m)."""


def ou_innovations(rng: np.random.Generator, n_steps: int) -> np.ndarray:
    """Draw the innovations of one simulation's three unit OU noises.

    Row 0 gives the stationary values at step -1 (N(0, 1)); rows 1.. the innovations xi
    of n[k] = a n[k-1] + sqrt(1 - a^2) xi[k], a = exp(-dt / tc), the exact recursion.
    The generator fills the array row by row (step-major), so the draws depend on
    nothing but the simulation's identity and length.

    Parameters
    ----------
    rng : numpy.random.Generator
        The simulation's generator.
    n_steps : int
        Number of steps, >= 1.

    Returns
    -------
    ndarray, shape (n_steps + 1, 3)
        Standard normals.

    Examples
    --------
    >>> ou_innovations(np.random.default_rng(0), 5).shape
    (6, 3)
    """
    return rng.standard_normal((integer("n_steps", n_steps, minimum=1) + 1, 3))


def ou_from_innovations(xi: np.ndarray, taus: np.ndarray, dt: float) -> np.ndarray:
    """Compute the unit OU noises from their innovations (a NumPy reference).

    The kernel computes the same values inside its loop; this is the reference the
    tests compare it with.

    Parameters
    ----------
    xi : ndarray, shape (n_steps + 1, 3)
        Innovations (:func:`ou_innovations`).
    taus : ndarray, shape (3,)
        Time constants of the three noises (s), > 0.
    dt : float
        Step (s), > 0.

    Returns
    -------
    ndarray, shape (n_steps + 1, 3)
        Unit-variance OU series, row 0 at step -1.

    Examples
    --------
    >>> xi = ou_innovations(np.random.default_rng(0), 50_000)
    >>> n = ou_from_innovations(xi, np.array([0.01, 0.01, 0.01]), 0.001)
    >>> bool(np.allclose(n.std(axis=0), 1.0, atol=0.05))  # unit variance
    True
    """
    xi = array("xi", xi, ndim=2)
    taus = array("taus", taus, ndim=1, minimum=0, strict=True)
    dt = real("dt", dt, minimum=0, strict=True)
    out = np.empty_like(xi)
    out[0] = xi[0]
    for s in range(3):
        a = np.exp(-dt / taus[s])
        for k in range(1, xi.shape[0]):
            out[k, s] = a * out[k - 1, s] + np.sqrt(1.0 - a * a) * xi[k, s]
    return out
