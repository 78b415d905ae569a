"""The compiled kernel of the delayed-PID loop simulation, and its exact discretisation.

Tools layer: imports NumPy, SciPy's linalg and Numba; knows no study. :mod:`.batch` drives it.

The loop of :mod:`quietstance.models.pendulum_loop` is discretised exactly for inputs
held over each step (zero-order hold):

* the continuous part -- pendulum, integrator of the PID, NMS filter (and the derivative
  filter when chosen) -- by the matrix exponential of the augmented [A B; 0 0] dt;
* the delay tau as an exact integer buffer of tau/dt samples of the neural command;
* each noise as a unit-variance Ornstein-Uhlenbeck (OU) process by its exact recursion
  n[k] = a n[k-1] + sqrt(1 - a^2) xi[k], a = exp(-dt/tc), started from its stationary
  distribution; the ideal derivative of the sensory noise enters the D term as its
  increment over the step, (n1[k] - n1[k-1])/dt, whose effect after the NMS filter
  converges as dt -> 0.

"Exact" means exact for inputs held over each step: the OU samples and the delayed
neural command are piecewise constant, which is equivalent to an extra half-step of
delay (0.5 ms at dt = 1 ms).

The kernel (:func:`_run_system`) runs one system with its three unit noise sources
("paths") and accumulates, for every quantity of :data:`QUANTITIES`, the 3 x 3 Gram
matrix of the three responses over the analysed window, plus optional example series.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numba import njit
from scipy.linalg import expm

from .._checks import array, integer, real
from .._lti import ss2tf

if TYPE_CHECKING:
    from .batch import BatchSystems

__all__ = ["QUANTITIES", "SOURCES", "ou_from_innovations", "ou_innovations"]

SOURCES = ("n1", "n2", "n3")
"""The three noise sources: sensory (rad), motor (N m), neuro-mechanical (N m)."""

QUANTITIES = {
    "cop": "m",
    "com": "m",
    "cop_vel": "m/s",
    "com_vel": "m/s",
    "com_acc": "m/s^2",
    "com_jerk": "m/s^3",
    "torque_deriv": "N m/s",
    "kp_term": "N m/s",
    "ki_term": "N m/s",
    "kd_term": "N m/s",
    "k_term": "N m/s",
    "b_term": "N m/s",
}
"""The simulated output quantities, in the kernel's order, and their SI units."""


def _continuous_core(systems: BatchSystems, filtered: bool) -> tuple[np.ndarray, np.ndarray]:
    """Return A (B, n, n) and the input matrix (B, n, 4) for [u_delayed, n1, n2, n3].

    States: theta, omega, z (integral of theta + n1), y, y' (NMS output and its
    derivative), and with the derivative filter f (the filtered sensed angle).
    """
    bsz = systems.size
    n = 6 if filtered else 5
    a = np.zeros((bsz, n, n))
    bu = np.zeros((bsz, n, 4))
    wn = 1.0 / systems.inv_omega_n
    mgh = systems.m * systems.g * systems.h
    inertia = systems.inertia
    a[:, 0, 1] = 1.0
    a[:, 1, 0] = (mgh - systems.k) / inertia
    a[:, 1, 1] = -systems.b / inertia
    a[:, 1, 3] = -1.0 / inertia
    bu[:, 1, 3] = -1.0 / inertia  # n3 adds to the torque
    a[:, 2, 0] = 1.0
    bu[:, 2, 1] = 1.0  # z' = theta + n1
    a[:, 3, 4] = 1.0
    a[:, 4, 3] = -(wn**2)
    a[:, 4, 4] = -2.0 * wn
    bu[:, 4, 0] = wn**2  # NMS input: delayed command + n2
    bu[:, 4, 2] = wn**2
    if filtered:
        nf = systems.derivative_n
        a[:, 5, 0] = nf
        a[:, 5, 5] = -nf
        bu[:, 5, 1] = nf
    return a, bu


def _discretise(a: np.ndarray, bu: np.ndarray, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """Discretise with a zero-order hold: Phi = e^{A dt}, Gamma = int_0^dt e^{A s} ds B."""
    bsz, n, _ = a.shape
    m = bu.shape[2]
    aug = np.zeros((bsz, n + m, n + m))
    aug[:, :n, :n] = a
    aug[:, :n, n:] = bu
    e = expm(aug * dt)
    return e[:, :n, :n], e[:, :n, n:]


def _nms_filter(inv_omega_n: float, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """Return the discrete NMS filter (ZOH) as lfilter coefficients (b, a).

    Identical to the NMS block of the discretised core, because the NMS states do not
    depend on the other states (the augmented matrix is block triangular).
    """
    wn = 1.0 / inv_omega_n
    a = np.array([[0.0, 1.0], [-(wn**2), -2.0 * wn]])
    bu = np.array([[0.0], [wn**2]])
    phi, gam = _discretise(a[None], bu[None], dt)
    num, den = ss2tf(phi[0], gam[0], np.array([[1.0, 0.0]]), np.zeros((1, 1)))
    return num[0], den


@njit(cache=True)
def _run_system(
    phi,
    gam_u,
    gam_n,
    gains,
    filtered,
    body,
    delay,
    xi,
    ou_a,
    ou_c,
    nms_b,
    nms_a,
    sos,
    dt,
    n_transient,
    gram,
    sums,
    examples,
    ex_stride,
    active,
    rates,
):  # pragma: no cover
    """Run one system with its three unit noise sources over every step (module doc).

    gains = (kp, ki, kd, k, b, derivative_n); body = (m g, m g h, h, inertia);
    xi (n_steps + 1, 3): row 0 the noises at step -1, then the innovations, so that
    n[k] = ou_a n[k-1] + ou_c xi[k] (ou_a = 0, ou_c = 1 passes given noise values
    through unchanged); gram (Q, 3, 3), sums (Q, 3) and examples (Q, 3, n_ex) are
    accumulated in place. active (3,): the sources simulated; an inactive source's
    responses stay zero (the paths are independent, so the others are unchanged).
    rates False: only COP and COM (quantities 0 and 1) are computed, without the
    differentiator; the others stay zero (COP and COM do not depend on them).
    """
    kp, ki, kd, kk, bb, dn = gains[0], gains[1], gains[2], gains[3], gains[4], gains[5]
    mg, mgh, h, inertia = body[0], body[1], body[2], body[3]
    n = phi.shape[0]
    n_steps = xi.shape[0] - 1
    nvp3 = np.zeros(3)
    for s in range(3):
        nvp3[s] = xi[0, s]
    n_sec = sos.shape[0]
    x = np.zeros((3, n))
    xn = np.zeros(n)
    buf = np.zeros((3, 3, delay))
    cz = np.zeros((3, 3, 2))  # channel NMS filter states (direct form II transposed)
    dz = np.zeros((3, 6, n_sec, 2))  # differentiator states
    dprev = np.zeros((3, 6))
    sig = np.zeros(6)
    der = np.zeros(6)
    q = np.zeros((3, 12))
    n_q = 12 if rates else 2
    inv_dt = 1.0 / dt
    n_ex = examples.shape[2]
    for step in range(n_steps):
        slot = step % delay
        analysed = step >= n_transient
        for s in range(3):
            if not active[s]:
                continue
            nvp = nvp3[s]
            nv = ou_a[s] * nvp + ou_c[s] * xi[step + 1, s]
            nvp3[s] = nv
            n1 = nv if s == 0 else 0.0
            n1p = nvp if s == 0 else 0.0
            n3 = nv if s == 2 else 0.0
            theta = x[s, 0]
            omega = x[s, 1]
            e = theta + n1
            dp = buf[s, 0, slot]
            di = buf[s, 1, slot]
            dd = buf[s, 2, slot]
            buf[s, 0, slot] = kp * e
            buf[s, 1, slot] = ki * x[s, 2]
            if filtered:
                buf[s, 2, slot] = kd * dn * (e - x[s, 5])
            else:
                buf[s, 2, slot] = kd * (omega + (n1 - n1p) * inv_dt)
            torque = x[s, 3] + kk * theta + bb * omega + n3
            u = dp + di + dd
            for i in range(n):
                acc = gam_u[i] * u + gam_n[s, i] * nv
                for j in range(n):
                    acc += phi[i, j] * x[s, j]
                xn[i] = acc
            # channel outputs: the NMS filter on each delayed command
            sig[0] = theta
            sig[1] = omega
            sig[2] = torque
            for c in range(3):
                cin = dp if c == 0 else (di if c == 1 else dd)
                cout = nms_b[0] * cin + cz[s, c, 0]
                cz[s, c, 0] = nms_b[1] * cin - nms_a[1] * cout + cz[s, c, 1]
                cz[s, c, 1] = nms_b[2] * cin - nms_a[2] * cout
                sig[3 + c] = cout
            if analysed and not rates:
                q[s, 0] = torque / mg
                q[s, 1] = h * theta
            # the differentiator on the six signals
            for g in range(6 if rates else 0):
                v = sig[g]
                for sec in range(n_sec):
                    out = sos[sec, 0] * v + dz[s, g, sec, 0]
                    dz[s, g, sec, 0] = sos[sec, 1] * v - sos[sec, 4] * out + dz[s, g, sec, 1]
                    dz[s, g, sec, 1] = sos[sec, 2] * v - sos[sec, 5] * out
                    v = out
                der[g] = (v - dprev[s, g]) * inv_dt
                dprev[s, g] = v
            if analysed and rates:
                q[s, 0] = torque / mg
                q[s, 1] = h * theta
                q[s, 2] = der[2] / mg
                q[s, 3] = h * der[0]
                q[s, 4] = h * der[1]  # D(COM velocity h omega)
                q[s, 5] = h * (mgh * der[0] - der[2]) / inertia  # D(h theta''), Eq. A.1
                q[s, 6] = der[2]
                q[s, 7] = der[3]
                q[s, 8] = der[4]
                q[s, 9] = der[5]
                q[s, 10] = kk * der[0]
                q[s, 11] = bb * der[1]
            for i in range(n):
                x[s, i] = xn[i]
        if analysed:
            for qi in range(n_q):
                q0 = q[0, qi]
                q1 = q[1, qi]
                q2 = q[2, qi]
                sums[qi, 0] += q0
                sums[qi, 1] += q1
                sums[qi, 2] += q2
                gram[qi, 0, 0] += q0 * q0
                gram[qi, 0, 1] += q0 * q1
                gram[qi, 0, 2] += q0 * q2
                gram[qi, 1, 1] += q1 * q1
                gram[qi, 1, 2] += q1 * q2
                gram[qi, 2, 2] += q2 * q2
            idx = step - n_transient
            if idx % ex_stride == 0 and idx // ex_stride < n_ex:
                for qi in range(n_q):
                    for s in range(3):
                        examples[qi, s, idx // ex_stride] = q[s, qi]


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
