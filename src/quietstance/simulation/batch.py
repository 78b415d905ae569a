"""Batched time-domain simulation of the delayed-PID pendulum loop, with exact RMS mixing.

Tools layer: imports NumPy, :mod:`.kernel`, :mod:`.noise`, :mod:`.systems`,
:mod:`quietstance.models`, :mod:`quietstance.posturography` and :mod:`quietstance.rng`;
knows no study.

Linearity is used twice. Each system is simulated once per noise source (three "paths",
each driven by one unit-variance noise), and instead of RMS values the simulator
accumulates, for every output quantity, the 3 x 3 covariance matrix C of the three
responses over the analysed window (mean removed). For any noise amplitudes
sigma = (sigma1, sigma2, sigma3) the RMS of that quantity in the same realisation is
then exactly sqrt(sigma^T C sigma) (:func:`quietstance.simulation.plan.mix_rms`): a
noise-amplitude sensitivity analysis costs no simulation. And the decomposition of the
torque into the channels of Masani et al.'s Eq. (4') is exact: each channel's NMS output
is the NMS filter applied to that channel's delayed command.

Every rate quantity is the project's differentiator (:mod:`quietstance.posturography`)
applied once to a signal the model gives exactly: COP velocity = D(T)/(m g), COM
velocity = h D(theta), COM acceleration = h D(omega), COM jerk = D(h theta'') with
theta'' = (m g h theta - T)/I (Eq. A.1), the torque derivative D(T) and each term of
Eq. (4') = D(channel output), so that all are band-limited alike. RMS values at
dt = 1 ms and 0.5 ms agree within 0.2 %.

Memory is a few MB per system (its noise draws) plus the example series asked for: no
time series of the whole batch is kept. Systems run one after another, each from its
own generator, so a result depends only on its simulation's identity.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from .._checks import array, integer, real
from ..models.neuromuscular import nms_discrete
from ..posturography import Differentiator
from ..rng import make_rng
from .kernel import N_RAW, QUANTITIES, discretised_loop, run_system
from .kernel_inputs import Accumulators, NoiseInputs, RunSettings, SystemCoefficients
from .noise import ou_innovations
from .systems import BatchSystems

__all__ = ["SimulationResult", "simulate_batch"]

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class SimulationResult:
    """What a batch simulation returns.

    Attributes
    ----------
    cov : ndarray, shape (B, Q, 3, 3), or None
        ``cov[b, q, i, j]``: covariance (mean removed, over the analysed window) of
        quantity ``QUANTITIES[q]`` between the responses of system b to unit-variance
        sources i and j, in the quantity's SI unit squared (NaN for the rate
        quantities of a ``rates=False`` simulation); None when the simulation was
        asked for no covariances.
    examples : dict of int to ndarray, shape (R, 3, n)
        For each example system (by batch position): the response of each of the R
        example quantities (every quantity, R = Q, unless fewer were asked for) to
        each unit source over the example window (NaN as ``cov``).
    example_time : ndarray, shape (n,)
        Times of the example samples (s) from the start of the analysed window.

    Examples
    --------
    >>> r = SimulationResult(cov=np.zeros((1, 12, 3, 3)), examples={}, example_time=np.zeros(0))
    >>> r.cov.shape
    (1, 12, 3, 3)
    """

    cov: np.ndarray
    examples: dict[int, np.ndarray]
    example_time: np.ndarray


def simulate_batch(
    systems: BatchSystems,
    noise_taus: np.ndarray | None = None,
    *,
    keys: Sequence[Sequence[int | str]] | None = None,
    seed: int = 0,
    stream: str = "simulation",
    noise_values: Sequence[np.ndarray] | None = None,
    dt: float,
    duration: float,
    transient: float,
    differentiator: Differentiator | None,
    example_systems: Sequence[int] = (),
    example_window: float = 0.0,
    example_stride: int = 1,
    progress_every: float = 10.0,
    label: str = "simulation",
    sources: Sequence[bool] | None = None,
    rates: bool = True,
    covariances: bool = True,
    example_quantities: Sequence[str] | None = None,
) -> SimulationResult:
    """Simulate every system of the batch with each of its three unit noise sources.

    Parameters
    ----------
    systems : BatchSystems
        B systems.
    noise_taus : ndarray, shape (B, 3), optional
        Noise time constants (s), > 0.
    keys : sequence of sequence of int or str, optional
        Each simulation's identity: simulation b draws its noise from
        ``make_rng(seed, stream, *keys[b])`` (:func:`.kernel.ou_innovations`), so a
        result depends on its identity only, never on the batch it ran in.
    seed : int, default 0
        Root seed.
    stream : str, default "simulation"
        Name of the random stream (a study's own name keeps its draws apart).
    noise_values : sequence of ndarray, shape (n_steps + 1, 3), optional
        Instead of ``noise_taus`` and ``keys``: the unit noises of each system, row 0
        at step -1.
    dt : float
        Time step (s), > 0; ``tau / dt`` must be a positive integer.
    duration, transient : float
        Analysed window (> 0) and discarded initial transient (>= 0), in s.
    differentiator : Differentiator or None
        The derivative used for every velocity and derivative quantity (None only
        with ``rates=False``).
    example_systems : sequence of int, default ()
        Batch positions whose series are kept.
    example_window : float, default 0
        Length of the kept series (s) from the start of the analysed window.
    example_stride : int, default 1
        Keep every ``example_stride``-th sample.
    progress_every : float, default 10
        Log progress every so many seconds of wall time.
    label : str, default "simulation"
        Name used in the progress log.
    sources : sequence of bool, length 3, optional
        Which unit sources (n1, n2, n3) to simulate; default all. A source left out has
        zero responses (and costs nothing): give False only for a source whose
        amplitude is 0 where the responses are used.
    rates : bool, default True
        False: simulate COP and COM only (a recording's raw signals), in about half
        the time; every other quantity's covariances and examples are NaN.
    covariances : bool, default True
        False: skip the covariances (the result's ``cov`` is None), for a caller that
        needs only the example series; the series do not change.
    example_quantities : sequence of str, optional
        The quantities (:data:`.kernel.QUANTITIES`) whose example series are kept, in
        this order; default all of them. A recording needs only ``("cop", "com")``:
        the other series then cost no memory.

    Returns
    -------
    SimulationResult
        Per-system covariances of every quantity's unit responses, and example series.

    Raises
    ------
    ValueError
        If ``tau / dt`` is not a positive integer, the lengths are not positive, the
        batch mixes derivative forms, the noise arguments do not match the batch,
        ``rates`` or ``covariances`` is not a bool, ``example_quantities`` names an
        unknown or repeated quantity, or no differentiator is given for the rates.

    Examples
    --------
    >>> one = lambda v: np.full(1, v)
    >>> s = BatchSystems(h=one(0.85), m=one(60.0), inertia=one(55.0), kp=one(100.0),
    ...                  ki=one(100.0), kd=one(200.0), k=one(600.0), b=one(5.0),
    ...                  tau=one(0.08), inv_omega_n=one(0.1), derivative_n=one(np.inf))
    >>> r = simulate_batch(s, np.array([[5.0, 5.0, 0.25]]), keys=[(0,)], seed=1,
    ...                    dt=0.001, duration=5.0, transient=1.0,
    ...                    differentiator=Differentiator())
    >>> r.cov.shape
    (1, 12, 3, 3)
    >>> bool(np.all(np.linalg.eigvalsh(r.cov[0]) > -1e-12))  # covariances are PSD
    True
    >>> raw = simulate_batch(s, np.array([[5.0, 5.0, 0.25]]), keys=[(0,)], seed=1,
    ...                      dt=0.001, duration=5.0, transient=1.0, differentiator=None,
    ...                      rates=False, covariances=False, example_systems=[0],
    ...                      example_window=5.0, example_quantities=["cop", "com"])
    >>> raw.cov is None, raw.examples[0].shape  # COP and COM of each source, 5000 steps
    (True, (2, 3, 5000))
    """
    dt = real("dt", dt, minimum=0, strict=True)
    example_stride = integer("example_stride", example_stride, minimum=1)
    seed = integer("seed", seed, minimum=0)
    example_window = real("example_window", example_window, minimum=0)
    progress_every = real("progress_every", progress_every, minimum=0, strict=True)
    loops = _Loops(systems, dt, duration, transient)
    n_transient, n_steps = loops.n_transient, loops.n_steps
    noise_taus = _check_noise(systems.size, noise_taus, keys, noise_values)
    settings = RunSettings(
        filtered=loops.filtered,
        rates=_check_flag("rates", rates),
        sos=_smoothing(differentiator, rates, dt),
        dt=dt,
        n_transient=n_transient,
        ex_stride=max(1, int(example_stride)),
        covariances=_check_flag("covariances", covariances),
    )
    ex_quantities = _example_quantities(example_quantities)
    ex_rows = np.full(len(QUANTITIES), -1, dtype=np.int64)
    ex_rows[ex_quantities] = np.arange(len(ex_quantities))
    active = np.ones(3, dtype=np.bool_) if sources is None else np.array(sources, dtype=np.bool_)
    if active.shape != (3,):
        raise ValueError(f"sources must be three booleans (n1, n2, n3); got {sources!r}")
    n_ex = int(round(example_window / dt)) // max(1, example_stride)
    wanted = {int(e) for e in example_systems}
    cov = np.empty((systems.size, len(QUANTITIES), 3, 3)) if settings.covariances else None
    examples: dict[int, np.ndarray] = {}
    progress = _Progress(label, systems.size, progress_every)
    for bi in range(systems.size):
        if noise_values is not None:
            noise = _given_noise(noise_values[bi], bi, n_steps, active)
        else:
            xi = ou_innovations(make_rng(seed, stream, *keys[bi]), n_steps)
            ou_a = np.exp(-dt / noise_taus[bi])
            noise = NoiseInputs(xi, ou_a, np.sqrt(1.0 - ou_a**2), active)
        acc = Accumulators(
            gram=np.zeros((len(QUANTITIES), 3, 3)),
            sums=np.zeros((len(QUANTITIES), 3)),
            examples=np.zeros((len(ex_quantities), 3, n_ex if bi in wanted else 0)),
            example_rows=ex_rows,
        )
        run_system(loops.coefficients(bi), noise, settings, acc)
        if cov is not None:
            cov[bi] = _covariance(acc, n_steps - n_transient, settings.rates)
        if bi in wanted:
            if not settings.rates:  # the rate quantities' series were not simulated
                acc.examples[ex_quantities >= N_RAW] = np.nan
            examples[bi] = acc.examples
        progress.update(bi + 1)
    return SimulationResult(
        cov=cov, examples=examples, example_time=np.arange(n_ex) * dt * max(1, example_stride)
    )


class _Loops:
    """A batch's loops discretised at dt, and each system's coefficients for a kernel.

    The checks of the batch and the lengths (:func:`_steps`, :func:`_derivative_form`),
    the exact discretisation of every system (:func:`.kernel.discretised_loop`) and each
    system's :class:`SystemCoefficients`, its NMS filter designed once per 1/wn: what
    :func:`simulate_batch` and :func:`.recording.record_batch` share.
    """

    def __init__(self, systems: BatchSystems, dt: float, duration: float, transient: float):
        self.delay, self.n_transient, self.n_steps = _steps(systems, dt, duration, transient)
        self.filtered = _derivative_form(systems)
        self.systems, self.dt = systems, dt
        self.derivative_n = np.asarray(systems.derivative_n, dtype=float)
        self.phi, self.gam = discretised_loop(
            systems.inv_omega_n,
            systems.m * systems.g * systems.h,
            systems.k,
            systems.b,
            systems.inertia,
            systems.derivative_n if self.filtered else None,
            dt,
        )
        self.fields = {
            name: np.asarray(getattr(systems, name), dtype=float)
            for name in ("h", "m", "inertia", "kp", "ki", "kd", "k", "b", "inv_omega_n")
        }
        self._nms: dict[float, tuple[np.ndarray, np.ndarray]] = {}

    def coefficients(self, bi: int) -> SystemCoefficients:
        """System ``bi``'s coefficients (:func:`_coefficients`)."""
        iw = float(self.fields["inv_omega_n"][bi])
        if iw not in self._nms:
            self._nms[iw] = nms_discrete(iw, self.dt, form="state_space")
        return _coefficients(
            self.fields,
            bi,
            self.systems.g,
            self.derivative_n[bi] if self.filtered else 0.0,
            int(self.delay[bi]),
            (self.phi[bi], self.gam[bi]),
            self._nms[iw],
        )


def _steps(
    systems: BatchSystems, dt: float, duration: float, transient: float
) -> tuple[np.ndarray, int, int]:
    """Check the batch and lengths; return the delays (steps), the transient's and all steps."""
    duration = real("duration", duration, minimum=0, strict=True)
    transient = real("transient", transient, minimum=0)
    if systems.size == 0:
        raise ValueError("simulate_batch: the batch has no systems")
    tau = np.asarray(systems.tau, dtype=float)
    delay = np.round(tau / dt).astype(int)
    if np.any(np.abs(delay * dt - tau) > 1e-9 * np.maximum(tau, 1.0)) or np.any(delay < 1):
        raise ValueError(f"tau / dt must be a positive integer; tau = {np.unique(tau)}, dt = {dt}")
    n_transient = int(round(transient / dt))
    return delay, n_transient, n_transient + int(round(duration / dt))


def _derivative_form(systems: BatchSystems) -> bool:
    """Return True for the filtered derivative, False for the ideal; refuse a mixed batch."""
    filt = np.isfinite(np.asarray(systems.derivative_n, dtype=float))
    if filt.any() and not filt.all():
        raise ValueError("a batch must use one derivative form (ideal or filtered) throughout")
    return bool(filt.all())


def _check_noise(
    bsz: int,
    noise_taus: np.ndarray | None,
    keys: Sequence[Sequence[int | str]] | None,
    noise_values: Sequence[np.ndarray] | None,
) -> np.ndarray | None:
    """Check the noise arguments against the batch; return the checked time constants."""
    if noise_values is not None:
        return None
    if keys is None or noise_taus is None or len(keys) != bsz:
        raise ValueError("give noise_taus and one key per system, or noise_values")
    noise_taus = array("noise_taus", noise_taus, ndim=2, minimum=0, strict=True)
    if noise_taus.shape != (bsz, 3):
        raise ValueError(f"noise_taus must have shape {(bsz, 3)}; got {noise_taus.shape}")
    return noise_taus


def _check_flag(name: str, value: bool) -> bool:
    """Refuse a flag (``rates``, ``covariances``) that is not a bool."""
    if not isinstance(value, (bool, np.bool_)):
        raise ValueError(f"simulate_batch: {name} must be True or False; got {value!r}")
    return bool(value)


def _example_quantities(names: Sequence[str] | None) -> np.ndarray:
    """Return the kernel indices of the example quantities (all by default)."""
    known = list(QUANTITIES)
    if names is None:
        return np.arange(len(known))
    if isinstance(names, str) or not all(isinstance(n, str) for n in names):
        raise ValueError(
            f"simulate_batch: example_quantities must be a sequence of quantity names; "
            f"got {names!r}"
        )
    unknown = [n for n in names if n not in known]
    if unknown or len(set(names)) != len(names) or not len(names):
        raise ValueError(
            f"simulate_batch: example_quantities must name distinct quantities among "
            f"{known}; got {list(names)!r}"
        )
    return np.array([known.index(n) for n in names], dtype=np.int64)


def _smoothing(differentiator: Differentiator | None, rates: bool, dt: float) -> np.ndarray:
    """Return the differentiator's sections at 1/dt (a placeholder without rates)."""
    if not rates:
        return np.zeros((1, 6))  # not used: no quantity is differentiated
    if differentiator is None:
        raise ValueError("simulate_batch: give a differentiator for the rate quantities")
    return differentiator.sos(1.0 / dt)


def _given_noise(values: np.ndarray, bi: int, n_steps: int, active: np.ndarray) -> NoiseInputs:
    """Return given unit noises as the kernel's input (passed through unchanged)."""
    xi = np.ascontiguousarray(values, dtype=float)
    if xi.shape != (n_steps + 1, 3):
        raise ValueError(f"noise_values[{bi}] must have shape {(n_steps + 1, 3)}")
    return NoiseInputs(xi, np.zeros(3), np.ones(3), active)


def _coefficients(
    fields: dict[str, np.ndarray],
    bi: int,
    g: float,
    derivative_n: float,
    delay: int,
    matrices: tuple[np.ndarray, np.ndarray],
    nms: tuple[np.ndarray, np.ndarray],
) -> SystemCoefficients:
    """Return system ``bi``'s coefficients for the kernel.

    Its discrete matrices (Phi, Gamma), gains, body, delay (steps) and NMS filter (b, a).
    """
    phi, gam = matrices
    mg = fields["m"][bi] * g
    return SystemCoefficients(
        phi=phi,
        gam_u=gam[:, 0].copy(),
        gam_n=np.ascontiguousarray(gam[:, 1:].T),
        kp=float(fields["kp"][bi]),
        ki=float(fields["ki"][bi]),
        kd=float(fields["kd"][bi]),
        k=float(fields["k"][bi]),
        b=float(fields["b"][bi]),
        derivative_n=float(derivative_n),
        mg=float(mg),
        mgh=float(mg * fields["h"][bi]),
        h=float(fields["h"][bi]),
        inertia=float(fields["inertia"][bi]),
        delay=delay,
        nms_b=nms[0],
        nms_a=nms[1],
    )


def _covariance(acc: Accumulators, count: int, rates: bool) -> np.ndarray:
    """Return the (Q, 3, 3) covariances from the kernel's sums (NaN for absent rates)."""
    gram = acc.gram
    for i, j in ((1, 0), (2, 0), (2, 1)):
        gram[:, i, j] = gram[:, j, i]
    mean = acc.sums / count
    cov = gram / count - mean[:, :, None] * mean[:, None, :]
    if not rates:
        cov[N_RAW:] = np.nan
    return cov


class _Progress:
    """Log a batch's progress every so many seconds of wall time, and at its end."""

    def __init__(self, label: str, total: int, every: float) -> None:
        self.label, self.total, self.every = label, total, every
        self.started = self.last = time.perf_counter()

    def update(self, done: int) -> None:
        now = time.perf_counter()
        if now - self.last >= self.every or done == self.total:
            log.info(
                "%s: %d/%d systems (%.0f%%) in %.0f s",
                self.label,
                done,
                self.total,
                100.0 * done / self.total,
                now - self.started,
            )
            self.last = now
