"""A synthetic cohort for the experimental study of Masani et al. 2014 (Section 2.1).

Studies layer: imports the tools (:mod:`quietstance.models`, :mod:`quietstance.screening`,
:mod:`quietstance.simulation`, :mod:`quietstance.rng`) and pandas.

Each subject gets an age, height and weight drawn from its group's distribution (within
bounds), a true body that deviates from the anthropometric regressions the analysis uses
(so that, as in a lab, the analysis's m, h and I are estimates), controller gains and
noise amplitudes drawn from its group's distributions and screened with the project's
Nyquist screen (redrawn until accepted, a bounded number of times), and is then
"measured": the simulated loop's torque and angle become a force plate's COP and
horizontal force and a laser's displacement at L3, each with white sensor noise, written
in the recording format of :mod:`quietstance.recordings`.
"""

from __future__ import annotations

import copy
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import pandas as pd

from ...._checks import array, integer, real
from ....models.body import STANDARD_GRAVITY, anthropometry
from ....models.pendulum_loop import LoopGains
from ....rng import make_rng
from ....screening import frequency_grid, screen
from ....simulation import SOURCES, BatchSystems, lab_record
from ....simulation.lab import sampling_stride
from ....simulation.recording import record_batch

__all__ = ["DEFAULT_BOUNDS", "draw_cohort", "passive_damping", "record_subject"]

G = STANDARD_GRAVITY
STREAM = "masani2014_sim"
"""The random stream of the cohort's simulations (shared with the simulation study)."""

DEFAULT_BOUNDS = {"age": (18.0, np.inf), "height_cm": (120.0, np.inf), "weight_kg": (30.0, np.inf)}
"""Bounds of the drawn age (years), height (cm) and weight (kg): a draw outside is redrawn."""

MAX_REDRAWS = 1000
"""Redraws allowed for one bounded draw before the distribution is judged impossible."""


def _bounded_normal(
    rng: np.random.Generator, mean: float, sd: float, bounds: tuple[float, float], what: str
) -> float:
    """Draw N(mean, sd), redrawn outside ``bounds``, at most :data:`MAX_REDRAWS` times."""
    low, high = bounds
    for _ in range(MAX_REDRAWS):
        value = rng.normal(mean, sd)
        if low <= value <= high:
            return float(value)
    raise ValueError(
        f"'masani2014.experiment.groups.{what}': N({mean:g}, {sd:g}) gave no value within "
        f"[{low:g}, {high:g}] in {MAX_REDRAWS} draws: check its mean and SD (a unit slip?)"
    )


def draw_cohort(
    groups: Mapping[str, Mapping[str, Any]],
    body_cfg: Mapping[str, Any],
    screening: Mapping[str, Any],
    seed: int,
    *,
    b: float,
    tau: float,
    g: float = G,
    derivative_n: float = np.inf,
    max_draws: int = 200,
    bounds: Mapping[str, tuple[float, float]] = DEFAULT_BOUNDS,
) -> pd.DataFrame:
    """Draw every subject of the cohort (one row each, public and true properties).

    Subject j of group g draws from ``make_rng(seed, "cohort", g, j)``, so adding a
    subject changes no one else.

    Parameters
    ----------
    groups : mapping of str to mapping
        Per group: ``n``, ``n_female``, ``age``, ``height_cm`` and ``weight_kg`` as
        [mean, SD], ``gains`` (``kp``, ``ki``, ``kd``, ``k``, ``inv_omega_n`` as
        [mean, SD], and optionally ``b``: the group's own passive damping, then a
        column of the table) and ``noise_sd`` (``n1``, ``n2``, ``n3`` as [median,
        log-SD]).
    body_cfg : mapping
        ``deviation_sd`` (``m``, ``h``, ``k``: relative SDs of the true body from the
        regressions) and ``laser_height_fraction`` (laser height / body height).
    screening : mapping
        ``phase_margin_deg``, ``gain_margin_db``, ``gain_margin_reading`` and,
        optionally, ``omega_min``, ``omega_max``, ``points_per_decade``.
    seed : int
        Root seed.
    b, tau : float
        Passive damping (N m s/rad; unless a group draws its own) and neural delay (s)
        of every subject's loop.
    g : float, default 9.81
        Gravitational acceleration (m/s^2).
    derivative_n : float, default inf
        Derivative filter coefficient (rad/s).
    max_draws : int, default 200
        Gain draws per subject before the group's distribution is judged unscreenable.
    bounds : mapping, default :data:`DEFAULT_BOUNDS`
        (low, high) of ``age``, ``height_cm`` and ``weight_kg``.

    Returns
    -------
    DataFrame
        One row per subject: ``id``, ``group``, ``sex``, ``age``, ``mass``, ``height``,
        ``laser_height``, the true body (``true_m``, ``true_h``, ``true_inertia``), the
        gains, ``draws`` (gain draws needed) and the noise SDs ``sd_n1`` ...

    Raises
    ------
    TypeError, ValueError
        If ``b``, ``tau``, ``g``, ``derivative_n`` or ``max_draws`` is not of its documented
        type, shape or range (the error names the argument).
    ValueError
        If a bounded draw or the screen fails after the allowed number of draws.

    Examples
    --------
    >>> group = {"n": 2, "n_female": 1, "age": [27.2, 4.5], "height_cm": [168.0, 9.0],
    ...          "weight_kg": [62.3, 10.9],
    ...          "gains": {"kp": [100.0, 40.0], "ki": [100.0, 40.0], "kd": [200.0, 40.0],
    ...                    "k": [600.0, 100.0], "inv_omega_n": [0.1, 0.01]},
    ...          "noise_sd": {"n1": [0.005, 0.3], "n2": [4.5, 0.3], "n3": [0.2, 0.3]}}
    >>> body = {"deviation_sd": {"m": 0.01, "h": 0.02, "k": 0.05},
    ...         "laser_height_fraction": 0.59}
    >>> screening = {"phase_margin_deg": 5.0, "gain_margin_db": 2.0,
    ...              "gain_margin_reading": "upper"}
    >>> cohort = draw_cohort({"young": group}, body, screening, 1, b=5.0, tau=0.08)
    >>> cohort["id"].tolist()
    ['Y01', 'Y02']
    """
    b, tau = real("b", b, minimum=0), real("tau", tau, minimum=0)
    g = real("g", g, minimum=0, strict=True)
    derivative_n = real("derivative_n", derivative_n, minimum=0, strict=True, allow_inf=True)
    max_draws = integer("max_draws", max_draws, minimum=1)
    omega = frequency_grid(
        **{
            key: screening[key]
            for key in ("omega_min", "omega_max", "points_per_decade")
            if key in screening
        }
    )
    loop = {"b": b, "tau": tau, "g": g, "derivative_n": derivative_n}
    subjects = []
    for group, cfg in groups.items():
        for j in range(int(cfg["n"])):
            rng = make_rng(seed, "cohort", group, j)
            person = _draw_person(rng, cfg, body_cfg, bounds, str(group))
            subjects.append((group, j, cfg, rng, person))
    accepted = _draw_all_gains(subjects, loop, screening, omega, max_draws)
    rows = []
    for (group, j, cfg, rng, person), (gains, inv_wn, draws) in zip(
        subjects, accepted, strict=True
    ):
        sd = {
            s: float(cfg["noise_sd"][s][0] * np.exp(cfg["noise_sd"][s][1] * rng.standard_normal()))
            for s in SOURCES
        }
        rows.append(
            {
                "id": f"{group[0].upper()}{j + 1:02d}",
                "group": group,
                "sex": "F" if j < int(cfg["n_female"]) else "M",
                **person,
                **gains,
                "inv_omega_n": inv_wn,
                "draws": draws,
                **{f"sd_{s}": v for s, v in sd.items()},
            }
        )
    return pd.DataFrame(rows)


def _draw_person(
    rng: np.random.Generator,
    cfg: Mapping[str, Any],
    body_cfg: Mapping[str, Any],
    bounds: Mapping[str, tuple[float, float]],
    where: str,
) -> dict[str, float]:
    """Draw a subject's age, height and weight, and its true body (module doc)."""
    age = _bounded_normal(rng, *cfg["age"], bounds["age"], f"{where}.age")
    height = (
        _bounded_normal(rng, *cfg["height_cm"], bounds["height_cm"], f"{where}.height_cm") / 100
    )
    mass = _bounded_normal(rng, *cfg["weight_kg"], bounds["weight_kg"], f"{where}: weight_kg")
    # the true body: the analysis's regressions, each off by an individual factor
    est, dev = anthropometry(mass, height), body_cfg["deviation_sd"]
    m_true = est.m * (1 + dev["m"] * rng.standard_normal())
    h_true = est.h * (1 + dev["h"] * rng.standard_normal())
    shape = 1 + dev["k"] * rng.standard_normal()  # I / (m h^2) off the regression's
    inertia_true = est.inertia * (m_true / est.m) * (h_true / est.h) ** 2 * shape
    return {
        "age": age,
        "mass": mass,
        "height": height,
        "laser_height": float(body_cfg["laser_height_fraction"]) * height,
        "true_m": m_true,
        "true_h": h_true,
        "true_inertia": inertia_true,
    }


GAIN_ROUND = 8
"""Candidate gains drawn per subject and screened together in each round."""


def _candidate(rng: np.random.Generator, cfg: Mapping[str, Any]) -> tuple[dict[str, float], float]:
    """Draw one candidate: the gains (b last, for a group that draws its own) and 1/wn."""
    gains = {name: max(0.0, rng.normal(*cfg[name])) for name in ("kp", "ki", "kd", "k")}
    inv_wn = float(np.clip(rng.normal(*cfg["inv_omega_n"]), 0.05, 0.3))
    if "b" in cfg:  # a group's own passive damping (drawn last, so that groups
        # without one draw exactly as before)
        gains["b"] = max(0.0, rng.normal(*cfg["b"]))
    return gains, inv_wn


def _draw_all_gains(
    subjects: list[tuple[Any, int, Mapping[str, Any], np.random.Generator, dict[str, float]]],
    loop: Mapping[str, float],
    screening: Mapping[str, Any],
    omega: np.ndarray,
    max_draws: int,
) -> list[tuple[dict[str, float], float, int]]:
    """Draw each subject's gains and 1/wn until the screen accepts them, all at once.

    Each subject draws candidates from its own generator, one after another, and keeps
    the first the screen accepts (its number of draws recorded). The candidates of every
    subject still drawing are screened together, ``GAIN_ROUND`` per subject per round,
    from a copy of its generator; the generator itself then draws exactly the
    candidates up to the accepted one, so it ends where a one-by-one search would, and
    the screen judges each configuration alone: the same gains, draws and later draws.
    """
    reading = f"accepted_{screening['gain_margin_reading']}"
    found: list[tuple[dict[str, float], float, int] | None] = [None] * len(subjects)
    done = [0] * len(subjects)
    for _ in range(max_draws):  # each round draws at least one candidate per subject
        pending = [i for i, f in enumerate(found) if f is None]
        if not pending:
            break
        batch = []
        for i in pending:
            _, _, cfg, rng, _ = subjects[i]
            ahead = copy.deepcopy(rng)
            k = min(GAIN_ROUND, max_draws - done[i])
            batch += [(i, *_candidate(ahead, cfg["gains"])) for _ in range(k)]
        verdict = screen(
            LoopGains(
                kp=[c[1]["kp"] for c in batch],
                ki=[c[1]["ki"] for c in batch],
                kd=[c[1]["kd"] for c in batch],
                k=[c[1]["k"] for c in batch],
                b=[float(c[1].get("b", loop["b"])) for c in batch],
                tau=float(loop["tau"]),
                inv_omega_n=[c[2] for c in batch],
                mgh=[subjects[c[0]][4]["true_m"] * loop["g"] * subjects[c[0]][4]["true_h"]
                     for c in batch],
                inertia=[subjects[c[0]][4]["true_inertia"] for c in batch],
                derivative_n=float(loop["derivative_n"]),
            ),
            phase_margin_deg=screening["phase_margin_deg"],
            gain_margin_db=screening["gain_margin_db"],
            omega=omega,
        )[reading].to_numpy(bool)  # fmt: skip
        for i in pending:
            _, _, cfg, rng, _ = subjects[i]
            mine = [n for n, c in enumerate(batch) if c[0] == i]
            ok = [n for n in mine if verdict[n]]
            taken = mine.index(ok[0]) + 1 if ok else len(mine)
            for _ in range(taken):  # the generator draws what the search used
                _candidate(rng, cfg["gains"])
            done[i] += taken
            if ok:
                found[i] = (batch[ok[0]][1], batch[ok[0]][2], done[i])
        for i in pending:
            if found[i] is None and done[i] >= max_draws:
                group, j = subjects[i][0], subjects[i][1]
                raise ValueError(
                    f"no accepted gains for subject {j} of group {group!r} in {max_draws} "
                    f"draws: the gains of 'masani2014.experiment.groups.{group}.gains' are "
                    "mostly unstable or below the screen's margins"
                )
    return [f for f in found if f is not None]


def passive_damping(subject: Mapping[str, Any], b: float) -> float:
    """Return a subject's passive damping B: its own where its group draws one, else ``b``.

    Parameters
    ----------
    subject : mapping
        A cohort row; a group with ``gains.b`` gives its subjects a finite ``b`` column,
        the others have none or NaN there (:func:`draw_cohort`).
    b : float
        Everyone's passive damping (N m s/rad).

    Returns
    -------
    float
        B (N m s/rad).

    Examples
    --------
    >>> passive_damping({"b": 55.0}, 5.0), passive_damping({"b": float("nan")}, 5.0)
    (55.0, 5.0)
    """
    b = real("b", b, minimum=0)
    own = subject.get("b")
    return real("subject['b']", own, minimum=0) if own is not None and np.isfinite(own) else b


def record_subject(
    subject: Mapping[str, Any],
    *,
    n_trials: int,
    duration: float,
    transient: float,
    fs: float,
    b: float,
    tau: float,
    noise_taus: Sequence[float],
    sensor_sd: Mapping[str, float],
    seed: int,
    g: float = G,
    derivative_n: float = np.inf,
    truth: bool = False,
    dt: float | None = None,
    lowpass: Mapping[str, Any] | None = None,
) -> list[pd.DataFrame]:
    """Simulate and measure the trials of one subject.

    COP = T / (m g) and f_AP = m h theta'' with theta'' = (m g h theta - T) / I (the
    feet are not modelled), laser_d = h_laser theta; white sensor noise of SD
    ``sensor_sd`` is added to each sample. The subject's ``id`` seeds its trials and
    its sensor noise, so its recordings do not depend on who else is in the cohort.

    With a simulation step ``dt`` below 1/fs the body moves between samples: the lean
    and torque are simulated at dt and recorded through the lab's ``lowpass`` at fs
    (:func:`quietstance.simulation.lab_record`), the sensor noise added after.

    Parameters
    ----------
    subject : mapping
        A row of :func:`draw_cohort`'s table.
    n_trials : int
        Trials, >= 1.
    duration, transient : float
        Recorded length and discarded start-up (s).
    fs : float
        Sampling rate (Hz).
    b, tau : float
        Passive damping (N m s/rad; the subject's own ``b`` when it has one) and neural
        delay (s), as in :func:`draw_cohort`.
    noise_taus : sequence of float, length 3
        Time constants of n1, n2, n3 (s).
    sensor_sd : mapping
        White sensor-noise SDs: ``cop_ap`` (m), ``f_ap`` (N), ``laser_d`` (m).
    seed : int
        Root seed.
    g, derivative_n : float
        As in :func:`draw_cohort`.
    truth : bool, default False
        Also return the true COM (column ``com_true``, m: h theta, no sensor noise),
        for validating COM estimators; the other columns do not change.
    dt : float or None, default None
        Simulation step (s); 1 / (dt fs) a whole number. None: 1/fs (the loop held
        constant between samples; no filter).
    lowpass : mapping or None, default None
        The lab's filter before sampling: ``cutoff_hz``, ``order`` and ``zero_phase``
        (:func:`quietstance.simulation.lab_record`); None: none (samples of the
        simulation, as a lab without an anti-alias filter would alias).

    Returns
    -------
    list of DataFrame
        One table per trial with ``time`` (s), ``cop_ap`` (m), ``f_ap`` (N) and
        ``laser_d`` (m), and ``com_true`` (m) with ``truth``.

    Raises
    ------
    TypeError, ValueError
        If ``b``, ``tau``, ``g``, ``derivative_n``, ``n_trials``, ``fs``, ``duration`` or
        ``noise_taus`` is not of its documented type, shape or range (the error names the
        argument).

    Examples
    --------
    >>> subject = {"id": "Y01", "true_m": 60.0, "true_h": 0.87, "true_inertia": 61.0,
    ...            "kp": 100.0, "ki": 100.0, "kd": 200.0, "k": 600.0, "inv_omega_n": 0.1,
    ...            "laser_height": 0.99, "sd_n1": 0.005, "sd_n2": 4.5, "sd_n3": 0.2}
    >>> trials = record_subject(subject, n_trials=1, duration=2.0, transient=1.0, fs=1000.0,
    ...                         b=5.0, tau=0.08, noise_taus=[100.0, 100.0, 0.25],
    ...                         sensor_sd={"cop_ap": 5e-5, "f_ap": 0.02, "laser_d": 1e-5},
    ...                         seed=1)
    >>> trials[0].shape
    (2000, 4)
    """
    b, tau = real("b", b, minimum=0), real("tau", tau, minimum=0)
    g = real("g", g, minimum=0, strict=True)
    derivative_n = real("derivative_n", derivative_n, minimum=0, strict=True, allow_inf=True)
    n_trials, fs = integer("n_trials", n_trials, minimum=1), real("fs", fs, minimum=0, strict=True)
    duration = real("duration", duration, minimum=0, strict=True)
    noise_taus = array("noise_taus", noise_taus, ndim=1, minimum=0, strict=True)
    n = int(n_trials)
    b = passive_damping(subject, b)
    step = 1.0 / fs if dt is None else real("dt", dt, minimum=0, strict=True)
    stride = sampling_stride(step, fs)
    missing = sorted({"cop_ap", "f_ap", "laser_d"} - set(sensor_sd))
    if missing:
        raise ValueError(f"sensor_sd needs an SD for each channel; {missing} missing")
    for channel in ("cop_ap", "f_ap", "laser_d"):
        real(f"sensor_sd['{channel}']", sensor_sd[channel], minimum=0)
    systems = _trial_systems(subject, n, b=b, tau=tau, g=g, derivative_n=derivative_n)
    subject_id = str(subject["id"])
    sd = np.array([real(f"subject['sd_{s}']", subject[f"sd_{s}"], minimum=0) for s in SOURCES])
    # the three sources summed at the subject's amplitudes, in one pass (a source of
    # zero amplitude, e.g. the identification's white design's n1 and n2, costs nothing)
    thetas, torques = record_batch(
        systems,
        np.tile(np.asarray(noise_taus, float), (n, 1)),
        np.tile(sd, (n, 1)),
        keys=[(subject_id, trial) for trial in range(n)],
        seed=seed,
        stream=STREAM,
        dt=step,
        duration=duration,
        transient=transient,
    )
    trials = []
    for trial in range(n):
        theta, torque = thetas[trial], torques[trial]
        if stride > 1 or lowpass is not None:
            theta, torque = lab_record(np.stack([theta, torque]), step, fs, **dict(lowpass or {}))
        rng = make_rng(seed, "sensors", subject_id, trial)
        trials.append(_measure(subject, theta, torque, g, fs, sensor_sd, rng, truth))
    return trials


def _trial_systems(
    subject: Mapping[str, Any], n: int, *, b: float, tau: float, g: float, derivative_n: float
) -> BatchSystems:
    """Return ``n`` copies of the subject's true loop, one system per trial."""
    one = lambda v: np.full(n, float(v))  # noqa: E731
    return BatchSystems(
        h=one(subject["true_h"]),
        m=one(subject["true_m"]),
        inertia=one(subject["true_inertia"]),
        kp=one(subject["kp"]),
        ki=one(subject["ki"]),
        kd=one(subject["kd"]),
        k=one(subject["k"]),
        b=one(b),
        tau=one(tau),
        inv_omega_n=one(subject["inv_omega_n"]),
        derivative_n=one(derivative_n),
        g=float(g),
    )


def _measure(
    subject: Mapping[str, Any],
    theta: np.ndarray,
    torque: np.ndarray,
    g: float,
    fs: float,
    sensor_sd: Mapping[str, float],
    rng: np.random.Generator,
    truth: bool,
) -> pd.DataFrame:
    """Return one trial as the lab records it: each channel plus its white sensor noise."""
    m, h, inertia = subject["true_m"], subject["true_h"], subject["true_inertia"]
    accel = (m * g * h * theta - torque) / inertia
    samples = theta.size
    clean = {
        "cop_ap": torque / (m * g),
        "f_ap": m * h * accel,
        "laser_d": subject["laser_height"] * theta,
    }
    # the channels draw their noise in this order from one stream, up to the last
    # noisy one (a noise-free recording draws nothing); a noise-free channel adds none
    draws = max((i + 1 for i, c in enumerate(clean) if sensor_sd[c] != 0.0), default=0)
    columns = {"time": np.arange(samples) / fs}
    for i, (channel, signal) in enumerate(clean.items()):
        z = rng.standard_normal(samples) if i < draws else None
        noise_sd = sensor_sd[channel]
        columns[channel] = signal if noise_sd == 0.0 else signal + noise_sd * z
    table = pd.DataFrame(columns)
    if truth:
        table["com_true"] = h * theta
    return table
