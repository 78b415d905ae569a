"""A recording's raw signals, the lean and the torque, under the loop's summed noise.

Tools layer: imports NumPy, Numba and the batch's own pieces (:mod:`.batch`,
:mod:`.kernel_inputs`, :mod:`.noise`); knows no study.

:func:`.batch.simulate_batch` runs each noise source as its own path (three per system)
so that any amplitudes can be mixed afterwards and the covariances kept. A recording
needs the one response to the three sources at the subject's own amplitudes. By
linearity that response is the amplitude-weighted sum of the three paths' responses;
:func:`record_batch` computes it in one pass per system instead of three: each step
runs the three OU recursions, then the delay and the state update once, with the noise
inputs summed. The discretisation (exact for inputs held over each step), the draws
(the same key gives the same innovations as :func:`.batch.simulate_batch`) and the
start are the batch's; only the order of the additions differs, so the two agree to
rounding (a test holds them to 1e-12 of the signal's range).
"""

from __future__ import annotations

import functools
from collections.abc import Sequence

import numpy as np
from numba import njit
from numpy.typing import NDArray

from .._checks import array, integer, real
from ..rng import make_rng
from .batch import _check_noise, _Loops, _Progress
from .kernel_inputs import NoiseInputs, SystemCoefficients
from .noise import ou_innovations
from .systems import BatchSystems

__all__ = ["record_batch"]

FloatArray = NDArray[np.float64]


def record_batch(
    systems: BatchSystems,
    noise_taus: np.ndarray,
    amplitudes: np.ndarray,
    *,
    keys: Sequence[Sequence[int | str]],
    seed: int = 0,
    stream: str = "simulation",
    dt: float,
    duration: float,
    transient: float,
    progress_every: float = 10.0,
    label: str = "recording",
) -> tuple[FloatArray, FloatArray]:
    """Simulate each system under its three noises at their amplitudes: lean and torque.

    The response of :func:`.batch.simulate_batch`'s three unit paths summed with the
    weights ``amplitudes`` (theta = sum_i a_i theta_i, T = sum_i a_i T_i), in one pass:
    the same model, discretisation and draws, a third of the work with three sources.

    Parameters
    ----------
    systems : BatchSystems
        B systems.
    noise_taus : ndarray, shape (B, 3)
        Time constants of n1, n2, n3 (s), > 0.
    amplitudes : ndarray, shape (B, 3)
        SDs of n1 (rad), n2 and n3 (N m), >= 0; a source of amplitude 0 costs nothing.
    keys : sequence of sequence of int or str
        Each simulation's identity: system b draws its innovations from
        ``make_rng(seed, stream, *keys[b])``, as :func:`.batch.simulate_batch` does
        (the last 16 keys' draws are kept and reused: a key's draws never change).
    seed : int, default 0
        Root seed.
    stream : str, default "simulation"
        Name of the random stream.
    dt : float
        Time step (s), > 0; ``tau / dt`` a positive integer.
    duration, transient : float
        Recorded window (> 0) and discarded start (>= 0), in s.
    progress_every : float, default 10
        Log progress every so many seconds of wall time.
    label : str, default "recording"
        Name used in the progress log.

    Returns
    -------
    theta : ndarray, shape (B, n)
        The lean (rad) at each step of the window, n = round(duration / dt).
    torque : ndarray, shape (B, n)
        The ankle torque T = y + K theta + B omega + n3 (N m), as the kernel's COP
        (T / (m g)) is.

    Raises
    ------
    ValueError
        If ``tau / dt`` is not a positive integer, the lengths are not positive, the
        batch mixes derivative forms, or ``noise_taus``, ``amplitudes`` or ``keys`` do
        not match the batch (the error names the argument).

    Examples
    --------
    >>> one = lambda v: np.full(1, v)
    >>> s = BatchSystems(h=one(0.85), m=one(60.0), inertia=one(55.0), kp=one(100.0),
    ...                  ki=one(100.0), kd=one(200.0), k=one(600.0), b=one(5.0),
    ...                  tau=one(0.08), inv_omega_n=one(0.1), derivative_n=one(np.inf))
    >>> theta, torque = record_batch(s, np.array([[5.0, 5.0, 0.25]]),
    ...                              np.array([[0.002, 2.0, 0.5]]), keys=[(0,)], seed=1,
    ...                              dt=0.001, duration=5.0, transient=1.0)
    >>> theta.shape, torque.shape
    ((1, 5000), (1, 5000))
    """
    dt = real("dt", dt, minimum=0, strict=True)
    seed = integer("seed", seed, minimum=0)
    progress_every = real("progress_every", progress_every, minimum=0, strict=True)
    loops = _Loops(systems, dt, duration, transient)
    n_transient, n_steps = loops.n_transient, loops.n_steps
    noise_taus = _check_noise(systems.size, noise_taus, keys, None)
    amplitudes = array("amplitudes", amplitudes, ndim=2, minimum=0)
    if amplitudes.shape != (systems.size, 3):
        raise ValueError(f"amplitudes must have shape {(systems.size, 3)}; got {amplitudes.shape}")
    n_out = n_steps - n_transient
    theta = np.empty((systems.size, n_out))
    torque = np.empty((systems.size, n_out))
    progress = _Progress(label, systems.size, progress_every)
    for bi in range(systems.size):
        xi = _innovations(seed, stream, tuple(keys[bi]), n_steps)
        ou_a = np.exp(-dt / noise_taus[bi])
        amp = amplitudes[bi]
        noise = NoiseInputs(xi, ou_a, np.sqrt(1.0 - ou_a**2), amp != 0.0)
        _run_summed(loops.coefficients(bi), noise, amp, loops.filtered, dt, n_transient,
                    theta[bi], torque[bi])  # fmt: skip
        progress.update(bi + 1)
    return theta, torque


@functools.lru_cache(maxsize=16)
def _innovations(seed: int, stream: str, key: tuple, n_steps: int) -> FloatArray:
    """One simulation's innovations (:func:`.noise.ou_innovations`), read-only.

    The last 16 keys' draws are kept: another system with the same key (the same
    subject with other gains, as a variant cohort's) reuses them instead of drawing the
    same numbers again (12 ms for 300 s at 1 ms); a draw is a function of its key alone.
    """
    xi = ou_innovations(make_rng(seed, stream, *key), n_steps)
    xi.flags.writeable = False
    return xi


@njit(cache=True)
def _run_summed(
    system: SystemCoefficients,
    noise: NoiseInputs,
    amp: FloatArray,
    filtered: bool,
    dt: float,
    n_transient: int,
    theta_out: FloatArray,
    torque_out: FloatArray,
) -> None:  # pragma: no cover - compiled; tested against simulate_batch
    """Run one system under its summed noise; write theta and T after the transient.

    :func:`.kernel.run_system`'s step with the three paths' noise inputs summed, each
    scaled by its amplitude: the sensed angle theta + a1 n1 (and the ideal derivative's
    a1 (n1[k] - n1[k-1]) / dt), the inputs Gamma_n [a1 n1, a2 n2, a3 n3] and the
    torque's a3 n3.
    """
    kp, ki, kd, dn = system.kp, system.ki, system.kd, system.derivative_n
    kk, bb, delay = system.k, system.b, system.delay
    xi, ou_a, ou_c, active = noise.xi, noise.ou_a, noise.ou_c, noise.active
    n = system.phi.shape[0]
    six = n == 6
    # the coefficients as scalars (a 5-state system's sixth row and column unused)
    p = np.zeros((6, 6))
    p[:n, :n] = system.phi
    gu = np.zeros(6)
    gu[:n] = system.gam_u
    # the three noises' input vectors (their amplitudes scale the inputs w below)
    g = np.zeros((3, 6))
    g[:, :n] = system.gam_n
    p00, p01, p02, p03, p04, p05 = p[0, 0], p[0, 1], p[0, 2], p[0, 3], p[0, 4], p[0, 5]
    p10, p11, p12, p13, p14, p15 = p[1, 0], p[1, 1], p[1, 2], p[1, 3], p[1, 4], p[1, 5]
    p20, p21, p22, p23, p24, p25 = p[2, 0], p[2, 1], p[2, 2], p[2, 3], p[2, 4], p[2, 5]
    p30, p31, p32, p33, p34, p35 = p[3, 0], p[3, 1], p[3, 2], p[3, 3], p[3, 4], p[3, 5]
    p40, p41, p42, p43, p44, p45 = p[4, 0], p[4, 1], p[4, 2], p[4, 3], p[4, 4], p[4, 5]
    p50, p51, p52, p53, p54, p55 = p[5, 0], p[5, 1], p[5, 2], p[5, 3], p[5, 4], p[5, 5]
    gu0, gu1, gu2, gu3, gu4, gu5 = gu[0], gu[1], gu[2], gu[3], gu[4], gu[5]
    n_steps = xi.shape[0] - 1
    inv_dt = 1.0 / dt
    kdn = kd * dn
    a1, a2, a3 = amp[0], amp[1], amp[2]
    on1, on2, on3 = active[0], active[1], active[2]
    oa1, oa2, oa3 = ou_a[0], ou_a[1], ou_a[2]
    oc1, oc2, oc3 = ou_c[0], ou_c[1], ou_c[2]
    x0 = x1 = x2 = x3 = x4 = x5 = 0.0
    ring = np.zeros(delay)
    nv1, nv2, nv3 = xi[0, 0], xi[0, 1], xi[0, 2]
    slot = 0
    for step in range(n_steps):
        n1p = a1 * nv1 if on1 else 0.0
        w1 = w2 = w3 = 0.0
        if on1:
            nv1 = oa1 * nv1 + oc1 * xi[step + 1, 0]
            w1 = a1 * nv1
        if on2:
            nv2 = oa2 * nv2 + oc2 * xi[step + 1, 1]
            w2 = a2 * nv2
        if on3:
            nv3 = oa3 * nv3 + oc3 * xi[step + 1, 2]
            w3 = a3 * nv3
        theta = x0
        omega = x1
        e = theta + w1
        if filtered:
            cd = kdn * (e - x5)
        else:
            cd = kd * (omega + (w1 - n1p) * inv_dt)
        u = ring[slot]
        ring[slot] = kp * e + ki * x2 + cd
        slot += 1
        if slot == delay:
            slot = 0
        if step >= n_transient:
            theta_out[step - n_transient] = theta
            torque_out[step - n_transient] = x3 + kk * theta + bb * omega + w3
        # x <- Phi x + Gamma [u, w]: each row's noise inputs summed first
        y0 = gu0 * u + (g[0, 0] * w1 + g[1, 0] * w2 + g[2, 0] * w3)
        y1 = gu1 * u + (g[0, 1] * w1 + g[1, 1] * w2 + g[2, 1] * w3)
        y2 = gu2 * u + (g[0, 2] * w1 + g[1, 2] * w2 + g[2, 2] * w3)
        y3 = gu3 * u + (g[0, 3] * w1 + g[1, 3] * w2 + g[2, 3] * w3)
        y4 = gu4 * u + (g[0, 4] * w1 + g[1, 4] * w2 + g[2, 4] * w3)
        y0 += p00 * x0 + p01 * x1 + p02 * x2 + p03 * x3 + p04 * x4
        y1 += p10 * x0 + p11 * x1 + p12 * x2 + p13 * x3 + p14 * x4
        y2 += p20 * x0 + p21 * x1 + p22 * x2 + p23 * x3 + p24 * x4
        y3 += p30 * x0 + p31 * x1 + p32 * x2 + p33 * x3 + p34 * x4
        y4 += p40 * x0 + p41 * x1 + p42 * x2 + p43 * x3 + p44 * x4
        if six:
            y0 += p05 * x5
            y1 += p15 * x5
            y2 += p25 * x5
            y3 += p35 * x5
            y4 += p45 * x5
            x5 = (
                gu5 * u + (g[0, 5] * w1 + g[1, 5] * w2 + g[2, 5] * w3)
                + p50 * x0 + p51 * x1 + p52 * x2 + p53 * x3 + p54 * x4 + p55 * x5
            )  # fmt: skip
        x0, x1, x2, x3, x4 = y0, y1, y2, y3, y4
