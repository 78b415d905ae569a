"""The identification study's figures.

Studies layer: imports :mod:`quietstance.plotting` (Matplotlib) and pandas; every
function draws from the study's tidy tables only and returns a ``Figure``.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import matplotlib
import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from ...plotting import p_text, plt

__all__ = ["PANELS", "plot_groups", "plot_heatmaps", "plot_realdata", "plot_scatter"]

PANELS = [
    (1, "k_eff", "model 1: K_eff vs K + Kp"),
    (1, "b_eff", "model 1: B_eff vs B + Kd"),
    (2, "k_plus_kp", "model 2: K + Kp"),
    (2, "b_plus_kd", "model 2: B + Kd"),
    (2, "ki", "model 2: Ki"),
    (2, "kd", "model 2: Kd"),
]
"""The quantities the figures show: (model, quantity, title)."""

_STYLE = {"OLS": ("o", "#1f77b4"), "CR": ("^", "#d62728")}


def _designs(table: pd.DataFrame) -> list[str]:
    """Return the table's process-noise designs, the white-noise best case first."""
    present = list(dict.fromkeys(table["design"]))
    return sorted(present, key=lambda d: (d != "white", present.index(d)))


def plot_heatmaps(summary: pd.DataFrame, duration: float) -> Figure:
    """Draw Lee-style maps of the median |error| over the sensor-noise grid, OLS vs CR.

    Parameters
    ----------
    summary : DataFrame
        :func:`quietstance.studies.identification.tables.error_summary`'s table.
    duration : float
        The trial length shown (s).

    Returns
    -------
    matplotlib.figure.Figure
        One row per quantity of :data:`PANELS`, one column per (design, estimator);
        each cell the median over subjects of |error| (%), annotated, on a common
        logarithmic colour scale.

    Examples
    --------
    >>> rows = [dict(design=d, duration_s=60.0, laser_sd_m=l, cop_sd_m=c, model=m,
    ...              estimator=e, quantity=q, median_abs_error_pct=10.0)
    ...         for d in ("white", "cohort") for l in (0.0, 1e-5) for c in (0.0, 5e-5)
    ...         for m, q, _ in PANELS for e in ("OLS", "CR")]
    >>> len(plot_heatmaps(pd.DataFrame(rows), 60.0).axes) >= 24
    True
    """
    table = summary[summary["duration_s"] == duration]
    designs = _designs(table)
    columns = [(d, e) for d in designs for e in ("OLS", "CR")]
    lasers = np.sort(table["laser_sd_m"].unique())
    cops = np.sort(table["cop_sd_m"].unique())
    values = table["median_abs_error_pct"].to_numpy(float)
    positive = values[values > 0]
    norm = matplotlib.colors.LogNorm(
        max(positive.min(), 0.1) if positive.size else 0.1, max(values.max(), 1.0)
    )
    fig, axes = plt.subplots(
        len(PANELS),
        len(columns),
        figsize=(3.0 * len(columns), 2.4 * len(PANELS)),
        squeeze=False,
    )
    mesh = None
    for r, (model, quantity, title) in enumerate(PANELS):
        for c, (design, estimator) in enumerate(columns):
            ax = axes[r, c]
            sub = table[
                (table["design"] == design)
                & (table["estimator"] == estimator)
                & (table["model"] == model)
                & (table["quantity"] == quantity)
            ]
            grid = np.full((cops.size, lasers.size), np.nan)
            for _, row in sub.iterrows():
                i = int(np.searchsorted(cops, row["cop_sd_m"]))
                j = int(np.searchsorted(lasers, row["laser_sd_m"]))
                grid[i, j] = row["median_abs_error_pct"]
            mesh = ax.imshow(
                np.clip(grid, norm.vmin, None),
                origin="lower",
                cmap="magma_r",
                norm=norm,
                aspect="auto",
            )
            for i in range(cops.size):
                for j in range(lasers.size):
                    if np.isfinite(grid[i, j]):
                        ax.text(
                            j,
                            i,
                            f"{grid[i, j]:.3g}",
                            ha="center",
                            va="center",
                            fontsize=7,
                            color="white"
                            if grid[i, j] > np.sqrt(norm.vmax * norm.vmin) * 3
                            else "black",
                        )
            ax.set_xticks(range(lasers.size), [f"{1e6 * v:g}" for v in lasers], fontsize=7)
            ax.set_yticks(range(cops.size), [f"{1e6 * v:g}" for v in cops], fontsize=7)
            if r == 0:
                ax.set_title(f"{design} noise, {estimator}", fontsize=9)
            if c == 0:
                ax.set_ylabel(f"{title}\nCOP noise SD (µm)", fontsize=8)
            if r == len(PANELS) - 1:
                ax.set_xlabel("laser noise SD (µm)", fontsize=8)
    fig.subplots_adjust(top=0.93, bottom=0.05, left=0.08, right=0.86, hspace=0.35)
    if mesh is not None:
        fig.colorbar(mesh, ax=axes, shrink=0.5, label="median |error| over subjects (%)")
    fig.suptitle(
        f"Identification error over the sensor-noise grid ({duration:g}-s trials): "
        "OLS vs the correlation estimator",
        fontsize=11,
    )
    return fig


def plot_scatter(estimates: pd.DataFrame) -> Figure:
    """Draw each subject's identified value against its true value.

    Parameters
    ----------
    estimates : DataFrame
        One sensor-noise cell and trial length of
        :func:`quietstance.studies.identification.synthetic.identify_subject`'s rows.

    Returns
    -------
    matplotlib.figure.Figure
        One row per design, one column per quantity of :data:`PANELS`; OLS (circles)
        and CR (triangles), the identity line dashed.

    Examples
    --------
    >>> rows = [dict(design="white", model=m, estimator=e, quantity=q, true=1.0,
    ...              estimate=1.1) for m, q, _ in PANELS for e in ("OLS", "CR")]
    >>> len(plot_scatter(pd.DataFrame(rows)).axes)
    6
    """
    designs = _designs(estimates)
    fig, axes = plt.subplots(
        len(designs),
        len(PANELS),
        figsize=(2.8 * len(PANELS), 2.9 * len(designs)),
        squeeze=False,
    )
    for r, design in enumerate(designs):
        for c, (model, quantity, title) in enumerate(PANELS):
            ax = axes[r, c]
            sub = estimates[
                (estimates["design"] == design)
                & (estimates["model"] == model)
                & (estimates["quantity"] == quantity)
            ]
            for estimator, (marker, color) in _STYLE.items():
                e = sub[sub["estimator"] == estimator]
                ax.plot(
                    e["true"],
                    e["estimate"],
                    marker,
                    ms=4,
                    color=color,
                    alpha=0.8,
                    mfc="none",
                    label=estimator,
                )
            if len(sub):
                lo, hi = sub["true"].min(), sub["true"].max()
                pad = 0.1 * (hi - lo) + 1e-9
                ax.plot([lo - pad, hi + pad], [lo - pad, hi + pad], "k--", lw=0.8)
            ax.set_title(f"{title}\n({design} noise)", fontsize=8)
            ax.tick_params(labelsize=7)
            if r == len(designs) - 1:
                ax.set_xlabel("true", fontsize=8)
            if c == 0:
                ax.set_ylabel("identified", fontsize=8)
    axes[0, 0].legend(fontsize=7, frameon=False)
    fig.tight_layout()
    return fig


def plot_groups(groups: pd.DataFrame, levels: Sequence[str]) -> Figure:
    """Draw the group difference each model finds beside the true one.

    Parameters
    ----------
    groups : DataFrame
        :func:`quietstance.studies.identification.tables.group_comparison`'s table.
    levels : sequence of str, length 2
        The two groups (the difference is the second's mean minus the first's).

    Returns
    -------
    matplotlib.figure.Figure
        One row per (cohort, design), columns stiffness and damping, and both over
        each subject's m g h: the difference of means for the truth and each (model,
        estimator), with Student's p.

    Examples
    --------
    >>> g = pd.DataFrame([dict(cohort="default", design="white", model=m, estimator=e,
    ...                        quantity=q, mean_young=1.0, mean_elderly=1.2, p_student=0.3,
    ...                        note="")
    ...                   for m, q in [(1, "k_eff"), (1, "b_eff"), (2, "k_plus_kp"),
    ...                                (2, "b_plus_kd")] for e in ("OLS", "CR", "truth")])
    >>> len(plot_groups(g, ["young", "elderly"]).axes)  # the over-m g h panels empty here
    4
    """
    a, b = levels
    combos = list(dict.fromkeys(zip(groups["cohort"], groups["design"], strict=True)))
    kinds = [
        ("stiffness", "N m/rad", {1: "k_eff", 2: "k_plus_kp"}),
        ("damping", "N m s/rad", {1: "b_eff", 2: "b_plus_kd"}),
        ("stiffness / m g h", "dimensionless", {1: "k_eff_per_mgh", 2: "k_plus_kp_per_mgh"}),
        ("damping / m g h", "s", {1: "b_eff_per_mgh", 2: "b_plus_kd_per_mgh"}),
    ]
    fig, axes = plt.subplots(
        len(combos), len(kinds), figsize=(19, 2.8 * len(combos)), squeeze=False
    )
    bars = [("truth", 2), ("OLS", 1), ("CR", 1), ("OLS", 2), ("CR", 2)]  # one true sum
    for r, (cohort, design) in enumerate(combos):
        g = groups[(groups["cohort"] == cohort) & (groups["design"] == design)]
        for c, (kind, unit, quantity) in enumerate(kinds):
            ax = axes[r, c]
            labels, diffs, ps = [], [], []
            for estimator, model in bars:
                row = g[
                    (g["estimator"] == estimator)
                    & (g["model"] == model)
                    & (g["quantity"] == quantity[model])
                ]
                if row.empty or f"mean_{b}" not in row or pd.isna(row[f"mean_{b}"].iloc[0]):
                    continue
                row = row.iloc[0]
                labels.append(
                    f"{estimator}\nmodel {model}" if estimator != "truth" else "true\nvalue"
                )
                diffs.append(row[f"mean_{b}"] - row[f"mean_{a}"])
                ps.append(row["p_student"])
            x = np.arange(len(diffs))
            colors = ["0.4" if lab.startswith("true") else "#1f77b4" for lab in labels]
            ax.bar(x, diffs, color=colors)
            for xi, d, p in zip(x, diffs, ps, strict=True):
                ax.annotate(
                    p_text(p), (xi, d), ha="center", va="bottom" if d >= 0 else "top", fontsize=7
                )
            ax.axhline(0, color="k", lw=0.6)
            ax.set_xticks(x, labels, fontsize=7)
            ax.set_ylabel(f"{b} - {a} ({unit})", fontsize=8)
            ax.set_title(f"{kind}: {cohort} cohort, {design} noise", fontsize=9, loc="left")
    fig.tight_layout()
    return fig


def plot_realdata(table: pd.DataFrame, references: Sequence[Mapping[str, object]]) -> Figure:
    """Draw each HBEDB subject's identified stiffness and damping over m g h.

    Parameters
    ----------
    table : DataFrame
        :func:`quietstance.studies.identification.realdata.identify_hbedb`'s rows.
    references : sequence of mapping
        Published values: ``kind`` ("stiffness" or "damping"), ``value`` (over m g h:
        dimensionless, or s) and ``source`` (the citation, as the legend).

    Returns
    -------
    matplotlib.figure.Figure
        Two panels, stiffness and damping, one column of markers per subject and
        (model, estimator), the published values as horizontal lines.

    Examples
    --------
    >>> t = pd.DataFrame([dict(subject=s, group="Young", model=m, estimator=e, quantity=q,
    ...                        normalised=1.0)
    ...                   for s in "12" for m, q in [(1, "k_eff"), (1, "b_eff"),
    ...                                              (2, "k_plus_kp"), (2, "b_plus_kd")]
    ...                   for e in ("OLS", "CR")])
    >>> refs = [{"kind": "stiffness", "value": 1.0, "source": "stability"}]
    >>> len(plot_realdata(t, refs).axes)
    2
    """
    subjects = sorted(table["subject"].unique(), key=lambda s: (len(s), s))
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    kinds = [
        ("stiffness", {1: "k_eff", 2: "k_plus_kp"}, "K / (m g h)"),
        ("damping", {1: "b_eff", 2: "b_plus_kd"}, "B / (m g h) (s)"),
    ]
    offsets = {(1, "OLS"): -0.24, (1, "CR"): -0.08, (2, "OLS"): 0.08, (2, "CR"): 0.24}
    for ax, (kind, quantity, label) in zip(axes, kinds, strict=True):
        for (model, estimator), dx in offsets.items():
            marker, color = _STYLE[estimator]
            sub = table[
                (table["model"] == model)
                & (table["estimator"] == estimator)
                & (table["quantity"] == quantity[model])
            ].set_index("subject")
            x = [i + dx for i, s in enumerate(subjects) if s in sub.index]
            y = [sub.loc[s, "normalised"] for s in subjects if s in sub.index]
            ax.plot(
                x,
                y,
                marker,
                color=color,
                mfc="white" if model == 1 else color,
                ms=6,
                label=f"model {model}, {estimator}",
            )
        for ref in references:
            if ref["kind"] == kind:
                ax.axhline(float(ref["value"]), ls=":", lw=1, color="0.3")
                ax.annotate(  # at the right edge (a data x there would be clipped),
                    str(ref["source"]),  # under the line: the estimates sit at or above m g h
                    (0.99, float(ref["value"])),
                    xycoords=("axes fraction", "data"),
                    ha="right",
                    va="top",
                    fontsize=6,
                    color="0.3",
                    bbox={"fc": "white", "ec": "none", "alpha": 0.8, "pad": 0.5},
                )
        groups = table.drop_duplicates("subject").set_index("subject")["group"]
        ax.set_xticks(range(len(subjects)), [f"{s}\n{groups[s]}" for s in subjects], fontsize=7)
        ax.set_ylabel(label)
        ax.set_title(f"{kind}, per subject (no truth exists here)", fontsize=9, loc="left")
        ax.grid(alpha=0.25, lw=0.5)
    axes[0].legend(fontsize=7, frameon=False)
    fig.tight_layout()
    return fig
