"""The HBEDB's ML fits summarised: test-retest ICCs, eyes closed vs open, what is identifiable.

Studies layer: imports the tools (:mod:`quietstance.stats_icc`), SciPy, statsmodels and
pandas; reads :func:`~.realdata_ml.fit_hbedb_ml`'s table only.

- Test-retest: each subject's three trials of a condition are repeated measurements of
  one person in random order, not three raters: no trial index carries a systematic
  effect to model or remove. The agreement is therefore Shrout & Fleiss's ICC(1,1)
  (McGraw & Wong's ICC(1), one-way random effects, absolute agreement, one trial),
  with its exact F interval; the kind is a parameter (:data:`quietstance.stats_icc.
  ICC_KINDS`). A subject enters a quantity's ICC only if the quantity is identified in
  every one of its trials (an estimate flagged not identifiable is no measurement).
- Eyes closed vs open: per subject and surface the difference of the pooled fits'
  estimates, d = x_closed - x_open, with SE sqrt(se_o^2 + se_c^2) (independent trials)
  and a two-sided z-test; across subjects the paired t-test of the same differences
  (:func:`scipy.stats.ttest_rel`). Each family (the z-tests, and the paired tests, of
  one signal and reading) is Holm-corrected.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pandas as pd
from scipy import stats as sps
from statsmodels.stats.multitest import multipletests

from ..._checks import frame, names, real
from ...stats_icc import icc
from .realdata_ml import NORMALISED, READINGS, SIGNALS
from .realdata_ml_rows import SOURCES

__all__ = [
    "identifiability_note",
    "identifiability_summary",
    "retest_agreement",
    "vision_differences",
    "vision_paired_tests",
]

_FITS = [
    "subject",
    "vision",
    "surface",
    "signal",
    "reading",
    "fit",
    "trial",
    "quantity",
    "estimate",
    "se",
    "status",
    "normalised_estimate",
    "normalised_se",
]
_KEYS = ["signal", "reading", "quantity"]


def _value(table: pd.DataFrame) -> pd.Series:
    """Return the value compared across people: over m g h where the quantity has it."""
    norm = table["quantity"].isin(list(NORMALISED))
    return table["normalised_estimate"].where(norm, table["estimate"])


def _holm(p: pd.Series) -> pd.Series:
    out = pd.Series(np.nan, index=p.index)
    ok = p.notna()
    if ok.any():
        out[ok] = multipletests(p[ok].to_numpy(float), method="holm")[1]
    return out


def retest_agreement(
    table: pd.DataFrame, *, kind: str = "ICC(1,1)", alpha: float = 0.05
) -> pd.DataFrame:
    """ICC of each quantity over every subject's repeated trials, per condition and pooled.

    Parameters
    ----------
    table : DataFrame
        :func:`~.realdata_ml.fit_hbedb_ml`'s rows (its ``fit == "trial"`` rows are used).
    kind : str, default "ICC(1,1)"
        The ICC form (:func:`quietstance.stats_icc.icc`); the module doc says why ICC(1,1).
    alpha : float, default 0.05
        1 - the interval's level.

    Returns
    -------
    DataFrame
        One row per (signal, reading, quantity, condition): ``vision`` and ``surface``
        ("all" for the row whose targets are every subject x condition), ``value``
        ("normalised" over m g h, or "estimate"), ``kind``, ``mcgraw_wong``,
        ``n_targets``, ``n_trials`` (per target), ``n_left_out`` (targets with a trial
        not identified), ``icc``, ``ci_low``, ``ci_high``, ``f``, ``df1``, ``df2``, ``p``
        and ``status`` ("computed", or why not).

    Raises
    ------
    TypeError, ValueError
        If ``table`` is not a DataFrame with the fit columns, or ``kind`` or ``alpha``
        is bad (the error names the argument).

    Examples
    --------
    >>> rows = [dict(subject=s, vision="Open", surface="Firm", signal="torque",
    ...              reading="population", fit="trial", trial=f"T{s}{j}", quantity="k+kp",
    ...              estimate=e, se=1.0, status="identified", normalised_estimate=e / 500,
    ...              normalised_se=0.002)
    ...         for s, row in enumerate([[600, 620, 610], [800, 790, 805], [700, 720, 690]])
    ...         for j, e in enumerate(row)]
    >>> r = retest_agreement(pd.DataFrame(rows))
    >>> row = r[r["vision"] == "Open"].iloc[0]
    >>> int(row["n_targets"]), row["status"]
    (3, 'computed')
    >>> round(float(r["icc"].iloc[0]), 3)
    0.985
    """
    table = frame("table", table, _FITS)
    real("alpha", alpha, minimum=0, strict=True, maximum=1)
    trials = table[(table["fit"] == "trial") & ~table["status"].str.startswith("held")]
    trials = trials.assign(value=_value(trials))
    trials = trials.assign(
        condition=trials["vision"] + "/" + trials["surface"],
        rank=trials.groupby(["subject", "vision", "surface", *_KEYS])["trial"].rank(method="first"),
    )
    rows = []
    for keys, g in trials.groupby(_KEYS, sort=False):
        scopes = [((v, s), c) for (v, s), c in g.groupby(["vision", "surface"], sort=False)]
        scopes.append((("all", "all"), g))
        for (vision, surface), c in scopes:
            target = c["subject"].astype(str) + "/" + c["condition"]
            ok = (c["status"] == "identified").groupby(target).transform("all")
            c = c.assign(target=target)
            used = c[ok]
            base = dict(zip(_KEYS, keys, strict=True)) | {
                "vision": vision,
                "surface": surface,
                "value": "normalised" if keys[2] in NORMALISED else "estimate",
                "n_left_out": int(c.loc[~ok, "target"].nunique()),
            }
            n_targets = used["target"].nunique()
            sizes = used.groupby("target").size()
            if n_targets < 2 or sizes.nunique() != 1 or sizes.iloc[0] < 2:
                rows.append(
                    base
                    | {
                        "kind": kind,
                        "n_targets": int(n_targets),
                        "status": f"too few targets with every trial identified ({n_targets})",
                    }
                )
                continue
            r = icc(used, "target", "rank", "value", kind=kind, alpha=alpha)
            rows.append(
                base
                | {
                    "kind": r.kind,
                    "mcgraw_wong": r.mcgraw_wong,
                    "n_targets": r.n_targets,
                    "n_trials": r.n_raters,
                    "icc": r.icc,
                    "ci_low": r.ci_low,
                    "ci_high": r.ci_high,
                    "f": r.f,
                    "df1": r.df1,
                    "df2": r.df2,
                    "p": r.p,
                    "status": "computed",
                }
            )
    columns = [*_KEYS, "vision", "surface", "value", "n_left_out", "kind", "mcgraw_wong",
               "n_targets", "n_trials", "icc", "ci_low", "ci_high", "f", "df1", "df2", "p",
               "status"]  # fmt: skip
    return pd.DataFrame(rows).reindex(columns=columns)


def vision_differences(table: pd.DataFrame) -> pd.DataFrame:
    """Eyes closed minus eyes open, per subject, surface and quantity, with a z-test.

    Parameters
    ----------
    table : DataFrame
        :func:`~.realdata_ml.fit_hbedb_ml`'s rows (its pooled fits are used).

    Returns
    -------
    DataFrame
        One row per (signal, reading, quantity, surface, subject) whose quantity is
        identified with eyes open and closed: ``value`` ("normalised" or "estimate"),
        ``open``, ``closed``, ``difference`` (closed - open), ``se`` (the two fits'
        data SEs and, where the fits carry their inputs' effects, the difference of
        those: a person's inputs err alike in both conditions), ``z``, ``p``
        (two-sided) and ``p_holm`` (Holm over the z-tests of one signal and reading).

    Raises
    ------
    TypeError, ValueError
        If ``table`` is not a DataFrame with the fit columns.

    Examples
    --------
    >>> rows = [dict(subject="1", vision=v, surface="Firm", signal="torque",
    ...              reading="population", fit="pooled", trial="pooled", quantity="k+kp",
    ...              estimate=e, se=10.0, status="identified", normalised_estimate=e / 500,
    ...              normalised_se=0.02) for v, e in (("Open", 600.0), ("Closed", 650.0))]
    >>> d = vision_differences(pd.DataFrame(rows)).iloc[0]
    >>> round(float(d["difference"]), 3), round(float(d["z"]), 3)
    (0.1, 3.536)
    """
    table = frame("table", table, _FITS)
    pooled = table[(table["fit"] == "pooled") & (table["status"] == "identified")]
    norm = pooled["quantity"].isin(list(NORMALISED))
    # the inputs' effects (fits given uncertain inputs): one person's inputs err alike
    # with eyes open and closed, so their part of the difference's SE is the effects'
    # difference; without them each SE is taken whole
    shared = {"se_data", "mgh", *(f"input_{s}" for s in SOURCES)} <= set(pooled)
    if shared:
        data_se = pooled["se_data"].where(~norm, pooled["se_data"] / pooled["mgh"])
        effects = {
            f"e_{s}": pooled[f"normalised_input_{s}"].where(norm, pooled[f"input_{s}"]).fillna(0.0)
            for s in SOURCES
        }
        pooled = pooled.assign(value=_value(pooled), value_se=data_se, **effects)
    else:
        se = pooled["normalised_se"].where(norm, pooled["se"])
        pooled = pooled.assign(value=_value(pooled), value_se=se)
    parts = ["value", "value_se", *(f"e_{s}" for s in SOURCES if shared)]
    keys = [*_KEYS, "surface", "subject"]
    wide = pooled.pivot_table(index=keys, columns="vision", values=parts, aggfunc="first")
    if wide.empty or "Open" not in wide["value"] or "Closed" not in wide["value"]:
        return pd.DataFrame(
            columns=[*keys, "value", "open", "closed", "difference", "se", "z", "p", "p_holm"]
        )
    var = wide["value_se"]["Open"] ** 2 + wide["value_se"]["Closed"] ** 2
    for part in parts[2:]:
        var = var + (wide[part]["Closed"] - wide[part]["Open"]) ** 2
    out = pd.DataFrame(
        {"open": wide["value"]["Open"], "closed": wide["value"]["Closed"], "se": np.sqrt(var)}
    )
    out = out.dropna().reset_index()
    out["difference"] = out["closed"] - out["open"]
    out["z"] = out["difference"] / out["se"]
    out["p"] = 2.0 * sps.norm.sf(np.abs(out["z"]))
    out["value"] = np.where(out["quantity"].isin(list(NORMALISED)), "normalised", "estimate")
    out["p_holm"] = out.groupby(["signal", "reading"])["p"].transform(_holm)
    return out[[*keys, "value", "open", "closed", "difference", "se", "z", "p", "p_holm"]]


def vision_paired_tests(differences: pd.DataFrame) -> pd.DataFrame:
    """Across subjects, the paired t-test of eyes closed vs open, Holm-corrected.

    Parameters
    ----------
    differences : DataFrame
        :func:`vision_differences`'s rows.

    Returns
    -------
    DataFrame
        One row per (signal, reading, quantity, surface): ``n_subjects``,
        ``mean_difference``, ``sd_difference``, ``t``, ``p`` (two-sided,
        :func:`scipy.stats.ttest_rel`), ``p_holm`` (over the tests of one signal and
        reading) and ``status`` ("computed", or "too few subjects (n)" below 3).

    Raises
    ------
    TypeError, ValueError
        If ``differences`` is not a DataFrame with its columns.

    Examples
    --------
    >>> d = pd.DataFrame(dict(signal="torque", reading="population", quantity="k+kp",
    ...                       surface="Firm", subject=list("123"), open=[1.0, 1.2, 1.1],
    ...                       closed=[1.1, 1.4, 1.2]))
    >>> round(vision_paired_tests(d)["t"].item(), 3)
    4.0
    """
    d = frame("differences", differences, [*_KEYS, "surface", "subject", "open", "closed"])
    rows = []
    for keys, g in d.groupby([*_KEYS, "surface"], sort=False):
        base = dict(zip([*_KEYS, "surface"], keys, strict=True)) | {"n_subjects": len(g)}
        diff = g["closed"] - g["open"]
        if len(g) < 3:
            rows.append(base | {"status": f"too few subjects ({len(g)})"})
            continue
        res = sps.ttest_rel(g["closed"], g["open"])
        rows.append(
            base
            | {
                "mean_difference": float(diff.mean()),
                "sd_difference": float(diff.std(ddof=1)),
                "t": float(res.statistic),
                "p": float(res.pvalue),
                "status": "computed",
            }
        )
    columns = [*_KEYS, "surface", "n_subjects", "mean_difference", "sd_difference", "t", "p",
               "status"]  # fmt: skip
    out = pd.DataFrame(rows).reindex(columns=columns)
    out["p_holm"] = out.groupby(["signal", "reading"])["p"].transform(_holm)
    return out


def identifiability_summary(table: pd.DataFrame) -> pd.DataFrame:
    """Count, per signal, reading, fit kind and quantity, the fits that identify it.

    Parameters
    ----------
    table : DataFrame
        :func:`~.realdata_ml.fit_hbedb_ml`'s rows.

    Returns
    -------
    DataFrame
        One row per (signal, reading, fit, quantity) estimated somewhere: ``n_fits``,
        ``n_identified``, ``n_not_identifiable``, ``n_at_bound``, ``n_held_at_zero``,
        ``n_failed`` (a singular information or another error: no estimate) and
        ``median_relative_se`` (over the fits that have one).

    Raises
    ------
    TypeError, ValueError
        If ``table`` is not a DataFrame with the fit columns.

    Examples
    --------
    >>> t = pd.DataFrame(dict(subject="1", vision="Open", surface="Firm", signal="lean",
    ...                       reading="free", fit="pooled", trial="pooled", quantity="tau",
    ...                       estimate=np.nan, se=0.5, status="not identifiable",
    ...                       normalised_estimate=np.nan, normalised_se=np.nan,
    ...                       relative_se=[6.0]))
    >>> identifiability_summary(t)[["n_fits", "n_identified"]].iloc[0].tolist()
    [1, 0]
    """
    table = frame("table", table, [*_FITS, "relative_se"])
    est = table[table["status"] != "held"]
    keys = ["signal", "reading", "fit", "quantity"]
    s = est["status"]
    counted = est.assign(
        identified=s == "identified",
        not_identifiable=s == "not identifiable",
        at_bound=s == "at bound",
        held_at_zero=s == "held at zero (fit)",
        failed=s.isin(["fit failed", "singular information"]),
    )
    out = counted.groupby(keys, sort=False).agg(
        n_fits=("status", "size"),
        n_identified=("identified", "sum"),
        n_not_identifiable=("not_identifiable", "sum"),
        n_at_bound=("at_bound", "sum"),
        n_held_at_zero=("held_at_zero", "sum"),
        n_failed=("failed", "sum"),
        median_relative_se=("relative_se", "median"),
    )
    return out.reset_index()


def identifiability_note(
    summary: pd.DataFrame, *, quantities: Sequence[str] | None = None, max_relative_se: float = 0.3
) -> str:
    """Say in Markdown what a force plate alone identifies, from the pooled fits' bound.

    Parameters
    ----------
    summary : DataFrame
        :func:`identifiability_summary`'s rows.
    quantities : sequence of str, optional
        The quantities listed, in order (every one in the summary if None).
    max_relative_se : float, default 0.3
        The threshold the fits used (quoted).

    Returns
    -------
    str
        A heading, a sentence, and one table per signal and reading: how many pooled
        fits (subject x condition) identify each quantity.

    Raises
    ------
    TypeError, ValueError
        If ``summary`` is not a DataFrame with its columns.

    Examples
    --------
    >>> s = pd.DataFrame(dict(signal="torque", reading="population", fit="pooled",
    ...                       quantity=["k+kp", "b+kd"], n_fits=20, n_identified=[20, 0],
    ...                       n_not_identifiable=[0, 20], n_at_bound=0, n_held_at_zero=0,
    ...                       n_failed=0, median_relative_se=[0.1, 2.0]))
    >>> "| k+kp | 20 of 20 |" in identifiability_note(s)
    True
    """
    s = frame(
        "summary",
        summary,
        ["signal", "reading", "fit", "quantity", "n_fits", "n_identified", "median_relative_se"],
    )
    max_relative_se = real("max_relative_se", max_relative_se, minimum=0, strict=True)
    quantities = names("quantities", quantities, optional=True)
    s = s[s["fit"] == "pooled"]
    lines = [
        "# What a force plate alone identifies (HBEDB, ML)",
        "",
        "Per subject and condition, the condition's trials pooled. A quantity is identified "
        f"where its relative SE (the Whittle information at the estimate, widened by the "
        f"uncertainty of the inputs the fit is given where identification.realdata_ml.inputs "
        f"is uncertain: the population's 1/wn, the anthropometric body) is at most "
        f"{max_relative_se:g}; elsewhere the tables give no estimate. Both readings come "
        "from one plate: the torque is m g COP, and the lean is the force-plate COM estimate "
        "over h, the COP filtered through the body's own model (for the low-pass estimate, "
        "T / (m g h + I w^2)), so they carry one spectrum and differ only in where the "
        "model puts the white sensor noise. No second sensor separates what that spectrum "
        "cannot.",
    ]
    order = {n: i for i, n in enumerate((*SIGNALS, *READINGS))}
    groups = sorted(
        s.groupby(["signal", "reading"], sort=False),
        key=lambda kv: (order.get(kv[0][0], 99), order.get(kv[0][1], 99)),
    )
    for (signal, reading), g in groups:
        g = g.set_index("quantity")
        order_q = [q for q in (quantities or g.index) if q in g.index]
        share = {q: g.loc[q, "n_identified"] / g.loc[q, "n_fits"] for q in order_q}
        every = [q for q in order_q if share[q] == 1]
        most = [q for q in order_q if 0.5 <= share[q] < 1]
        few = [q for q in order_q if 0 < share[q] < 0.5]
        none = [q for q in order_q if share[q] == 0]
        lines += [
            "",
            f"## {signal}, {reading} reading",
            "",
            f"Identified in every fit: {', '.join(every) or 'none'}; in at least half: "
            f"{', '.join(most) or 'none'}; in fewer: {', '.join(few) or 'none'}; in none: "
            f"{', '.join(none) or 'none'}.",
            "",
            "| quantity | identified | median relative SE |",
            "|---|---|---|",
        ]
        for q in order_q:
            r = g.loc[q]
            lines.append(
                f"| {q} | {int(r['n_identified'])} of {int(r['n_fits'])} | "
                f"{r['median_relative_se']:.3g} |"
            )
    return "\n".join(lines) + "\n"
