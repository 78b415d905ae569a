"""The compiled kernel of the delayed-PID loop simulation, and its exact discretisation.

Tools layer: imports NumPy, Numba, :mod:`quietstance._lti` and
:mod:`quietstance.models.neuromuscular`; knows no study and no batch: :mod:`.batch`
drives it.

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

The kernel (:func:`run_system`) runs one system with its three unit noise sources
("paths") and accumulates, for every quantity of :data:`QUANTITIES`, the 3 x 3 Gram
matrix of the three responses over the analysed window, plus optional example series.
Its arguments are four named tuples, whose fields Numba compiles as typed locals: the
system's discretised coefficients (:class:`.kernel_inputs.SystemCoefficients`), its noise
(:class:`NoiseInputs`), the settings a batch shares (:class:`RunSettings`) and the
arrays it accumulates into (:class:`Accumulators`); quantities, signals and states are
indexed by named constants (``Q_COP``, ``S_TORQUE``, ``X_THETA``, ...).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from .._checks import array, real
from .._lti import zoh_ss
from ..models.neuromuscular import nms_state_space

__all__ = [
    "QUANTITIES",
    "discretised_loop",
    "run_system",
]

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

# the kernel's indices (Numba freezes module-level integers into the compiled code)
(
    Q_COP,
    Q_COM,
    Q_COP_VEL,
    Q_COM_VEL,
    Q_COM_ACC,
    Q_COM_JERK,
    Q_TORQUE_DERIV,
    Q_KP_TERM,
    Q_KI_TERM,
    Q_KD_TERM,
    Q_K_TERM,
    Q_B_TERM,
) = range(len(QUANTITIES))
N_QUANTITIES = len(QUANTITIES)
N_RAW = 2
"""Quantities computed without the differentiator (``rates`` False): COP and COM."""
# the signals the differentiator sees: theta, omega, torque, the three channel outputs
S_THETA, S_OMEGA, S_TORQUE, S_KP, S_KI, S_KD = range(6)
# the continuous states: theta, omega, z = int(theta + n1), y and y' (NMS), f (filter)
X_THETA, X_OMEGA, X_Z, X_Y, X_YDOT, X_F = range(6)


def discretised_loop(
    inv_omega_n: np.ndarray,
    mgh: np.ndarray,
    k: np.ndarray,
    b: np.ndarray,
    inertia: np.ndarray,
    derivative_n: np.ndarray | None,
    dt: float,
) -> tuple[np.ndarray, np.ndarray]:
    """Return the loop's exact ZOH discretisation for a batch of B systems (module doc).

    States: theta, omega, z (integral of theta + n1), y, y' (NMS output and its
    derivative, :func:`quietstance.models.neuromuscular.nms_state_space`), and with the
    derivative filter f (the filtered sensed angle). Inputs: the delayed neural command
    u, n1, n2, n3.

    Parameters
    ----------
    inv_omega_n, mgh, k, b, inertia : ndarray, shape (B,)
        1/wn (s), m g h (N m/rad), K (N m/rad), B (N m s/rad) and I (kg m^2).
    derivative_n : ndarray, shape (B,), or None
        The derivative filter's N (rad/s); None for the ideal derivative (5 states).
    dt : float
        Step (s), > 0.

    Returns
    -------
    phi : ndarray, shape (B, n, n)
        e^{A dt}, n = 5 (ideal derivative) or 6.
    gamma : ndarray, shape (B, n, 4)
        The input matrix of [u, n1, n2, n3] held over the step.

    Examples
    --------
    >>> one = lambda v: np.full(1, v)
    >>> phi, gam = discretised_loop(one(0.1), one(500.0), one(600.0), one(5.0), one(55.0),
    ...                             None, 0.001)
    >>> phi.shape, gam.shape
    ((1, 5, 5), (1, 5, 4))
    """
    checked = {
        name: array(name, value, ndim=1, minimum=0, strict=name in ("inv_omega_n", "inertia"))
        for name, value in (("inv_omega_n", inv_omega_n), ("mgh", mgh), ("k", k), ("b", b),
                            ("inertia", inertia))
    }  # fmt: skip
    if derivative_n is not None:
        checked["derivative_n"] = array(
            "derivative_n", derivative_n, ndim=1, minimum=0, strict=True
        )
    lengths = {name: v.size for name, v in checked.items()}
    if len(set(lengths.values())) > 1:
        raise ValueError(f"the arguments of one batch must have one length; got {lengths}")
    inv_omega_n, mgh, k, b, inertia = (checked[n] for n in ("inv_omega_n", "mgh", "k", "b",
                                                               "inertia"))  # fmt: skip
    derivative_n = checked.get("derivative_n")
    dt = real("dt", dt, minimum=0, strict=True)
    bsz = np.shape(inertia)[0]
    n = 5 if derivative_n is None else 6
    a = np.zeros((bsz, n, n))
    bu = np.zeros((bsz, n, 4))
    a[:, X_THETA, X_OMEGA] = 1.0
    a[:, X_OMEGA, X_THETA] = (mgh - k) / inertia
    a[:, X_OMEGA, X_OMEGA] = -b / inertia
    a[:, X_OMEGA, X_Y] = -1.0 / inertia
    bu[:, X_OMEGA, 3] = -1.0 / inertia  # n3 adds to the torque
    a[:, X_Z, X_THETA] = 1.0
    bu[:, X_Z, 1] = 1.0  # z' = theta + n1
    a_nms, b_nms, _ = nms_state_space(inv_omega_n)
    a[:, X_Y : X_YDOT + 1, X_Y : X_YDOT + 1] = a_nms
    bu[:, X_Y : X_YDOT + 1, 0] = b_nms[:, :, 0]  # NMS input: delayed command + n2
    bu[:, X_Y : X_YDOT + 1, 2] = b_nms[:, :, 0]
    if derivative_n is not None:
        a[:, X_F, X_THETA] = derivative_n
        a[:, X_F, X_F] = -derivative_n
        bu[:, X_F, 1] = derivative_n
    return zoh_ss(a, bu, dt)


CHUNK = 1024
"""Steps each path runs before the kernel adds the chunk to the Gram sums."""


@njit(cache=True)
def run_system(system, noise, settings, acc):  # pragma: no cover
    """Run one system with its three unit noise sources over every step (module doc).

    ``system`` (:class:`SystemCoefficients`), ``noise`` (:class:`NoiseInputs`),
    ``settings`` (:class:`RunSettings`); ``acc`` (:class:`Accumulators`) is
    accumulated in place. The paths are independent, so an inactive source leaves the
    others unchanged; with ``settings.rates`` False the quantities after COP and COM
    stay zero (COP and COM do not depend on them).

    The paths run one after another over chunks of :data:`CHUNK` steps, each path's
    state held in scalars; the Gram sums are then accumulated over the chunk step by
    step, in the order of the steps, so that every sum adds the same terms in the same
    order as a step-by-step loop over the three paths would.
    """
    phi, gam_u, gam_n = system.phi, system.gam_u, system.gam_n
    kp, ki, kd, dn = system.kp, system.ki, system.kd, system.derivative_n
    kk, bb = system.k, system.b
    mg, mgh, h, inertia = system.mg, system.mgh, system.h, system.inertia
    delay, nms_b, nms_a = system.delay, system.nms_b, system.nms_a
    xi, ou_a, ou_c, active = noise.xi, noise.ou_a, noise.ou_c, noise.active
    filtered, rates, sos, dt = settings.filtered, settings.rates, settings.sos, settings.dt
    n_transient, ex_stride = settings.n_transient, settings.ex_stride
    covariances = settings.covariances
    gram, sums, examples, ex_rows = acc.gram, acc.sums, acc.examples, acc.example_rows
    n = phi.shape[0]
    six = n == 6
    n_steps = xi.shape[0] - 1
    n_sec = sos.shape[0]
    n_q = N_QUANTITIES if rates else N_RAW
    inv_dt = 1.0 / dt
    n_ex = examples.shape[2]
    # the coefficients as scalars (a 5-state system's sixth row and column unused)
    p = np.zeros((6, 6))
    p[:n, :n] = phi
    gu = np.zeros(6)
    gu[:n] = gam_u
    gn = np.zeros((3, 6))
    gn[:, :n] = gam_n
    p00, p01, p02, p03, p04, p05 = p[0, 0], p[0, 1], p[0, 2], p[0, 3], p[0, 4], p[0, 5]
    p10, p11, p12, p13, p14, p15 = p[1, 0], p[1, 1], p[1, 2], p[1, 3], p[1, 4], p[1, 5]
    p20, p21, p22, p23, p24, p25 = p[2, 0], p[2, 1], p[2, 2], p[2, 3], p[2, 4], p[2, 5]
    p30, p31, p32, p33, p34, p35 = p[3, 0], p[3, 1], p[3, 2], p[3, 3], p[3, 4], p[3, 5]
    p40, p41, p42, p43, p44, p45 = p[4, 0], p[4, 1], p[4, 2], p[4, 3], p[4, 4], p[4, 5]
    p50, p51, p52, p53, p54, p55 = p[5, 0], p[5, 1], p[5, 2], p[5, 3], p[5, 4], p[5, 5]
    gu0, gu1, gu2, gu3, gu4, gu5 = gu[0], gu[1], gu[2], gu[3], gu[4], gu[5]
    kdn = kd * dn
    nb0, nb1, nb2, na1, na2 = nms_b[0], nms_b[1], nms_b[2], nms_a[1], nms_a[2]
    # each path's state between chunks
    xs = np.zeros((3, 6))
    nvp3 = np.zeros(3)
    for s in range(3):
        nvp3[s] = xi[0, s]
    # the delayed P, I and D commands (without rates only their sum)
    ring = np.zeros((3, delay, 3 if rates else 1))
    cz = np.zeros((3, 3, 2))  # channel NMS filter states (direct form II transposed)
    dz = np.zeros((3, 6, n_sec, 2))  # differentiator states
    dprev = np.zeros((3, 6))
    sig = np.zeros(6)
    der = np.zeros(6)
    qv = np.zeros(N_QUANTITIES)
    # the chunk's quantities of the three paths, for the Gram sums (zero: inactive)
    qbuf = np.zeros((n_q if covariances else 0, 3, CHUNK))
    for c0 in range(0, n_steps, CHUNK):
        c1 = min(c0 + CHUNK, n_steps)
        for s in range(3):
            if not active[s]:
                continue
            is_n1 = s == 0
            is_n3 = s == 2
            oa = ou_a[s]
            oc = ou_c[s]
            g0, g1, g2, g3, g4, g5 = gn[s, 0], gn[s, 1], gn[s, 2], gn[s, 3], gn[s, 4], gn[s, 5]
            x0, x1, x2, x3, x4, x5 = xs[s, 0], xs[s, 1], xs[s, 2], xs[s, 3], xs[s, 4], xs[s, 5]
            nvp = nvp3[s]
            slot = c0 % delay
            # the next example sample, and the step that gives it
            first = c0 - n_transient
            ex_i = 0 if first <= 0 else (first + ex_stride - 1) // ex_stride
            ex_at = n_transient + ex_i * ex_stride
            for step in range(c0, c1):
                nv = oa * nvp + oc * xi[step + 1, s]
                n1 = nv if is_n1 else 0.0
                n1p = nvp if is_n1 else 0.0
                n3 = nv if is_n3 else 0.0
                nvp = nv
                theta = x0
                omega = x1
                e = theta + n1
                cp = kp * e
                ci = ki * x2
                if filtered:
                    cd = kdn * (e - x5)
                else:
                    cd = kd * (omega + (n1 - n1p) * inv_dt)
                if rates:  # each channel's delayed command, for its own output
                    dp = ring[s, slot, 0]
                    di = ring[s, slot, 1]
                    dd = ring[s, slot, 2]
                    ring[s, slot, 0] = cp
                    ring[s, slot, 1] = ci
                    ring[s, slot, 2] = cd
                    u = dp + di + dd
                else:  # only their sum, (P + I) + D as above
                    dp = di = dd = 0.0
                    u = ring[s, slot, 0]
                    ring[s, slot, 0] = cp + ci + cd
                slot += 1
                if slot == delay:
                    slot = 0
                torque = x3 + kk * theta + bb * omega + n3
                # x <- Phi x + Gamma [u, n]: each row summed in the order of the columns
                y0 = gu0 * u + g0 * nv + p00 * x0 + p01 * x1 + p02 * x2 + p03 * x3 + p04 * x4
                y1 = gu1 * u + g1 * nv + p10 * x0 + p11 * x1 + p12 * x2 + p13 * x3 + p14 * x4
                y2 = gu2 * u + g2 * nv + p20 * x0 + p21 * x1 + p22 * x2 + p23 * x3 + p24 * x4
                y3 = gu3 * u + g3 * nv + p30 * x0 + p31 * x1 + p32 * x2 + p33 * x3 + p34 * x4
                y4 = gu4 * u + g4 * nv + p40 * x0 + p41 * x1 + p42 * x2 + p43 * x3 + p44 * x4
                if six:
                    y0 += p05 * x5
                    y1 += p15 * x5
                    y2 += p25 * x5
                    y3 += p35 * x5
                    y4 += p45 * x5
                    x5 = (
                        gu5 * u + g5 * nv + p50 * x0 + p51 * x1 + p52 * x2 + p53 * x3
                        + p54 * x4 + p55 * x5
                    )  # fmt: skip
                x0, x1, x2, x3, x4 = y0, y1, y2, y3, y4
                analysed = step >= n_transient
                if rates:
                    # channel outputs: the NMS filter on each delayed command
                    sig[S_THETA] = theta
                    sig[S_OMEGA] = omega
                    sig[S_TORQUE] = torque
                    for c in range(3):
                        cin = dp if c == 0 else (di if c == 1 else dd)
                        cout = nb0 * cin + cz[s, c, 0]
                        cz[s, c, 0] = nb1 * cin - na1 * cout + cz[s, c, 1]
                        cz[s, c, 1] = nb2 * cin - na2 * cout
                        sig[S_KP + c] = cout
                    # the differentiator on the six signals
                    for g in range(6):
                        v = sig[g]
                        for sec in range(n_sec):
                            out = sos[sec, 0] * v + dz[s, g, sec, 0]
                            dz[s, g, sec, 0] = (
                                sos[sec, 1] * v - sos[sec, 4] * out + dz[s, g, sec, 1]
                            )
                            dz[s, g, sec, 1] = sos[sec, 2] * v - sos[sec, 5] * out
                            v = out
                        der[g] = (v - dprev[s, g]) * inv_dt
                        dprev[s, g] = v
                if not analysed:
                    continue
                qv[Q_COP] = torque / mg
                qv[Q_COM] = h * theta
                if rates:
                    qv[Q_COP_VEL] = der[S_TORQUE] / mg
                    qv[Q_COM_VEL] = h * der[S_THETA]
                    qv[Q_COM_ACC] = h * der[S_OMEGA]  # D(COM velocity h omega)
                    # D(h theta''), Eq. A.1
                    qv[Q_COM_JERK] = h * (mgh * der[S_THETA] - der[S_TORQUE]) / inertia
                    qv[Q_TORQUE_DERIV] = der[S_TORQUE]
                    qv[Q_KP_TERM] = der[S_KP]
                    qv[Q_KI_TERM] = der[S_KI]
                    qv[Q_KD_TERM] = der[S_KD]
                    qv[Q_K_TERM] = kk * der[S_THETA]
                    qv[Q_B_TERM] = bb * der[S_OMEGA]
                if covariances:
                    k = step - c0
                    for qi in range(n_q):
                        qbuf[qi, s, k] = qv[qi]
                if step == ex_at and ex_i < n_ex:
                    for qi in range(n_q):
                        row = ex_rows[qi]
                        if row >= 0:
                            examples[row, s, ex_i] = qv[qi]
                    ex_i += 1
                    ex_at += ex_stride
            xs[s, 0], xs[s, 1], xs[s, 2], xs[s, 3], xs[s, 4], xs[s, 5] = x0, x1, x2, x3, x4, x5
            nvp3[s] = nvp
        if covariances and c1 > n_transient:
            # the Gram sums over the chunk's analysed steps, in the order of the steps
            # (each sum held in a scalar over the chunk: the same additions)
            k0 = max(c0, n_transient) - c0
            for qi in range(n_q):
                s0, s1, s2 = sums[qi, 0], sums[qi, 1], sums[qi, 2]
                g00, g01, g02 = gram[qi, 0, 0], gram[qi, 0, 1], gram[qi, 0, 2]
                g11, g12, g22 = gram[qi, 1, 1], gram[qi, 1, 2], gram[qi, 2, 2]
                for k in range(k0, c1 - c0):
                    q0 = qbuf[qi, 0, k]
                    q1 = qbuf[qi, 1, k]
                    q2 = qbuf[qi, 2, k]
                    s0 += q0
                    s1 += q1
                    s2 += q2
                    g00 += q0 * q0
                    g01 += q0 * q1
                    g02 += q0 * q2
                    g11 += q1 * q1
                    g12 += q1 * q2
                    g22 += q2 * q2
                sums[qi, 0], sums[qi, 1], sums[qi, 2] = s0, s1, s2
                gram[qi, 0, 0], gram[qi, 0, 1], gram[qi, 0, 2] = g00, g01, g02
                gram[qi, 1, 1], gram[qi, 1, 2], gram[qi, 2, 2] = g11, g12, g22
