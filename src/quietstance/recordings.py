"""Quiet-standing recordings: their file format, its validation, and the analysis of
Masani et al. 2014, Section 2.1.3, which runs alike on real and on synthetic data.

Format (a folder):

* ``subjects.csv`` -- one row per subject: ``id``, ``group``, ``sex``, ``age`` (years),
  ``mass`` (kg), ``height`` (m), ``laser_height`` (m, of the laser beam above the ankle
  joint);
* one file per trial, ``<id>_trial<k>.csv`` or ``.parquet``, with columns ``time`` (s),
  ``cop_ap`` (m, anteroposterior COP), ``f_ap`` (N, horizontal AP ground reaction force
  on the body) and ``laser_d`` (m, horizontal displacement of the body at the laser's
  height), at a uniform rate; all positive forward (anterior).

Signs: with f_ap the force on the body, f_ap = m x_COM'', and the paper's own Appendix 1
(I theta'' = m g h theta - TQ, TQ = m g x_COP) gives x_COP = x_COM - x_COM'' I / (m g h),
which is what we compute. The paper prints Eq. (1) (and A.2) with "+"; since its
laser-based COMaccl carries the same "+", the sign cannot come from a force-plate
convention: we take it for a sign slip and follow Eq. (A.1). A force plate's raw
horizontal channel is the force on the plate: negate it when building ``f_ap``.
Heights (``laser_height``, and h = 0.520 H) are measured from the ankle joint, the
pendulum's pivot.

Analysis per trial: m = 0.971 M, h = 0.520 H, I = 0.347 M H^2; COM = d h / h_laser;
velocities by the shared differentiator D; COMaccf = f_AP / m; COMaccl = D(COM vel);
dCOMaccf = D(COMaccf); dCOMaccl = D(COMaccl); the right-hand sides of Eqs. (1) and (2);
RMS after mean removal. A subject's value is the mean over its trials.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from .bodies import STANDARD_GRAVITY
from .posturography import Differentiator, rms

__all__ = [
    "RecordingError",
    "TRIAL_COLUMNS",
    "SUBJECT_COLUMNS",
    "analyse_trial",
    "analyse_recordings",
    "anthropometry",
    "load_subjects",
    "list_trials",
    "read_trial",
]

SUBJECT_COLUMNS = ["id", "group", "sex", "age", "mass", "height", "laser_height"]
TRIAL_COLUMNS = ["time", "cop_ap", "f_ap", "laser_d"]
G = STANDARD_GRAVITY
#: RMS measure columns and their factors from SI
MEASURES = {
    "cop_disp_rms_mm": 1e3,
    "com_disp_rms_mm": 1e3,
    "cop_vel_rms_mm_s": 1e3,
    "com_vel_rms_mm_s": 1e3,
    "com_acc_f_rms_mm_s2": 1e3,
    "com_acc_l_rms_mm_s2": 1e3,
    "dcom_acc_f_rms_mm_s3": 1e3,
    "dcom_acc_l_rms_mm_s3": 1e3,
    "eq1_f_rms_mm": 1e3,
    "eq1_l_rms_mm": 1e3,
    "eq2_f_rms_mm_s": 1e3,
    "eq2_l_rms_mm_s": 1e3,
}


class RecordingError(ValueError):
    """A recording that the analysis cannot use; the message names the file and column."""


@dataclass(frozen=True)
class Anthropometry:
    """Moving mass m (kg), COM height h (m) and inertia about the ankle I (kg m^2)."""

    m: float
    h: float
    inertia: float


def anthropometry(mass: float, height: float) -> Anthropometry:
    """Masani et al. 2.1.3: m = 0.971 M, h = 0.520 H, I = 0.347 M H^2 (k = 1.32)."""
    return Anthropometry(m=0.971 * mass, h=0.520 * height, inertia=0.347 * mass * height**2)


def load_subjects(folder: str | Path, groups: list[str]) -> pd.DataFrame:
    """Read and check ``subjects.csv``: columns, finite positive numbers, known groups."""
    path = Path(folder) / "subjects.csv"
    if not path.exists():
        raise RecordingError(f"{path}: no subjects table (expected columns {SUBJECT_COLUMNS})")
    table = pd.read_csv(path, dtype={"id": str})
    missing = [c for c in SUBJECT_COLUMNS if c not in table.columns]
    if missing:
        raise RecordingError(f"{path}: missing column(s) {missing}; expected {SUBJECT_COLUMNS}")
    for col in ("age", "mass", "height", "laser_height"):
        values = pd.to_numeric(table[col], errors="coerce")
        bad = ~np.isfinite(values) | (values <= 0)
        if bad.any():
            rows = table.loc[bad, "id"].tolist()
            raise RecordingError(
                f"{path}: column '{col}' must be a positive number; subjects {rows}"
            )
        table[col] = values.astype(float)
    unknown = sorted(set(table["group"]) - set(groups))
    if unknown:
        raise RecordingError(
            f"{path}: column 'group' has unknown group(s) {unknown}; expected one of {groups}"
        )
    if table["id"].duplicated().any():
        raise RecordingError(
            f"{path}: column 'id' has repeated subjects "
            f"{table.loc[table['id'].duplicated(), 'id'].tolist()}"
        )
    return table


def list_trials(folder: str | Path, subject_ids: list[str]) -> dict[str, list[Path]]:
    """The trial files of each subject, sorted by trial number; every subject needs one."""
    folder = Path(folder)
    pattern = re.compile(r"^(?P<id>.+)_trial(?P<k>\d+)\.(csv|parquet)$")
    found: dict[str, list[tuple[int, Path]]] = {s: [] for s in subject_ids}
    for path in sorted(folder.iterdir()):
        match = pattern.match(path.name)
        if match and match["id"] in found:
            found[match["id"]].append((int(match["k"]), path))
    empty = [s for s, files in found.items() if not files]
    if empty:
        raise RecordingError(
            f"{folder}: no trial files (<id>_trial<k>.csv or .parquet) for subject(s) {empty}"
        )
    return {s: [p for _, p in sorted(files)] for s, files in found.items()}


def read_trial(path: str | Path, fs: float, min_duration: float) -> pd.DataFrame:
    """Read one trial and check its columns, values and sampling (rate ``fs`` Hz)."""
    path = Path(path)
    table = pd.read_parquet(path) if path.suffix == ".parquet" else pd.read_csv(path)
    missing = [c for c in TRIAL_COLUMNS if c not in table.columns]
    if missing:
        raise RecordingError(f"{path}: missing column(s) {missing}; expected {TRIAL_COLUMNS}")
    for col in TRIAL_COLUMNS:
        values = pd.to_numeric(table[col], errors="coerce").to_numpy(float)
        bad = ~np.isfinite(values)
        if bad.any():
            raise RecordingError(
                f"{path}: column '{col}' has {int(bad.sum())} NaN or "
                f"infinite value(s), the first at row {int(np.argmax(bad))}"
            )
    time = table["time"].to_numpy(float)
    if time.size < 2:
        raise RecordingError(f"{path}: column 'time' has fewer than two samples")
    steps = np.diff(time)
    if np.any(np.abs(steps - 1.0 / fs) > 1e-3 / fs):
        worst = float(steps[np.argmax(np.abs(steps - 1.0 / fs))])
        raise RecordingError(
            f"{path}: column 'time' is not sampled uniformly at {fs:g} Hz (a step of {worst:g} s)"
        )
    if time[-1] - time[0] < min_duration:
        raise RecordingError(
            f"{path}: column 'time' spans {time[-1] - time[0]:.2f} s, "
            f"shorter than the {min_duration:g} s the analysis needs"
        )
    return table[TRIAL_COLUMNS].astype(float)


def analyse_trial(
    trial: pd.DataFrame,
    subject,
    fs: float,
    differentiator: Differentiator,
    discard: float,
    exact: Anthropometry | None = None,
) -> dict[str, float]:
    """RMS of every measure of one trial (Masani et al. 2.1.3), in mm-based units.

    ``subject`` provides mass, height and laser_height; ``exact`` overrides the
    anthropometric regressions (for oracle tests). The first ``discard`` seconds of
    every series are left out, and as many at the end (the filter's edges).
    """
    body = exact or anthropometry(float(subject["mass"]), float(subject["height"]))
    d = differentiator
    cop = trial["cop_ap"].to_numpy()
    com = trial["laser_d"].to_numpy() * body.h / float(subject["laser_height"])
    acc_f = trial["f_ap"].to_numpy() / body.m
    # the zero-phase form: the sums of Eqs. (1)-(2) mix series differentiated 0-3 times
    cop_vel, com_vel = d.zero_phase(cop, fs), d.zero_phase(com, fs)
    acc_l = d.zero_phase(com_vel, fs)
    dacc_f, dacc_l = d.zero_phase(acc_f, fs), d.zero_phase(acc_l, fs)
    ratio = body.inertia / (body.m * G * body.h)
    series = {
        "cop_disp_rms_mm": cop,
        "com_disp_rms_mm": com,
        "cop_vel_rms_mm_s": cop_vel,
        "com_vel_rms_mm_s": com_vel,
        "com_acc_f_rms_mm_s2": acc_f,
        "com_acc_l_rms_mm_s2": acc_l,
        "dcom_acc_f_rms_mm_s3": dacc_f,
        "dcom_acc_l_rms_mm_s3": dacc_l,
        # Eq. (1), x_COP = x_COM - x_COM'' I/(m g h), and its derivative Eq. (2), in this
        # format's signs (module doc: the paper's "+" is the sign of the plate's force)
        "eq1_f_rms_mm": com - acc_f * ratio,
        "eq1_l_rms_mm": com - acc_l * ratio,
        "eq2_f_rms_mm_s": com_vel - dacc_f * ratio,
        "eq2_l_rms_mm_s": com_vel - dacc_l * ratio,
    }
    cut = int(round(discard * fs))
    keep = slice(cut, len(cop) - cut)
    return {name: float(rms(v[keep])) * MEASURES[name] for name, v in series.items()}


def analyse_recordings(
    folder: str | Path,
    *,
    groups: list[str],
    fs: float,
    differentiator: Differentiator,
    discard: float,
    min_duration: float,
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Analyse every trial of a folder; return (per-trial RMS, per-subject means).

    Every file is read and checked before any result is returned, so that bad data stop
    the analysis with a message naming the file and the column.
    """
    subjects = load_subjects(folder, groups)
    trials = list_trials(folder, subjects["id"].tolist())
    rows = []
    for _, subject in subjects.iterrows():
        for k, path in enumerate(trials[subject["id"]], start=1):
            trial = read_trial(path, fs, min_duration)
            rows.append(
                {
                    "id": subject["id"],
                    "group": subject["group"],
                    "trial": k,
                    **analyse_trial(trial, subject, fs, differentiator, discard),
                }
            )
    per_trial = pd.DataFrame(rows)
    measures = list(MEASURES)
    per_subject = per_trial.groupby(["id", "group"], sort=False)[measures].mean().reset_index()
    per_subject = subjects[["id", "sex", "age", "mass", "height"]].merge(per_subject, on="id")
    return per_trial, per_subject


FIG2A_MEASURES = [
    "cop_disp_rms_mm",
    "com_disp_rms_mm",
    "com_vel_rms_mm_s",
    "cop_vel_rms_mm_s",
    "com_acc_f_rms_mm_s2",
    "com_acc_l_rms_mm_s2",
]
FIG2B_PAIRS = [
    ("COP disp - COM disp", "com_disp_rms_mm", "cop_disp_rms_mm"),
    ("COP vel - COM vel", "com_vel_rms_mm_s", "cop_vel_rms_mm_s"),
    ("COP vel - COMaccf", "com_acc_f_rms_mm_s2", "cop_vel_rms_mm_s"),
    ("COP vel - COMaccl", "com_acc_l_rms_mm_s2", "cop_vel_rms_mm_s"),
    ("COP vel - dCOMaccf", "dcom_acc_f_rms_mm_s3", "cop_vel_rms_mm_s"),
    ("COP vel - dCOMaccl", "dcom_acc_l_rms_mm_s3", "cop_vel_rms_mm_s"),
]
#: Fig. 3: left-hand side (x) against the right-hand side (y) of Eqs. (1) and (2)
FIG3_PAIRS = [
    ("A: Eq. 1, COMaccf", "cop_disp_rms_mm", "eq1_f_rms_mm"),
    ("B: Eq. 1, COMaccl", "cop_disp_rms_mm", "eq1_l_rms_mm"),
    ("C: Eq. 2, dCOMaccf", "cop_vel_rms_mm_s", "eq2_f_rms_mm_s"),
    ("D: Eq. 2, dCOMaccl", "cop_vel_rms_mm_s", "eq2_l_rms_mm_s"),
]

__all__ += ["FIG2A_MEASURES", "FIG2B_PAIRS", "FIG3_PAIRS"]
