"""The identification study's tables: errors against the truth, bias, identifiability, groups.

Studies layer: imports :mod:`quietstance.stats`, :mod:`quietstance.models.body` and
pandas. The maximum-likelihood fits' summaries are in :mod:`.ml_tables`.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
import pandas as pd

from ..._checks import frame, integer, names
from ...models.body import STANDARD_GRAVITY, anthropometry
from ...stats import group_tests

__all__ = [
    "KEYS",
    "delay_free_bias",
    "error_summary",
    "group_comparison",
    "group_estimates",
    "identifiability_summary",
    "per_mgh",
]

SUMMED = ("k_eff", "b_eff", "k_plus_kp", "b_plus_kd")
"""The stiffness and damping sums that :func:`per_mgh` normalises."""

KEYS = ["design", "duration_s", "laser_sd_m", "cop_sd_m", "model", "estimator", "quantity"]
"""The columns that identify one cell of the error summary."""


def error_summary(estimates: pd.DataFrame) -> pd.DataFrame:
    """Summarise the per-subject errors of every cell, model, estimator and quantity.

    Parameters
    ----------
    estimates : DataFrame
        :func:`quietstance.studies.identification.synthetic.identify_subject`'s rows
        (of every subject), with ``error_pct``.

    Returns
    -------
    DataFrame
        One row per :data:`KEYS` combination: ``n_subjects`` (those with a non-zero
        true value), ``median_abs_error_pct``, ``median_error_pct`` (the bias's sign)
        and ``iqr_error_pct``.

    Raises
    ------
    TypeError, ValueError
        If ``estimates`` is not a DataFrame with distinct column names (the error names the
        argument).

    Examples
    --------
    >>> t = pd.DataFrame({"design": "white", "duration_s": 60.0, "laser_sd_m": 0.0,
    ...                   "cop_sd_m": 0.0, "model": 1, "estimator": "CR",
    ...                   "quantity": "k_eff", "error_pct": [-10.0, 5.0, 20.0]})
    >>> error_summary(t)["median_abs_error_pct"].item()
    10.0
    """
    estimates = frame("estimates", estimates)
    # a subject whose true value is 0 (a gain drawn at 0) has no relative error
    grouped = estimates.dropna(subset=["error_pct"]).groupby(KEYS, sort=True)["error_pct"]
    out = grouped.agg(
        n_subjects="size",
        median_abs_error_pct=lambda e: float(np.median(np.abs(e))),
        median_error_pct="median",
        iqr_error_pct=lambda e: float(np.subtract(*np.percentile(e, [75, 25]))),
    )
    return out.reset_index()


def delay_free_bias(summary: pd.DataFrame) -> pd.DataFrame:
    """Return model 1's bias without sensor noise: the delay and the NMS filter's own.

    Parameters
    ----------
    summary : DataFrame
        :func:`error_summary`'s table.

    Returns
    -------
    DataFrame
        Model 1's rows at zero laser and COP noise: ``design``, ``duration_s``,
        ``estimator``, ``quantity`` and the median signed and absolute errors (%) of
        K_eff and B_eff against K + Kp and B + Kd.

    Raises
    ------
    TypeError, ValueError
        If ``summary`` is not a DataFrame with distinct column names (the error names the
        argument).

    Examples
    --------
    >>> s = pd.DataFrame({"design": "white", "duration_s": 60.0, "laser_sd_m": [0.0, 1e-5],
    ...                   "cop_sd_m": 0.0, "model": 1, "estimator": "CR",
    ...                   "quantity": "k_eff", "n_subjects": 3, "median_abs_error_pct": 40.0,
    ...                   "median_error_pct": 40.0, "iqr_error_pct": 5.0})
    >>> len(delay_free_bias(s))
    1
    """
    summary = frame("summary", summary)
    rows = summary[
        (summary["model"] == 1) & (summary["laser_sd_m"] == 0) & (summary["cop_sd_m"] == 0)
    ]
    keep = ["design", "duration_s", "estimator", "quantity", "n_subjects"]
    return rows[[*keep, "median_error_pct", "median_abs_error_pct", "iqr_error_pct"]].reset_index(
        drop=True
    )


def identifiability_summary(table: pd.DataFrame) -> pd.DataFrame:
    """Summarise the Cramer-Rao relative SEs over subjects.

    Parameters
    ----------
    table : DataFrame
        :func:`quietstance.studies.identification.synthetic.identifiability`'s rows.

    Returns
    -------
    DataFrame
        One row per (record length, quantity): ``median_rel_se_pct``,
        ``share_distinguishable`` and ``median_record_needed_s``.

    Raises
    ------
    TypeError, ValueError
        If ``table`` is not a DataFrame with distinct column names (the error names the
        argument).

    Examples
    --------
    >>> t = pd.DataFrame({"record_s": 300.0, "quantity": "kd", "rel_se": [0.1, 0.2],
    ...                   "distinguishable": [True, False], "record_needed_s": [300, 1200]})
    >>> identifiability_summary(t)["share_distinguishable"].item()
    0.5
    """
    table = frame("table", table)
    grouped = table.groupby(["record_s", "quantity"], sort=True)
    out = grouped.agg(
        n_subjects=("rel_se", "size"),
        median_rel_se_pct=("rel_se", lambda v: 100.0 * float(np.median(v))),
        share_distinguishable=("distinguishable", "mean"),
        median_record_needed_s=("record_needed_s", "median"),
    )
    return out.reset_index()


def group_comparison(
    estimates: pd.DataFrame,
    levels: Sequence[str],
    *,
    min_group_size: int = 3,
) -> pd.DataFrame:
    """Test the group difference of each identified quantity beside that of the truth.

    Parameters
    ----------
    estimates : DataFrame
        Rows of one sensor-noise cell and trial length (with ``cohort``, ``design``,
        ``model``, ``estimator``, ``quantity``, ``id``, ``group``, ``estimate``,
        ``true``).
    levels : sequence of str, length 2
        The two groups (first minus second).
    min_group_size : int, default 3
        Fewer subjects in a group: no test (a note instead).

    Returns
    -------
    DataFrame
        One row per (cohort, design, model, estimator, quantity), with ``estimator``
        ``truth`` for the true values: each group's n and mean, the difference, and
        Student's and Welch's p (:func:`quietstance.stats.group_tests`), or ``note``.

    Raises
    ------
    TypeError, ValueError
        If ``estimates`` is not a DataFrame with distinct column names; or ``levels`` or
        ``min_group_size`` is not of its documented type, shape or range (the error names the
        argument).

    Examples
    --------
    >>> rng = np.random.default_rng(0)
    >>> t = pd.DataFrame({"cohort": "default", "design": "white", "model": 1,
    ...                   "estimator": "CR", "quantity": "k_eff",
    ...                   "group": ["young"] * 5 + ["elderly"] * 5, "id": range(10),
    ...                   "estimate": rng.normal(700, 50, 10), "true": rng.normal(700, 40, 10)})
    >>> sorted(group_comparison(t, ["young", "elderly"])["estimator"])
    ['CR', 'truth']
    """
    estimates = frame("estimates", estimates)
    levels = names("levels", levels)
    min_group_size = integer("min_group_size", min_group_size, minimum=1)
    a, b = levels
    keys = ["cohort", "design", "model", "estimator", "quantity"]
    truth = estimates.drop_duplicates(["cohort", "design", "model", "quantity", "id"]).assign(
        estimator="truth", estimate=lambda t: t["true"]
    )
    rows = []
    for key, g in pd.concat([estimates, truth], ignore_index=True).groupby(keys, sort=True):
        n_a, n_b = int((g["group"] == a).sum()), int((g["group"] == b).sum())
        base = dict(zip(keys, key, strict=True))
        if min(n_a, n_b) < min_group_size:
            rows.append(
                base
                | {
                    f"n_{a}": n_a,
                    f"n_{b}": n_b,
                    "note": f"too few subjects ({a} {n_a}, {b} {n_b}; a t-test needs "
                    f"at least {min_group_size})",
                }
            )
            continue
        test = group_tests(g, ["estimate"], "group", (a, b)).iloc[0].to_dict()
        test.pop("measure", None)
        rows.append(base | test | {"note": ""})
    return pd.DataFrame(rows)


def per_mgh(estimates: pd.DataFrame, cohort: pd.DataFrame) -> pd.DataFrame:
    """Return the stiffness and damping sums normalised by each subject's m g h.

    The estimate is divided by the analysis's m g h (the anthropometric regression of
    the subject's mass and height, :func:`quietstance.models.body.anthropometry`: what
    a study of real people knows), the true value by the true body's. Stiffness/mgh is
    dimensionless (1 = the least that stands), damping/mgh in s.

    Parameters
    ----------
    estimates : DataFrame
        :func:`quietstance.studies.identification.synthetic.identify_subject`'s rows.
    cohort : DataFrame
        The cohort table (``id``, ``mass``, ``height``, ``true_m``, ``true_h``).

    Returns
    -------
    DataFrame
        The rows of :data:`SUMMED`, quantity suffixed ``_per_mgh``, with ``estimate``,
        ``se`` and ``true`` normalised (``error_pct`` is recomputed).

    Raises
    ------
    TypeError, ValueError
        If ``estimates`` or ``cohort`` is not a DataFrame with distinct column names (the error
        names the argument).
    ValueError
        If a subject of the estimates is not in the cohort table.

    Examples
    --------
    >>> est = pd.DataFrame({"id": ["Y01"], "quantity": ["k_plus_kp"], "estimate": [700.0],
    ...                     "se": [7.0], "true": [690.0]})
    >>> body = pd.DataFrame({"id": ["Y01"], "mass": [70.0], "height": [1.75],
    ...                      "true_m": [68.0], "true_h": [0.91]})
    >>> round(float(per_mgh(est, body)["estimate"].iloc[0]), 3)  # 700 / (0.971 70 g 0.91)
    1.154
    """
    estimates, cohort = frame("estimates", estimates), frame("cohort", cohort)
    rows = estimates[estimates["quantity"].isin(SUMMED)].copy()
    bodies = cohort.drop_duplicates("id").set_index("id")
    missing = sorted(set(rows["id"]) - set(bodies.index))
    if missing:
        raise ValueError(f"subjects {missing[:5]} of the estimates are not in the cohort table")
    b = bodies.loc[rows["id"]]
    models = [
        anthropometry(float(m), float(h)) for m, h in zip(b["mass"], b["height"], strict=True)
    ]
    mgh = [body.m * STANDARD_GRAVITY * body.h for body in models]
    true_mgh = (b["true_m"] * STANDARD_GRAVITY * b["true_h"]).to_numpy()
    rows["estimate"] = rows["estimate"].to_numpy() / np.asarray(mgh)
    if "se" in rows:
        rows["se"] = rows["se"].to_numpy() / np.asarray(mgh)
    rows["true"] = rows["true"].to_numpy() / true_mgh
    rows["quantity"] = rows["quantity"] + "_per_mgh"
    if "error_pct" in rows:
        rows["error_pct"] = 100.0 * (rows["estimate"] / rows["true"] - 1.0)
    return rows.reset_index(drop=True)


def group_estimates(
    estimates: pd.DataFrame,
    cohorts: Mapping[str, pd.DataFrame],
    default_sensors: Mapping[str, float],
) -> pd.DataFrame:
    """Return the rows the group comparison tests: both cohorts, raw and over m g h.

    At the default sensor noise and the longest trials. The variant cohort is the
    default one with its changed subjects' rows (``cohort == "variant"``, identified
    only for them) in place of theirs; then each cohort's stiffness and damping sums
    over each subject's m g h (:func:`per_mgh`) are appended.

    Parameters
    ----------
    estimates : DataFrame
        The gathered rows of
        :func:`quietstance.studies.identification.synthetic.identify_subject`, with a
        ``cohort`` column ("default" or "variant").
    cohorts : mapping of str to DataFrame
        The "default" and "variant" cohort tables (for :func:`per_mgh`).
    default_sensors : mapping
        ``laser_d`` and ``cop_ap``: the sensor-noise cell compared (m).

    Returns
    -------
    DataFrame
        Input rows for :func:`group_comparison`.

    Raises
    ------
    TypeError, ValueError
        If ``estimates`` is not a DataFrame with distinct column names (the error names the
        argument).
    ValueError
        If no row is at the default sensor noise, or a subject is missing from its
        cohort table.

    Examples
    --------
    >>> row = dict(design="white", duration_s=300.0, laser_sd_m=0.0, cop_sd_m=0.0,
    ...            model=2, estimator="OLS", quantity="k_plus_kp", estimate=700.0,
    ...            se=7.0, true=690.0)
    >>> est = pd.DataFrame([row | {"cohort": "default", "id": i} for i in ("Y1", "Y2")]
    ...                    + [row | {"cohort": "variant", "id": "Y2", "estimate": 800.0}])
    >>> body = pd.DataFrame({"id": ["Y1", "Y2"], "mass": 70.0, "height": 1.75,
    ...                      "true_m": 68.0, "true_h": 0.91})
    >>> out = group_estimates(est, {"default": body, "variant": body},
    ...                       {"laser_d": 0.0, "cop_ap": 0.0})
    >>> out.groupby(["cohort", "quantity"])["estimate"].sum().round(3).tolist()
    [1400.0, 2.308, 1500.0, 2.473]
    """
    estimates = frame("estimates", estimates)
    cell = (
        (estimates["laser_sd_m"] == default_sensors["laser_d"])
        & (estimates["cop_sd_m"] == default_sensors["cop_ap"])
        & (estimates["duration_s"] == estimates["duration_s"].max())
    )
    here = estimates[cell]
    if here.empty:
        raise ValueError(
            f"no estimate at the default sensor noise {dict(default_sensors)} and the "
            "longest trials"
        )
    base = here[here["cohort"] == "default"]
    changed = here[here["cohort"] == "variant"]
    variant = pd.concat(
        [base[~base["id"].isin(changed["id"])].assign(cohort="variant"), changed],
        ignore_index=True,
    )
    return pd.concat(
        [base, variant]
        + [
            per_mgh(t[t["cohort"] == name], cohorts[name])
            for name, t in (("default", base), ("variant", variant))
        ],
        ignore_index=True,
    )
