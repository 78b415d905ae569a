"""A synthetic cohort for the experimental study of Masani et al. 2014 (Section 2.1).

Each subject gets an age, height and weight drawn from its group's distribution, a true
body that deviates from the anthropometric regressions the analysis uses (so that, as in
a lab, the analysis's m, h and I are estimates), controller gains and noise amplitudes
drawn from its group's distributions and screened with the project's Nyquist screen
(redrawn until accepted), and is then "measured": the simulated loop's torque and angle
become a force plate's COP and horizontal force and a laser's displacement at L3, each
with white sensor noise, sampled at 1 kHz, written in the recording format of
:mod:`quietstance.recordings`.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from .bodies import STANDARD_GRAVITY
from .loop import LoopGains
from .posturography import Differentiator
from .recordings import anthropometry
from .rng import make_rng
from .screening import frequency_grid, screen
from .simulate import QUANTITIES, SOURCES, BatchSystems, simulate_batch

__all__ = ["draw_cohort", "record_subject", "write_recordings", "write_subjects", "write_trials"]

G = STANDARD_GRAVITY


def _positive_normal(rng, mean, sd, floor):
    """A normal draw, redrawn below ``floor`` (rare for the cohort's distributions)."""
    while True:
        value = rng.normal(mean, sd)
        if value >= floor:
            return float(value)


def draw_cohort(
    groups: dict,
    body_cfg: dict,
    screening: dict,
    seed: int,
    *,
    b: float,
    tau: float,
    g: float = G,
    derivative_n: float = np.inf,
    max_draws: int = 200,
) -> pd.DataFrame:
    """Draw every subject (one row each, public and true properties together).

    ``groups`` maps a group name to its size, number of women, age/height/weight
    means and SDs, gain means and SDs and noise SD means with a log-normal spread;
    ``body_cfg`` holds the SDs of the individual deviations from the regressions and
    the laser height fraction. Subject j of group g draws from
    make_rng(seed, "cohort", g, j); a gain draw whose loop (``b`` N m s/rad, ``tau`` s,
    ``g`` m/s^2, ``derivative_n`` rad/s as in :func:`quietstance.simulate.loop_constants`)
    the screen rejects is drawn again (at most ``max_draws`` times). ``screening``: the
    margins, ``gain_margin_reading`` and, optionally, the frequency grid
    (``omega_min``, ``omega_max``, ``points_per_decade``; else
    :func:`~quietstance.screening.frequency_grid`'s defaults).
    """
    omega = frequency_grid(
        **{
            key: screening[key]
            for key in ("omega_min", "omega_max", "points_per_decade")
            if key in screening
        }
    )
    rows = []
    for group, cfg in groups.items():
        for j in range(int(cfg["n"])):
            rng = make_rng(seed, "cohort", group, j)
            sex = "F" if j < int(cfg["n_female"]) else "M"
            age = _positive_normal(rng, cfg["age"][0], cfg["age"][1], 18.0)
            height = _positive_normal(rng, cfg["height_cm"][0], cfg["height_cm"][1], 120.0) / 100
            mass = _positive_normal(rng, cfg["weight_kg"][0], cfg["weight_kg"][1], 30.0)
            # the true body: the analysis's regressions, each off by an individual factor
            est, dev = anthropometry(mass, height), body_cfg["deviation_sd"]
            m_true = est.m * (1 + dev["m"] * rng.standard_normal())
            h_true = est.h * (1 + dev["h"] * rng.standard_normal())
            shape = 1 + dev["k"] * rng.standard_normal()  # I / (m h^2) off the regression's
            inertia_true = est.inertia * (m_true / est.m) * (h_true / est.h) ** 2 * shape
            for attempt in range(max_draws):  # noqa: B007 - the count is recorded
                gains = {
                    name: max(0.0, rng.normal(*cfg["gains"][name]))
                    for name in ("kp", "ki", "kd", "k")
                }
                inv_wn = float(np.clip(rng.normal(*cfg["gains"]["inv_omega_n"]), 0.05, 0.3))
                verdict = screen(
                    LoopGains(
                        kp=[gains["kp"]],
                        ki=[gains["ki"]],
                        kd=[gains["kd"]],
                        k=[gains["k"]],
                        b=float(b),
                        tau=float(tau),
                        inv_omega_n=[inv_wn],
                        mgh=[m_true * g * h_true],
                        inertia=[inertia_true],
                        derivative_n=float(derivative_n),
                    ),
                    phase_margin_deg=screening["phase_margin_deg"],
                    gain_margin_db=screening["gain_margin_db"],
                    omega=omega,
                )
                if bool(verdict[f"accepted_{screening['gain_margin_reading']}"].iloc[0]):
                    break
            else:
                raise ValueError(
                    f"no accepted gains for subject {j} of group {group!r} in "
                    f"{max_draws} draws: check the group's gain distribution"
                )
            sd = {
                s: float(
                    cfg["noise_sd"][s][0] * np.exp(cfg["noise_sd"][s][1] * rng.standard_normal())
                )
                for s in SOURCES
            }
            rows.append(
                {
                    "id": f"{group[0].upper()}{j + 1:02d}",
                    "group": group,
                    "sex": sex,
                    "age": age,
                    "mass": mass,
                    "height": height,
                    "laser_height": float(body_cfg["laser_height_fraction"]) * height,
                    "true_m": m_true,
                    "true_h": h_true,
                    "true_inertia": inertia_true,
                    **gains,
                    "inv_omega_n": inv_wn,
                    "draws": attempt + 1,
                    **{f"sd_{s}": v for s, v in sd.items()},
                }
            )
    return pd.DataFrame(rows)


def record_subject(
    subject: pd.Series,
    *,
    n_trials: int,
    duration: float,
    transient: float,
    fs: float,
    b: float,
    tau: float,
    noise_taus,
    sensor_sd: dict,
    seed: int,
    differentiator: Differentiator,
    g: float = G,
    derivative_n: float = np.inf,
) -> list[pd.DataFrame]:
    """Simulate and measure the trials of one subject (see module doc); the subject's
    ``id`` seeds its trials and its sensor noise (so a subject's recordings do not
    depend on who else is in the cohort). The loop is the
    cohort's: ``b``, ``tau``, ``g`` and ``derivative_n`` as in :func:`draw_cohort`.

    COP = T / (m g) and f_AP = m h theta'' with theta'' = (m g h theta - T) / I (the
    feet are not modelled), laser_d = h_laser theta; white sensor noise of SD
    ``sensor_sd`` (cop_ap m, f_ap N, laser_d m) is added to each sample.
    """
    dt = 1.0 / fs
    n = int(n_trials)
    one = lambda v: np.full(n, float(v))  # noqa: E731
    systems = BatchSystems(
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
    subject_id = str(subject["id"])
    result = simulate_batch(
        systems,
        np.tile(np.asarray(noise_taus, float), (n, 1)),
        keys=[(subject_id, trial) for trial in range(n)],
        seed=seed,
        dt=dt,
        duration=duration,
        transient=transient,
        differentiator=differentiator,
        example_systems=list(range(n)),
        example_window=duration,
        example_stride=1,
    )
    sd = np.array([subject[f"sd_{s}"] for s in SOURCES])
    q_com, q_cop = list(QUANTITIES).index("com"), list(QUANTITIES).index("cop")
    m, h, inertia = subject["true_m"], subject["true_h"], subject["true_inertia"]
    trials = []
    for trial in range(n):
        series = result.examples[trial]  # (Q, 3, samples)
        theta = sd @ series[q_com] / h
        torque = sd @ series[q_cop] * m * g
        accel = (m * g * h * theta - torque) / inertia
        rng = make_rng(seed, "sensors", subject_id, trial)
        samples = theta.size
        trials.append(
            pd.DataFrame(
                {
                    "time": np.arange(samples) / fs,
                    "cop_ap": torque / (m * g) + sensor_sd["cop_ap"] * rng.standard_normal(samples),
                    "f_ap": m * h * accel + sensor_sd["f_ap"] * rng.standard_normal(samples),
                    "laser_d": subject["laser_height"] * theta
                    + sensor_sd["laser_d"] * rng.standard_normal(samples),
                }
            )
        )
    return trials


def write_subjects(folder: str | Path, cohort: pd.DataFrame) -> None:
    """Write the public subjects table (the recording format's subjects.csv)."""
    from .io import write_table
    from .recordings import SUBJECT_COLUMNS

    Path(folder).mkdir(parents=True, exist_ok=True)
    write_table(cohort[SUBJECT_COLUMNS], Path(folder) / "subjects.csv")


def write_trials(
    folder: str | Path, subject_id: str, tables: list[pd.DataFrame], fmt: str = "parquet"
) -> None:
    """Write one subject's trials as <id>_trial<k>.<fmt>, each atomically."""
    from .io import atomic_path

    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    for k, table in enumerate(tables, start=1):
        with atomic_path(folder / f"{subject_id}_trial{k}.{fmt}") as tmp:
            if fmt == "parquet":
                table.to_parquet(tmp, index=False, compression="zstd")
            else:
                table.to_csv(tmp, index=False)


def write_recordings(
    folder: str | Path, cohort: pd.DataFrame, trials: dict[str, list], fmt: str = "parquet"
) -> None:
    """Write a whole cohort in the recording format (subjects.csv and every trial)."""
    write_subjects(folder, cohort)
    for sid, tables in trials.items():
        write_trials(folder, sid, tables, fmt)
