"""Masani et al.'s analysis on real recordings: the Human Balance Evaluation Database.

Studies layer: imports the tools (:mod:`quietstance.recordings.hbedb`,
:mod:`quietstance.posturography`) and the Masani study's analysis and tables
(:mod:`quietstance.studies.masani2014.experiment`), which it applies unchanged to
force-plate-only recordings: the same measures, with the COM estimated from the plate.

Per trial: the HBEDB authors' COP measures (mean speed and 95 % ellipse area of the
planar COP, matched to their ``COPvelo`` and ``COParea``) and Masani's RMS measures
(COP and COM displacement and velocity, COMacc = f_AP / m, dCOMacc). Per subject: the
mean over trials. Then Fig. 2's analogue: young vs old t-tests (when each group has
enough subjects), Pearson r pooled over subjects, and r pooled over trials.
"""

from __future__ import annotations

import logging
from collections.abc import Sequence

import pandas as pd

from ..._checks import choice, frame
from ...posturography import Differentiator, ellipse_area, mean_speed
from ...recordings import Plausibility
from ...recordings.hbedb import (
    SURFACES,
    VISIONS,
    HBEDBFolder,
    hbedb_subjects,
    open_hbedb,
    read_hbedb_trial,
)
from ...stats import correlations
from ..masani2014.experiment.analysis import FIG2B_PAIRS, analyse_force_plate_trial
from ..masani2014.experiment.tables import MIN_CORRELATION_N, fig2_tables, fig3_tables

__all__ = [
    "TRIAL_KEYS",
    "central_claim",
    "empty_selection",
    "hbedb_tables",
    "measure_trials",
    "subject_means",
]

log = logging.getLogger(__name__)

TRIAL_KEYS = ["trial", "subject", "vision", "surface", "group"]
"""The identity and condition columns of the per-trial table."""


def _conditions(table: pd.DataFrame) -> str:
    """Describe the (vision, surface) conditions of a table's rows, with their counts."""
    if table.empty:
        return "none"
    counts = table.groupby(["Vision", "Surface"], sort=True).size()
    return ", ".join(f"{v}/{s} ({n})" for (v, s), n in counts.items())


def empty_selection(db: HBEDBFolder, group_column: str = "AgeGroup") -> str | None:
    """Explain why an HBEDB selection holds no trial, or return None if it holds some.

    Parameters
    ----------
    db : HBEDBFolder
        The opened folder and its selection
        (:func:`quietstance.recordings.hbedb.open_hbedb`).
    group_column : str, default "AgeGroup"
        The metadata column of the groups (as given to ``open_hbedb``).

    Returns
    -------
    str or None
        None if ``db.trials`` has a row; else the conditions (vision/surface, with
        trial counts) of the folder's metadata and of its trial files.

    Examples
    --------
    >>> import quietstance, pathlib
    >>> sample = pathlib.Path(quietstance.__file__).parents[2] / "data/hbedb_sample"
    >>> empty_selection(open_hbedb(sample)) is None
    True
    >>> import shutil, tempfile
    >>> part = pathlib.Path(tempfile.mkdtemp())  # the metadata and one eyes-open trial
    >>> _ = shutil.copy(sample / "BDSinfo.txt", part)
    >>> _ = shutil.copytree(sample / "data", part / "data",
    ...                     ignore=lambda d, names: [n for n in names if n != "BDS00001.txt.gz"])
    >>> print(empty_selection(open_hbedb(part, vision=["Closed"])))
    no trial file of the selected conditions: the metadata lists Closed/Firm (15), \
Closed/Foam (15), Open/Firm (15), Open/Foam (15); the folder's trial files are Open/Firm (1)
    """
    if len(db.trials):
        return None
    present = open_hbedb(db.folder, vision=VISIONS, surface=SURFACES, group_column=group_column)
    return (
        "no trial file of the selected conditions: the metadata lists "
        f"{_conditions(db.metadata)}; the folder's trial files are "
        f"{_conditions(present.trials)}"
    )


def measure_trials(
    db: HBEDBFolder,
    rows: Sequence[int],
    *,
    differentiator: Differentiator,
    discard: float,
    min_duration: float,
    com_estimator: str,
    plausibility: Plausibility | None = None,
) -> pd.DataFrame:
    """Measure the selected trials at ``rows`` of an HBEDB folder, one trial at a time.

    Parameters
    ----------
    db : HBEDBFolder
        The folder (:func:`quietstance.recordings.hbedb.open_hbedb`).
    rows : sequence of int
        Positions in ``db.trials`` (a chunk of them, or all).
    differentiator : Differentiator
        The derivative of every rate quantity.
    discard : float
        Seconds left out at each end of Masani's series (s).
    min_duration : float
        The shortest acceptable trial (s).
    com_estimator : {"lowpass", "integration"}
        The force-plate COM estimator.
    plausibility : Plausibility, optional
        The recordings' bounds.

    Returns
    -------
    DataFrame
        One row per trial: :data:`TRIAL_KEYS`, ``cop_speed_mean_cm_s``,
        ``cop_area95_cm2`` (the whole trial, as the database's authors compute them)
        and Masani's RMS measures (:func:`analyse_force_plate_trial`).

    Raises
    ------
    TypeError, ValueError
        If ``com_estimator`` is not of its documented type, shape or range (the error names the
        argument).

    Examples
    --------
    >>> import quietstance, pathlib
    >>> from quietstance.recordings.hbedb import open_hbedb
    >>> db = open_hbedb(pathlib.Path(quietstance.__file__).parents[2] / "data/hbedb_sample")
    >>> table = measure_trials(db, [0], differentiator=Differentiator(), discard=0.5,
    ...                        min_duration=10.0, com_estimator="lowpass")
    >>> table[["trial", "subject", "cop_speed_mean_cm_s"]].round(4).values.tolist()
    [['BDS00001', '1', 0.6202]]
    """
    com_estimator = choice("com_estimator", com_estimator, ("lowpass", "integration"))
    subjects = hbedb_subjects(db.trials, db.folder / "BDSinfo.txt").set_index("id")
    out = []
    for done, i in enumerate(rows, start=1):
        meta = db.trials.iloc[int(i)]
        sid = str(meta["Subject"])
        subject = subjects.loc[sid]
        trial = read_hbedb_trial(
            meta["path"], mass=subject["mass"], min_duration=min_duration, plausibility=plausibility
        )
        fs = trial.attrs["fs"]
        ap, ml = trial["cop_ap"].to_numpy() * 100, trial["cop_ml"].to_numpy() * 100  # cm
        out.append(
            {
                "trial": meta["Trial"],
                "subject": sid,
                "vision": meta["Vision"],
                "surface": meta["Surface"],
                "group": meta["group"],
                "cop_speed_mean_cm_s": mean_speed(ap, ml, fs),
                "cop_area95_cm2": ellipse_area(ap, ml),
                **analyse_force_plate_trial(
                    trial, subject, fs, differentiator, discard, com_estimator
                ),
            }
        )
        if done % 100 == 0:
            log.info("%d/%d trials measured", done, len(rows))
    return pd.DataFrame(out)


def subject_means(trials: pd.DataFrame, subjects: pd.DataFrame) -> pd.DataFrame:
    """Average each subject's trials (Masani et al.: a subject's value is its mean).

    Parameters
    ----------
    trials : DataFrame
        :func:`measure_trials`' rows.
    subjects : DataFrame
        :func:`quietstance.recordings.hbedb.hbedb_subjects` (id, sex, age, mass, height).

    Returns
    -------
    DataFrame
        One row per subject: ``id``, ``group``, ``sex``, ``age``, ``mass``, ``height``,
        ``n_trials`` and the mean of every measure.

    Raises
    ------
    TypeError, ValueError
        If ``trials`` or ``subjects`` is not a DataFrame with distinct column names (the error
        names the argument).

    Examples
    --------
    >>> trials = pd.DataFrame({"trial": ["a", "b"], "subject": ["1", "1"], "vision": "Open",
    ...                        "surface": "Firm", "group": "Young", "cop_disp_rms_mm": [2.0, 4.0]})
    >>> subjects = pd.DataFrame({"id": ["1"], "sex": "F", "age": 30.0, "mass": 60.0,
    ...                          "height": 1.7})
    >>> subject_means(trials, subjects)[["id", "n_trials", "cop_disp_rms_mm"]].values.tolist()
    [['1', 2, 3.0]]
    """
    trials, subjects = frame("trials", trials), frame("subjects", subjects)
    measures = [c for c in trials.columns if c not in TRIAL_KEYS]
    grouped = trials.groupby(["subject", "group"], sort=False)
    means = grouped[measures].mean().reset_index().rename(columns={"subject": "id"})
    means.insert(2, "n_trials", grouped.size().to_numpy())
    info = subjects[["id", "sex", "age", "mass", "height"]]
    return info.merge(means, on="id", validate="1:1")


def hbedb_tables(
    trials: pd.DataFrame, subjects: pd.DataFrame, groups: Sequence[str], min_group_size: int
) -> dict[str, pd.DataFrame]:
    """Compute Fig. 2's analogue on real data, and the Eq. (1)-(2) regressions.

    Parameters
    ----------
    trials : DataFrame
        :func:`measure_trials`' rows.
    subjects : DataFrame
        :func:`subject_means`.
    groups : sequence of str, length 2
        The groups compared (the database's AgeGroup: Young, Old).
    min_group_size : int
        Fewest subjects per group for a t-test (else "too few subjects").

    Returns
    -------
    dict of str to DataFrame
        ``ttests`` and ``correlations`` (pooled over subjects) of
        :func:`~quietstance.studies.masani2014.experiment.tables.fig2_tables`,
        ``trial_correlations`` (pooled over trials) and ``regressions`` (Eqs. 1-2,
        :func:`~quietstance.studies.masani2014.experiment.tables.fig3_tables`: empty
        with the low-pass COM, for which they are circular).

    Raises
    ------
    TypeError, ValueError
        If ``trials`` or ``subjects`` is not a DataFrame with distinct column names (the error
        names the argument).

    Examples
    --------
    >>> import numpy as np
    >>> rng = np.random.default_rng(0)
    >>> cols = ["cop_disp_rms_mm", "com_disp_rms_mm", "cop_vel_rms_mm_s", "com_vel_rms_mm_s",
    ...         "com_acc_f_rms_mm_s2", "dcom_acc_f_rms_mm_s3"]
    >>> subjects = pd.DataFrame({c: rng.uniform(1, 2, 6) for c in cols})
    >>> subjects["group"] = ["Young"] * 5 + ["Old"]
    >>> tables = hbedb_tables(subjects, subjects, ["Young", "Old"], 3)
    >>> tables["ttests"]["p_student"].iloc[0].split(" (")[0], len(tables["correlations"])
    ('too few subjects', 4)
    """
    trials, subjects = frame("trials", trials), frame("subjects", subjects)
    fig2 = fig2_tables(subjects, groups, min_group_size)
    pairs = [p for p in FIG2B_PAIRS if p[1] in trials.columns and p[2] in trials.columns]
    if len(trials) >= MIN_CORRELATION_N:
        per_trial = correlations(trials, pairs)
    else:
        per_trial = pd.DataFrame([{"pair": p[0], "r": "too few trials"} for p in pairs])
    return {**fig2, "trial_correlations": per_trial, "regressions": fig3_tables(subjects)}


def central_claim(
    subject_correlations: pd.DataFrame, trial_correlations: pd.DataFrame
) -> pd.DataFrame:
    """Tabulate Masani's central statement on real data: r(COP vel, COMacc) > r(COP vel, COM vel).

    Parameters
    ----------
    subject_correlations, trial_correlations : DataFrame
        The pooled correlations over subjects and over trials (:func:`hbedb_tables`).

    Returns
    -------
    DataFrame
        One row per level (``subjects``, ``trials``): n, both r and
        ``acc_beats_vel``.

    Raises
    ------
    TypeError, ValueError
        If ``subject_correlations`` or ``trial_correlations`` is not a DataFrame with distinct
        column names (the error names the argument).

    Examples
    --------
    >>> r = pd.DataFrame({"pair": ["COP vel - COM vel", "COP vel - COMaccf"],
    ...                   "n": [5, 5], "r": [0.7, 0.9]})
    >>> central_claim(r, r)["acc_beats_vel"].tolist()
    [True, True]
    """
    subject_correlations = frame("subject_correlations", subject_correlations)
    trial_correlations = frame("trial_correlations", trial_correlations)
    rows = []
    for level, table in (("subjects", subject_correlations), ("trials", trial_correlations)):
        r = table.set_index("pair")["r"]
        vel = pd.to_numeric(r.get("COP vel - COM vel"), errors="coerce")
        acc = pd.to_numeric(r.get("COP vel - COMaccf"), errors="coerce")
        n = table["n"].iloc[0] if "n" in table.columns else 0
        rows.append(
            {
                "level": level,
                "n": int(n),
                "r_copvel_comvel": float(vel),
                "r_copvel_comacc": float(acc),
                "acc_beats_vel": bool(acc > vel),
            }
        )
    return pd.DataFrame(rows)
