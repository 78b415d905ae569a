"""An independent oracle: Masani's delayed-PID loop in continuous time, seen by a lab.

Test helper, imports NumPy, Numba and SciPy only: no code of quietstance. The body, the
PID with its exact delay and the neuromuscular (NMS) filter are integrated by classical
RK4 at a fine step h; the delayed command at RK4's half steps comes from the stored
history by cubic Hermite interpolation (the command's derivative is known from the state),
so the delay is exact to O(h^4). The white disturbance torque is piecewise constant over
each step (flat spectrum far beyond the lab's band). The lab then records the lean and
the ankle torque through a low-pass filter (Butterworth, zero-phase or causal) and keeps
every (1 / (h fs))-th sample.

State x = (theta, theta', int theta, y, y', w, w', int w), y the NMS output of the
lean's PID command, w that of the delayed sensory noise n1 (the noise the controller
sees added to the lean)::

    I theta'' = m g h theta - T,   T = K theta + B theta' + y + Kp w + Ki int w + Kd w' + d
    y'' = wn^2 (u(t - tau) + n2 - y) - 2 wn y',   u = Kp theta + Ki int theta + Kd theta'
    w'' = wn^2 (n1(t - tau) - w) - 2 wn w'

so that the torque is NMS [e^{-s tau} PID (theta + n1) + n2] + K theta + B theta' + d:
the NMS filter and the PID are linear, so PID acts on the filtered n1 (w), whose rate
w' is a state, and no derivative of the rough OU n1 is needed. n1 is held over each
step and delayed by whole steps (tau / h), exactly.
"""

from __future__ import annotations

import numpy as np
from numba import njit
from scipy.signal import butter, lfilter, sosfilt, sosfiltfilt

AVERAGE = {"m": 59.2, "h": 0.846, "inertia": 55.2}
"""Masani et al.'s average pendulum (Appendix 2; config masani2014.simulation.pendulums)."""

MASANI = {"k": 600.0, "b": 5.0, "kp": 100.0, "ki": 100.0, "kd": 200.0}
"""The reviewer's loop: K, B (passive), Kp, Ki, Kd (N m/rad, N m s/rad, N m/(rad s))."""


@njit(cache=False)
def _deriv(x, u_del, d, p, m=0.0, n1_del=0.0):
    mgh, inertia, k, b, kp, ki, kd, wn = p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7]
    torque = k * x[0] + b * x[1] + x[3] + kp * x[5] + ki * x[7] + kd * x[6] + d
    out = np.empty(8)
    out[0] = x[1]
    out[1] = (mgh * x[0] - torque) / inertia
    out[2] = x[0]
    out[3] = x[4]
    out[4] = wn * wn * (u_del + m - x[3]) - 2.0 * wn * x[4]
    out[5] = x[6]
    out[6] = wn * wn * (n1_del - x[5]) - 2.0 * wn * x[6]
    out[7] = x[5]
    return out, torque


@njit(cache=False)
def _command(x, dx, p):
    """u and du/dt of the PID command at state x with derivative dx."""
    kp, ki, kd = p[4], p[5], p[6]
    return kp * x[0] + ki * x[2] + kd * x[1], kp * x[1] + ki * x[0] + kd * dx[1]


@njit(cache=False)
def _rk4(n_steps, n_delay, h, p, dist, motor, sensory):
    """Integrate; return theta, the ankle torque T just after each step (its disturbance
    held from there) and T just before it (the previous step's disturbance).

    The command's derivative jumps where the disturbance does (theta'' does): each
    step's interpolation uses the right derivative at its start and the left one at
    its end.
    """
    theta = np.empty(n_steps)
    torque = np.empty(n_steps)
    before = np.empty(n_steps)  # T(t_j-): the first step's, at rest, is its own T(t_0+)
    u_hist = np.zeros(n_steps + 1)  # u at step j (the loop starts at rest: u = 0 before)
    du_right = np.zeros(n_steps + 1)  # du/dt just after step j (that step's disturbance)
    du_left = np.zeros(n_steps + 1)  # du/dt just before step j (the previous step's)
    x = np.zeros(8)
    for j in range(n_steps):
        d, m = dist[j], motor[j]
        s1 = sensory[j - n_delay] if j >= n_delay else 0.0  # n1(t - tau), held over the step
        # the delayed command at t, t + h/2 and t + h (steps j - n, j - n + 1/2, j - n + 1)
        i0 = j - n_delay
        u0, du0, u1, du1 = 0.0, 0.0, 0.0, 0.0
        if i0 >= 0:
            u0, du0 = u_hist[i0], du_right[i0]
        if i0 + 1 >= 0:
            u1, du1 = u_hist[i0 + 1], du_left[i0 + 1]
        u_half = 0.5 * (u0 + u1) + h * (du0 - du1) / 8.0  # cubic Hermite at the midpoint
        k1, tq = _deriv(x, u0, d, p, m, s1)
        if j == 0:
            u_hist[0], du_right[0] = _command(x, k1, p)
        theta[j], torque[j] = x[0], tq
        if j == 0:
            before[0] = tq
        k2, _ = _deriv(x + 0.5 * h * k1, u_half, d, p, m, s1)
        k3, _ = _deriv(x + 0.5 * h * k2, u_half, d, p, m, s1)
        k4, _ = _deriv(x + h * k3, u1, d, p, m, s1)
        x = x + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
        # the new state's command and its derivative on either side of step j + 1: theta''
        # with this step's disturbance (left) and the next one's (right), and the delayed
        # command at j + 1 - n (known: the history)
        i_next = j + 1 - n_delay
        u_next_del = u_hist[i_next] if i_next >= 0 else 0.0
        d_next = dist[j + 1] if j + 1 < n_steps else d
        m_next = motor[j + 1] if j + 1 < n_steps else m
        s_next = sensory[j + 1 - n_delay] if j + 1 >= n_delay and j + 1 < n_steps else s1
        dx_left, tq_left = _deriv(x, u_next_del, d, p, m, s1)
        if j + 1 < n_steps:
            before[j + 1] = tq_left
        dx_right, _ = _deriv(x, u_next_del, d_next, p, m_next, s_next)
        u_hist[j + 1], du_left[j + 1] = _command(x, dx_left, p)
        _, du_right[j + 1] = _command(x, dx_right, p)
    return theta, torque, before


def _ou(rng, n, h, sd, tc):
    """An OU series of SD ``sd`` and time constant ``tc`` (s) at step h, from stationarity."""
    a = np.exp(-h / tc)
    drive = rng.standard_normal(n) * sd * np.sqrt(1.0 - a * a)
    drive[0] = rng.standard_normal() * sd
    return lfilter([1.0], [1.0, -a], drive)


def simulate_lab(
    duration: float,
    *,
    fs: float = 100.0,
    h: float = 5e-4,
    tau: float = 0.08,
    inv_omega_n: float = 0.1,
    body: dict | None = None,
    gains: dict | None = None,
    disturbance_psd: float = 2.25,
    transient: float = 20.0,
    lowpass_hz: float | None = 10.0,
    order: int = 4,
    zero_phase: bool = True,
    seed: int = 0,
    g: float = 9.81,
    measured_disturbance: bool = False,
    disturbance_step: float | None = None,
    ou_motor: tuple[float, float] | None = None,
    ou_torque: tuple[float, float] | None = None,
    ou_sensory: tuple[float, float] | None = None,
    torque_sample: str = "after",
) -> tuple[np.ndarray, np.ndarray]:
    """Return (theta in rad, torque in N m) recorded at ``fs`` after the lab's filter.

    The white disturbance torque d has density ``disturbance_psd`` (N^2 m^2 / Hz; per
    step SD sqrt(psd / h); 2.25 is the identification study's white design, 15 N m per
    10-ms sample). The returned torque is the loop's own, K theta + B theta' + y (and
    the sensory noise's part, Kp w + Ki int w + Kd w'), with ``measured_disturbance``
    False (a noise-free torque: without n1 the relation model 2 fits holds exactly), or
    the whole ankle torque T = m g h theta - I theta'' with d in it. ``lowpass_hz`` None records
    without a filter (aliasing). ``disturbance_step`` (a multiple of h; default h) holds
    each disturbance value that long: the same input at any step h, for a convergence
    check. ``ou_motor`` and ``ou_torque`` (SD, time constant in s) add Ornstein-Uhlenbeck
    noises, exact recursion at step h, held over each step: motor noise n2 on the NMS
    filter's input (y'' = wn^2 (u(t - tau) + n2 - y) - 2 wn y') and torque noise n3 on
    the ankle torque (with the white disturbance; set ``disturbance_psd`` 0 to drop it).
    ``ou_sensory`` (SD in rad, time constant in s) adds the sensory noise n1 to the lean
    the controller sees (the module doc: PID acts on theta + n1, delayed, then NMS).
    ``torque_sample`` "after" records the whole torque at each step's start with that
    step's disturbance (its right limit): the held d then leads theta by h / 2, a phase
    of pi f h that a fit of lean and torque together reads as sensor noise; "mean" records
    the mean of its limits on either side (d centred on the sample), consistent with
    theta to O((f h)^2).
    """
    assert torque_sample in ("after", "mean")
    body = body or AVERAGE
    gains = gains or MASANI
    n_delay = tau / h
    assert abs(n_delay - round(n_delay)) < 1e-9
    step = 1.0 / (h * fs)
    assert abs(step - round(step)) < 1e-9
    n_keep = int(round((duration + transient) / h))
    p = np.array(
        [
            body["m"] * g * body["h"],
            body["inertia"],
            gains["k"],
            gains["b"],
            gains["kp"],
            gains["ki"],
            gains["kd"],
            1.0 / inv_omega_n,
        ]
    )
    rng = np.random.default_rng(seed)
    hold = int(round((disturbance_step or h) / h))
    assert abs((disturbance_step or h) / h - hold) < 1e-9 and hold >= 1
    held = rng.standard_normal(-(-n_keep // hold)) * np.sqrt(disturbance_psd / (h * hold))
    dist = np.repeat(held, hold)[:n_keep]
    motor = np.zeros(n_keep)
    if ou_motor is not None:
        motor = _ou(rng, n_keep, h, *ou_motor)
    if ou_torque is not None:
        dist = dist + _ou(rng, n_keep, h, *ou_torque)
    sensory = np.zeros(n_keep)
    if ou_sensory is not None:
        sensory = _ou(rng, n_keep, h, *ou_sensory)
    theta, torque, before = _rk4(n_keep, int(round(n_delay)), h, p, dist, motor, sensory)
    if not measured_disturbance:
        torque = torque - dist
    elif torque_sample == "mean":  # the piecewise-constant d sampled without a half-step lag
        torque = 0.5 * (torque + before)
    if lowpass_hz is not None:
        sos = butter(order, lowpass_hz, fs=1.0 / h, output="sos")
        filt = sosfiltfilt if zero_phase else sosfilt
        theta, torque = filt(sos, theta), filt(sos, torque)
    first = int(round(transient / h))
    return theta[first :: int(round(step))], torque[first :: int(round(step))]
