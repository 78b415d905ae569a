"""The four named tuples the compiled kernel (:func:`.kernel.run_system`) takes.

Tools layer: imports NumPy; knows no study. Numba compiles their fields as typed locals.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

__all__ = ["Accumulators", "NoiseInputs", "RunSettings", "SystemCoefficients"]


class SystemCoefficients(NamedTuple):
    """One system's coefficients for :func:`run_system`.

    Attributes
    ----------
    phi : ndarray, shape (n, n)
        Discrete state matrix (:func:`discretised_loop`), n = 5 or 6 states.
    gam_u : ndarray, shape (n,)
        Input vector of the delayed neural command.
    gam_n : ndarray, shape (3, n)
        Input vectors of the three noises n1, n2, n3.
    kp, ki, kd : float
        Neural gains (N m/rad, N m/(rad s), N m s/rad).
    k, b : float
        Passive stiffness (N m/rad) and damping (N m s/rad).
    derivative_n : float
        Derivative filter coefficient N (rad/s); 0 (unused) for the ideal derivative.
    mg, mgh, h, inertia : float
        m g (N), m g h (N m/rad), h (m) and I (kg m^2) of the pendulum.
    delay : int
        The neural delay in steps, >= 1.
    nms_b, nms_a : ndarray, shape (3,)
        The discrete NMS filter of each channel's output (``lfilter``'s b and a).

    Examples
    --------
    >>> c = SystemCoefficients(np.eye(5), np.zeros(5), np.zeros((3, 5)), 100.0, 0.0,
    ...                        200.0, 600.0, 5.0, 0.0, 588.6, 500.3, 0.85, 55.0, 80,
    ...                        np.zeros(3), np.array([1.0, 0.0, 0.0]))
    >>> c.delay, c.kd
    (80, 200.0)
    """

    phi: np.ndarray
    gam_u: np.ndarray
    gam_n: np.ndarray
    kp: float
    ki: float
    kd: float
    k: float
    b: float
    derivative_n: float
    mg: float
    mgh: float
    h: float
    inertia: float
    delay: int
    nms_b: np.ndarray
    nms_a: np.ndarray


class NoiseInputs(NamedTuple):
    """One system's noise for :func:`run_system`.

    Attributes
    ----------
    xi : ndarray, shape (n_steps + 1, 3)
        Row 0 the noises at step -1, then the innovations, so that
        n[k] = ou_a n[k-1] + ou_c xi[k].
    ou_a, ou_c : ndarray, shape (3,)
        The OU recursion's coefficients (ou_a = 0, ou_c = 1 passes given noise values
        through unchanged).
    active : ndarray of bool, shape (3,)
        The sources simulated; an inactive source's responses stay zero.

    Examples
    --------
    >>> n = NoiseInputs(np.zeros((11, 3)), np.zeros(3), np.ones(3), np.ones(3, bool))
    >>> n.xi.shape[0] - 1  # steps
    10
    """

    xi: np.ndarray
    ou_a: np.ndarray
    ou_c: np.ndarray
    active: np.ndarray


class RunSettings(NamedTuple):
    """The settings :func:`run_system` shares across a batch.

    Attributes
    ----------
    filtered : bool
        The derivative filter (True) or the ideal derivative.
    rates : bool
        False: only COP and COM are computed (the first :data:`N_RAW` quantities),
        without the differentiator; the others stay zero.
    sos : ndarray, shape (n_sections, 6)
        The differentiator's smoothing filter as second-order sections.
    dt : float
        Step (s).
    n_transient : int
        Steps discarded before the analysed window.
    ex_stride : int
        Keep every ``ex_stride``-th sample of the example series, >= 1.
    covariances : bool
        Accumulate the Gram sums (False: they stay zero, for a caller that keeps only
        the example series).

    Examples
    --------
    >>> RunSettings(False, True, np.zeros((1, 6)), 0.001, 1000, 1, True).dt
    0.001
    """

    filtered: bool
    rates: bool
    sos: np.ndarray
    dt: float
    n_transient: int
    ex_stride: int
    covariances: bool


class Accumulators(NamedTuple):
    """The arrays :func:`run_system` accumulates into, in place.

    Attributes
    ----------
    gram : ndarray, shape (Q, 3, 3)
        Sums of products of the three responses of each quantity (upper triangle).
    sums : ndarray, shape (Q, 3)
        Sums of the responses.
    examples : ndarray, shape (R, 3, n_ex)
        Example series of R quantities (n_ex may be 0).
    example_rows : ndarray of int, shape (Q,)
        The row of ``examples`` that keeps each quantity's series, -1 for none.

    Examples
    --------
    >>> a = Accumulators(np.zeros((12, 3, 3)), np.zeros((12, 3)), np.zeros((2, 3, 0)),
    ...                  np.array([0, 1] + [-1] * 10))
    >>> a.gram.shape, a.examples.shape
    ((12, 3, 3), (2, 3, 0))
    """

    gram: np.ndarray
    sums: np.ndarray
    examples: np.ndarray
    example_rows: np.ndarray
