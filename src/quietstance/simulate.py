"""Batched time-domain simulation of the Masani et al. 2014 loop (Fig. 1).

The time loop is a compiled kernel (Numba): a numpy loop over time, vectorised over the
batch, reached only about 11x the python-control baseline of
bench/masani2014_simulator.py, short of the 50x target, because the per-sample analysis
(channel filters, differentiators, covariances) dominates; the kernel reaches about 60x.
The linear loop is discretised exactly for inputs held over each step (zero-order hold):

* the continuous part -- pendulum, integrator of the PID, NMS filter (and the derivative
  filter when chosen) -- by the matrix exponential of the augmented [A B; 0 0] dt;
* the delay tau as an exact integer buffer of tau/dt samples of the neural command;
* each noise as a unit-variance Ornstein-Uhlenbeck process by its exact recursion
  n[k] = a n[k-1] + sqrt(1 - a^2) xi[k], a = exp(-dt/tc), started from its stationary
  distribution; the ideal derivative of the sensory noise enters the D term as its
  increment over the step, (n1[k] - n1[k-1])/dt, whose effect after the NMS filter
  converges as dt -> 0.

Linearity is used twice. Each system is simulated once per noise source (three
"paths", each driven by one unit-variance noise), and instead of RMS values the
simulator accumulates, for every output quantity, the 3 x 3 covariance matrix C of the
three responses over the analysed window (mean removed). For any noise amplitudes
sigma = (sigma1, sigma2, sigma3) the RMS of that quantity in the same realisation is
then exactly sqrt(sigma^T C sigma): the noise-amplitude sensitivity analysis costs no
simulation. And the decomposition of the torque into the channels of Eq. (4') is exact:
each channel's NMS output is the NMS filter (the same discrete filter) applied to that
channel's delayed command.

Every rate quantity is the project's differentiator (:mod:`quietstance.posturography`)
applied once to a signal the model gives exactly: COP velocity = D(T)/(m g), COM
velocity = h D(theta), COM acceleration = h D(omega), COM jerk = D(h theta'') with
theta'' = (m g h theta - T)/I (Eq. A.1), the torque derivative D(T) and each term of
Eq. (4') = D(channel output), so that all are band-limited alike.

"Exact" here means exact for inputs held over each step: the OU samples and the delayed
neural command are treated as piecewise constant, which is equivalent to an extra
half-step of delay (0.5 ms); RMS values at dt = 1 ms and 0.5 ms agree within 0.2 %.

Memory is a few MB per system (its noise draws) plus the example series asked for: no
time series of the whole batch is kept. The kernel runs the systems one after another
(each from its own generator), so a result depends only on its simulation's identity.
"""

from __future__ import annotations

import dataclasses
import logging
import time
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import pandas as pd
from numba import njit
from scipy.linalg import expm
from scipy.signal import ss2tf

from .bodies import STANDARD_GRAVITY
from .posturography import Differentiator
from .rng import make_rng

__all__ = [
    "QUANTITIES",
    "SOURCES",
    "BatchSystems",
    "SimulationResult",
    "ou_from_innovations",
    "ou_innovations",
    "simulate_batch",
]

log = logging.getLogger(__name__)

SOURCES = ("n1", "n2", "n3")
#: output quantities and their SI units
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


@dataclass(frozen=True)
class BatchSystems:
    """A batch of B systems: pendulum and gains, each a float array of shape (B,).

    Units: h (m), m (kg), inertia (kg m^2), g (m/s^2), kp (N m/rad), ki (N m/(rad s)),
    kd (N m s/rad), k (N m/rad), b (N m s/rad), tau (s), inv_omega_n (s), derivative_n
    (rad/s, inf for the ideal derivative).
    """

    h: np.ndarray
    m: np.ndarray
    inertia: np.ndarray
    kp: np.ndarray
    ki: np.ndarray
    kd: np.ndarray
    k: np.ndarray
    b: np.ndarray
    tau: np.ndarray
    inv_omega_n: np.ndarray
    derivative_n: np.ndarray
    g: float = STANDARD_GRAVITY

    @property
    def size(self) -> int:
        return int(np.asarray(self.kp).shape[0])

    def take(self, idx: np.ndarray) -> BatchSystems:
        """The sub-batch at indices ``idx`` (every per-system array indexed; ``g`` kept)."""
        return dataclasses.replace(
            self,
            **{
                f.name: np.asarray(getattr(self, f.name), dtype=float)[idx]
                for f in dataclasses.fields(self)
                if f.name != "g"
            },
        )


@dataclass(frozen=True)
class SimulationResult:
    """What a batch simulation returns.

    ``cov[b, q, i, j]``: covariance (mean removed, over the analysed window) of quantity
    ``QUANTITIES[q]`` between the responses to unit-variance sources i and j of system b,
    in the quantity's SI unit squared. ``examples[b_example]``: (Q, 3, n) series of each
    quantity's response to each unit source over the example window, and ``example_time``
    their times (s) from the start of the analysed window.
    """

    cov: np.ndarray
    examples: dict[int, np.ndarray]
    example_time: np.ndarray


def _continuous_core(systems: BatchSystems, filtered: bool):
    """A (B, n, n) and the input matrix (B, n, 4) for inputs [u_delayed, n1, n2, n3].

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


def _discretise(a: np.ndarray, bu: np.ndarray, dt: float):
    """Zero-order-hold discretisation: Phi = e^{A dt}, Gamma = int_0^dt e^{A s} ds B."""
    bsz, n, _ = a.shape
    m = bu.shape[2]
    aug = np.zeros((bsz, n + m, n + m))
    aug[:, :n, :n] = a
    aug[:, :n, n:] = bu
    e = expm(aug * dt)
    return e[:, :n, :n], e[:, :n, n:]


def _nms_filter(inv_omega_n: float, dt: float):
    """The discrete NMS filter (ZOH) as lfilter coefficients (b, a).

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
):  # pragma: no cover
    """One system, its three unit noise sources, every step (see module doc).

    gains = (kp, ki, kd, k, b, derivative_n); body = (m g, m g h, h, inertia);
    xi (n_steps + 1, 3): row 0 the noises at step -1, then the innovations, so that
    n[k] = ou_a n[k-1] + ou_c xi[k] (ou_a = 0, ou_c = 1 passes given noise values
    through unchanged); gram (Q, 3, 3), sums (Q, 3) and examples (Q, 3, n_ex) are
    accumulated in place.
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
    inv_dt = 1.0 / dt
    n_ex = examples.shape[2]
    for step in range(n_steps):
        slot = step % delay
        analysed = step >= n_transient
        for s in range(3):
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
            # the differentiator on the six signals
            for g in range(6):
                v = sig[g]
                for sec in range(n_sec):
                    out = sos[sec, 0] * v + dz[s, g, sec, 0]
                    dz[s, g, sec, 0] = sos[sec, 1] * v - sos[sec, 4] * out + dz[s, g, sec, 1]
                    dz[s, g, sec, 1] = sos[sec, 2] * v - sos[sec, 5] * out
                    v = out
                der[g] = (v - dprev[s, g]) * inv_dt
                dprev[s, g] = v
            if analysed:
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
            for qi in range(12):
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
                for qi in range(12):
                    for s in range(3):
                        examples[qi, s, idx // ex_stride] = q[s, qi]


def ou_innovations(rng: np.random.Generator, n_steps: int) -> np.ndarray:
    """The draws of one simulation's unit OU noises: (n_steps + 1, 3) standard normals.

    Row 0 gives the stationary values at step -1 (N(0, 1)); rows 1.. the innovations xi
    of n[k] = a n[k-1] + sqrt(1 - a^2) xi[k], a = exp(-dt / tc), the exact recursion.
    The generator fills the array row by row (step-major), so the draws do not depend on
    anything but the simulation's identity and length.
    """
    return rng.standard_normal((n_steps + 1, 3))


def ou_from_innovations(xi: np.ndarray, taus: np.ndarray, dt: float) -> np.ndarray:
    """The OU noise values that the kernel computes from ``xi`` (a reference in numpy)."""
    out = np.empty_like(xi)
    out[0] = xi[0]
    for s in range(3):
        a = np.exp(-dt / taus[s])
        for k in range(1, xi.shape[0]):
            out[k, s] = a * out[k - 1, s] + np.sqrt(1.0 - a * a) * xi[k, s]
    return out


def simulate_batch(
    systems: BatchSystems,
    noise_taus: np.ndarray | None = None,
    *,
    keys: Sequence[Sequence[int | str]] | None = None,
    seed: int = 0,
    noise_values: Sequence[np.ndarray] | None = None,
    dt: float,
    duration: float,
    transient: float,
    differentiator: Differentiator,
    example_systems: Sequence[int] = (),
    example_window: float = 0.0,
    example_stride: int = 1,
    progress_every: float = 10.0,
    label: str = "simulation",
) -> SimulationResult:
    """Simulate every system of the batch with each of its three unit noise sources.

    Parameters
    ----------
    systems
        B systems (:class:`BatchSystems`).
    noise_taus, keys, seed
        Noise time constants (B, 3) in s, and each simulation's identity: simulation b
        draws its noise from ``make_rng(seed, "masani2014_sim", *keys[b])``
        (:func:`ou_innovations`), so a result depends on its identity only, never on
        the batch it was simulated in.
    noise_values
        Instead of the above, the unit noises of each system, (n_steps + 1, 3) each,
        row 0 at step -1.
    dt
        Time step (s); ``tau / dt`` must be an integer.
    duration, transient
        Analysed window and discarded initial transient (s).
    differentiator
        The derivative used for every velocity and derivative quantity.
    example_systems, example_window, example_stride
        Keep the series of these systems over the first ``example_window`` seconds of
        the analysed window, every ``example_stride``-th sample.
    """
    bsz = systems.size
    tau = np.asarray(systems.tau, dtype=float)
    delay = np.round(tau / dt).astype(int)
    if np.any(np.abs(delay * dt - tau) > 1e-9 * np.maximum(tau, 1.0)) or np.any(delay < 1):
        raise ValueError(f"tau / dt must be a positive integer; tau = {np.unique(tau)}, dt = {dt}")
    n_transient = int(round(transient / dt))
    n_steps = n_transient + int(round(duration / dt))
    dn = np.asarray(systems.derivative_n, dtype=float)
    filt = np.isfinite(dn)
    if filt.any() and not filt.all():
        raise ValueError("a batch must use one derivative form (ideal or filtered) throughout")
    filtered = bool(filt.all())
    if noise_values is None:
        if keys is None or noise_taus is None or len(keys) != bsz:
            raise ValueError("give noise_taus and one key per system, or noise_values")
        noise_taus = np.asarray(noise_taus, dtype=float)
    a_c, bu_c = _continuous_core(systems, filtered)
    phi, gam = _discretise(a_c, bu_c, dt)
    sos = differentiator.sos(1.0 / dt)
    q_count = len(QUANTITIES)
    cov = np.empty((bsz, q_count, 3, 3))
    n_ex = int(round(example_window / dt)) // max(1, example_stride)
    wanted = {int(e) for e in example_systems}
    examples: dict[int, np.ndarray] = {}
    nms_cache: dict[float, tuple[np.ndarray, np.ndarray]] = {}
    f = {
        name: np.asarray(getattr(systems, name), dtype=float)
        for name in ("h", "m", "inertia", "kp", "ki", "kd", "k", "b", "inv_omega_n")
    }
    started = time.perf_counter()
    last = started
    for bi in range(bsz):
        if noise_values is not None:
            xi = np.ascontiguousarray(noise_values[bi], dtype=float)
            if xi.shape != (n_steps + 1, 3):
                raise ValueError(f"noise_values[{bi}] must have shape {(n_steps + 1, 3)}")
            ou_a, ou_c = np.zeros(3), np.ones(3)
        else:
            xi = ou_innovations(make_rng(seed, "masani2014_sim", *keys[bi]), n_steps)
            ou_a = np.exp(-dt / noise_taus[bi])
            ou_c = np.sqrt(1.0 - ou_a**2)
        iw = float(f["inv_omega_n"][bi])
        if iw not in nms_cache:
            nms_cache[iw] = _nms_filter(iw, dt)
        nb, na = nms_cache[iw]
        gains = np.array(
            [
                f["kp"][bi],
                f["ki"][bi],
                f["kd"][bi],
                f["k"][bi],
                f["b"][bi],
                dn[bi] if filtered else 0.0,
            ]
        )
        mg = f["m"][bi] * systems.g
        body = np.array([mg, mg * f["h"][bi], f["h"][bi], f["inertia"][bi]])
        gram = np.zeros((q_count, 3, 3))
        sums = np.zeros((q_count, 3))
        ex = np.zeros((q_count, 3, n_ex if bi in wanted else 0))
        _run_system(
            phi[bi],
            gam[bi, :, 0].copy(),
            np.ascontiguousarray(gam[bi, :, 1:].T),
            gains,
            filtered,
            body,
            int(delay[bi]),
            xi,
            ou_a,
            ou_c,
            nb,
            na,
            sos,
            dt,
            n_transient,
            gram,
            sums,
            ex,
            max(1, int(example_stride)),
        )
        count = n_steps - n_transient
        for i, j in ((1, 0), (2, 0), (2, 1)):
            gram[:, i, j] = gram[:, j, i]
        mean = sums / count
        cov[bi] = gram / count - mean[:, :, None] * mean[:, None, :]
        if bi in wanted:
            examples[bi] = ex
        now = time.perf_counter()
        if now - last >= progress_every or bi == bsz - 1:
            log.info(
                "%s: %d/%d systems (%.0f%%) in %.0f s",
                label,
                bi + 1,
                bsz,
                100.0 * (bi + 1) / bsz,
                now - started,
            )
            last = now
    return SimulationResult(
        cov=cov, examples=examples, example_time=np.arange(n_ex) * dt * max(1, example_stride)
    )


# ------------------------------------------------------------------ study-level helpers

PLAN_COLUMNS = [
    "sim_id",
    "pendulum",
    "h",
    "m",
    "inertia",
    "kp",
    "ki",
    "kd",
    "k",
    "inv_omega_n",
    "noise_setting",
    "tau_n1",
    "tau_n2",
    "tau_n3",
]
# what identifies a simulation for seeding: every plan column but its numbering
KEY_COLUMNS = [c for c in PLAN_COLUMNS if c not in ("sim_id", "pendulum", "noise_setting")]


def noise_settings(time_constants: dict[str, Sequence[float]], design: str) -> np.ndarray:
    """The noise time-constant settings (n_settings, 3) in s (Masani et al., Appendix 2).

    ``levels``: level i of every noise at once (as many settings as levels);
    ``factorial``: every combination of the levels of n1, n2 and n3.
    """
    import itertools

    t1, t2, t3 = (list(map(float, time_constants[s])) for s in SOURCES)
    if design == "levels":
        if not len(t1) == len(t2) == len(t3):
            raise ValueError("the 'levels' design needs as many levels for n1, n2 and n3")
        return np.array(list(zip(t1, t2, t3, strict=True)))
    if design == "factorial":
        return np.array(list(itertools.product(t1, t2, t3)))
    raise ValueError(f"noise design must be 'levels' or 'factorial'; got {design!r}")


def simulation_plan(accepted: pd.DataFrame, settings: np.ndarray) -> pd.DataFrame:
    """Every accepted configuration with every noise setting, one row per simulation.

    ``sim_id`` numbers the simulations in a fixed order (configuration, then setting).
    """
    cfg = accepted.reset_index(drop=True)
    rows = cfg.loc[cfg.index.repeat(len(settings))].reset_index(drop=True)
    reps = np.tile(np.arange(len(settings)), len(cfg))
    rows["noise_setting"] = reps
    rows["tau_n1"], rows["tau_n2"], rows["tau_n3"] = (settings[reps, i] for i in range(3))
    rows.insert(0, "sim_id", np.arange(len(rows)))
    return rows[PLAN_COLUMNS]


def simulation_key(row) -> tuple[int, ...]:
    """The identity of a simulation for seeding: the values of its body, gains and
    noise time constants (not its position in any list)."""
    from .rng import value_key

    return tuple(value_key(row[c]) for c in KEY_COLUMNS)


def loop_constants(loop: dict) -> dict:
    """The loop's constants from its plain settings (g m/s^2, b N m s/rad, tau s,
    derivative {form, filter_n}): ``g``, ``b``, ``tau`` and ``derivative_n`` (rad/s,
    inf for the ideal derivative of Eq. (A1)), as the screen, the simulations and the
    synthetic cohort take them."""
    from .loop import derivative_coefficient

    return {
        "g": float(loop["g"]),
        "b": float(loop["b"]),
        "tau": float(loop["tau"]),
        "derivative_n": derivative_coefficient(
            loop["derivative"]["form"], loop["derivative"]["filter_n"]
        ),
    }


def run_settings(loop: dict, run: dict) -> dict:
    """The keyword arguments of :func:`run_plan` from the plain loop and run settings
    (see :func:`loop_constants`; seed, dt, duration, transient, differentiator
    {cutoff_hz, order}) that the workflow passes to its rules."""
    return {
        **loop_constants(loop),
        "seed": int(run["seed"]),
        "dt": float(run["dt"]),
        "duration": float(run["duration"]),
        "transient": float(run["transient"]),
        "differentiator": Differentiator(**run["differentiator"]),
    }


def find_simulations(plan: pd.DataFrame, configurations: Sequence[dict]) -> list[int]:
    """The sim_id of each configuration (pendulum, gains, 1/wn, noise_setting) in ``plan``.

    Raises ValueError naming the configuration when it is not in the plan (not in the
    grid, or not accepted by the screen).
    """
    ids = []
    for i, cfg in enumerate(configurations):
        match = (plan["pendulum"] == cfg["pendulum"]) & (
            plan["noise_setting"] == cfg["noise_setting"]
        )
        for key in ("kp", "ki", "kd", "k", "inv_omega_n"):
            match &= np.isclose(plan[key], float(cfg[key]))
        if not match.any():
            raise ValueError(
                f"example configuration {i} ({cfg}) is not among the simulated ones: it was "
                "not accepted by the screen; choose one from tables/simulation_plan.csv"
            )
        ids.append(int(plan.loc[match, "sim_id"].iloc[0]))
    return ids


def run_plan(
    plan: pd.DataFrame,
    *,
    g: float,
    b: float,
    tau: float,
    derivative_n: float,
    seed: int,
    dt: float,
    duration: float,
    transient: float,
    differentiator: Differentiator,
    example_sim_ids: Sequence[int] = (),
    example_window: float = 0.0,
    example_stride: int = 1,
    label: str = "simulation",
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Simulate every row of ``plan``; return (covariances, example series).

    covariances: one row per (sim_id, quantity, source_i, source_j) with i <= j and
    ``cov`` in the quantity's SI unit squared (see :data:`QUANTITIES`).
    example series: one row per (sim_id, time_s) with a column ``<quantity>__<source>``
    for each quantity's response to each unit source.
    """
    n = len(plan)
    systems = BatchSystems(
        h=plan["h"].to_numpy(float),
        m=plan["m"].to_numpy(float),
        inertia=plan["inertia"].to_numpy(float),
        kp=plan["kp"].to_numpy(float),
        ki=plan["ki"].to_numpy(float),
        kd=plan["kd"].to_numpy(float),
        k=plan["k"].to_numpy(float),
        b=np.full(n, float(b)),
        tau=np.full(n, float(tau)),
        inv_omega_n=plan["inv_omega_n"].to_numpy(float),
        derivative_n=np.full(n, float(derivative_n)),
        g=float(g),
    )
    keys = [simulation_key(row) for _, row in plan.iterrows()]
    taus = plan[["tau_n1", "tau_n2", "tau_n3"]].to_numpy(float)
    sim_ids = plan["sim_id"].to_numpy()
    positions = [int(np.flatnonzero(sim_ids == s)[0]) for s in example_sim_ids if s in sim_ids]
    result = simulate_batch(
        systems,
        taus,
        keys=keys,
        seed=seed,
        dt=dt,
        duration=duration,
        transient=transient,
        differentiator=differentiator,
        example_systems=positions,
        example_window=example_window,
        example_stride=example_stride,
        label=label,
    )
    qnames = list(QUANTITIES)
    iu, ju = np.triu_indices(3)
    cov = result.cov[:, :, iu, ju]  # (B, Q, 6)
    cov_table = pd.DataFrame(
        {
            "sim_id": np.repeat(sim_ids, len(qnames) * iu.size),
            "quantity": np.tile(np.repeat(qnames, iu.size), n),
            "source_i": np.tile(np.array(SOURCES)[iu], n * len(qnames)),
            "source_j": np.tile(np.array(SOURCES)[ju], n * len(qnames)),
            "cov": cov.reshape(-1),
        }
    )
    frames = []
    for pos, series in result.examples.items():
        data = {"sim_id": sim_ids[pos], "time_s": result.example_time}
        for qi, qn in enumerate(qnames):
            for si, src in enumerate(SOURCES):
                data[f"{qn}__{src}"] = series[qi, si]
        frames.append(pd.DataFrame(data))
    examples = (
        pd.concat(frames, ignore_index=True)
        if frames
        else pd.DataFrame(columns=["sim_id", "time_s"])
    )
    return cov_table, examples


#: report units: (column suffix, factor from SI)
REPORT_UNITS = {
    "cop": ("cop_disp_rms_mm", 1e3),
    "com": ("com_disp_rms_mm", 1e3),
    "cop_vel": ("cop_vel_rms_mm_s", 1e3),
    "com_vel": ("com_vel_rms_mm_s", 1e3),
    "com_acc": ("com_acc_rms_mm_s2", 1e3),
    "com_jerk": ("com_jerk_rms_mm_s3", 1e3),
    "torque_deriv": ("torque_deriv_rms_nm_s", 1.0),
    "kp_term": ("kp_term_rms_nm_s", 1.0),
    "ki_term": ("ki_term_rms_nm_s", 1.0),
    "kd_term": ("kd_term_rms_nm_s", 1.0),
    "k_term": ("k_term_rms_nm_s", 1.0),
    "b_term": ("b_term_rms_nm_s", 1.0),
}


def mix_rms(covariances: pd.DataFrame, sd: Sequence[float]) -> pd.DataFrame:
    """RMS of every quantity for noise standard deviations ``sd`` = (n1 rad, n2 N m,
    n3 N m): sqrt(sd^T C sd) from the per-source covariances (exact, same realisation).

    Returns one row per sim_id with the columns of :data:`REPORT_UNITS` (mm, mm/s,
    mm/s^2, mm/s^3 and N m/s).
    """
    sd = np.asarray(sd, dtype=float)
    index = {s: i for i, s in enumerate(SOURCES)}
    i = covariances["source_i"].map(index).to_numpy()
    j = covariances["source_j"].map(index).to_numpy()
    weight = np.where(i == j, 1.0, 2.0) * sd[i] * sd[j]
    var = covariances["cov"].to_numpy() * weight
    frame = pd.DataFrame(
        {"sim_id": covariances["sim_id"], "quantity": covariances["quantity"], "var": var}
    )
    total = frame.groupby(["sim_id", "quantity"], sort=True)["var"].sum().unstack("quantity")
    out = pd.DataFrame({"sim_id": total.index.to_numpy()})
    for q, (col, factor) in REPORT_UNITS.items():
        out[col] = np.sqrt(np.maximum(total[q].to_numpy(), 0.0)) * factor
    return out


__all__ += [
    "PLAN_COLUMNS",
    "REPORT_UNITS",
    "loop_constants",
    "mix_rms",
    "noise_settings",
    "run_plan",
    "run_settings",
    "simulation_key",
    "simulation_plan",
]
