"""The maximum-likelihood fits' figures: errors beside the regressions, coverage, spread.

Studies layer: imports :mod:`quietstance.plotting` (Matplotlib) and pandas; every
function draws from :func:`.ml_tables.ml_summary`'s table only and returns a ``Figure``.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from ...plotting import plt
from .plots import _STYLE, _designs

__all__ = ["ML_LABELS", "plot_coverage", "plot_ml_errors"]

ML_LABELS = {
    "k": "K",
    "b": "B",
    "kp": "Kp",
    "ki": "Ki",
    "kd": "Kd",
    "k_plus_kp": "K+Kp",
    "b_plus_kd": "B+Kd",
    "tau": "τ",
    "inv_omega_n": "1/ωn",
    "sd_n1": "σ n1",
    "sd_n2": "σ n2",
    "sd_n3": "σ n3",
    "sd_sensor": "σ sensor",
}
"""The axis labels of the maximum-likelihood summaries' quantities."""

_ML_BARS = [
    ("ML", "ml_median_abs_error_pct", "#2ca02c"),
    ("OLS", "ols_median_abs_error_pct", _STYLE["OLS"][1]),
    ("IV", "iv_median_abs_error_pct", _STYLE["CR"][1]),
]
_FLOOR = 0.01  # % : the log axis' floor (a smaller median error is drawn at it)


def _fit_title(row: pd.Series) -> str:
    """Return a fit's panel title: its name and what it holds."""
    return (
        f"{row['fit']}: {int(row['n_trials'])} x {row['duration_s']:g} s, "
        f"tau, 1/wn {row['hold']}, {row['body']} body"
    )


def plot_ml_errors(summary: pd.DataFrame) -> Figure:
    """Draw ML's median |error| per quantity beside OLS's and IV's, per design and fit.

    Parameters
    ----------
    summary : DataFrame
        :func:`quietstance.studies.identification.ml_tables.ml_summary`'s table.

    Returns
    -------
    matplotlib.figure.Figure
        One row per (design, fit); per quantity the median over subjects of |error|
        (%) of ML and of model 2's OLS and IV (where they estimate it), on a
        logarithmic axis. A quantity the bound says is not identifiable has its ML
        bar hatched and pale, marked "n.i.".

    Examples
    --------
    >>> s = pd.DataFrame({"design": "white", "fit": "5x300", "n_trials": 5,
    ...                   "duration_s": 300.0, "hold": "truth", "body": "true",
    ...                   "quantity": ["k_plus_kp", "b"],
    ...                   "ml_median_abs_error_pct": [1.0, 300.0],
    ...                   "ols_median_abs_error_pct": [2.0, 400.0],
    ...                   "iv_median_abs_error_pct": [3.0, float("nan")],
    ...                   "identifiable": [True, False]})
    >>> len(plot_ml_errors(s).axes)
    1
    """
    panels = list(dict.fromkeys(zip(summary["design"], summary["fit"], strict=True)))
    panels.sort(key=lambda p: summary["design"].tolist().index(p[0]))
    fig, axes = plt.subplots(
        len(panels), 1, figsize=(10, 2.6 * len(panels)), squeeze=False, sharey=True
    )
    width = 0.27
    for ax, (design, fit) in zip(axes[:, 0], panels, strict=True):
        rows = summary[(summary["design"] == design) & (summary["fit"] == fit)]
        x = np.arange(len(rows))
        for j, (label, column, color) in enumerate(_ML_BARS):
            v = rows[column].to_numpy(float)
            shown = np.where(np.isfinite(v), np.maximum(v, _FLOOR), np.nan)
            ok = rows["identifiable"].astype(bool).to_numpy()
            dx = x + (j - 1) * width
            if label == "ML":
                ax.bar(dx[ok], shown[ok], width, color=color, label=label)
                ax.bar(
                    dx[~ok],
                    shown[~ok],
                    width,
                    color=color,
                    alpha=0.3,
                    hatch="///",
                    label="ML, not identifiable (bound > threshold)",
                )
                for xi, yi in zip(dx[~ok], shown[~ok], strict=True):
                    if np.isfinite(yi):
                        ax.annotate("n.i.", (xi, yi), ha="center", va="bottom", fontsize=6)
            else:
                ax.bar(dx, shown, width, color=color, label=f"{label} (model 2)")
        ax.set_yscale("log")
        ax.set_xticks(x, [ML_LABELS.get(q, q) for q in rows["quantity"]], fontsize=8)
        ax.set_ylabel("median |error| (%)", fontsize=8)
        ax.set_title(f"{design} noise: {_fit_title(rows.iloc[0])}", fontsize=9, loc="left")
        ax.grid(axis="y", alpha=0.25, lw=0.5)
    _figure_legend(fig, axes, ncol=4)
    return fig


def _figure_legend(fig: Figure, axes: np.ndarray, ncol: int) -> None:
    """Put every panel's labelled artists, once each, in one legend above the panels."""
    labelled: dict[str, object] = {}
    for ax in axes.ravel():
        for handle, label in zip(*ax.get_legend_handles_labels(), strict=True):
            labelled.setdefault(label, handle)
    rows = -(-len(labelled) // ncol)
    top = 1.0 - 0.25 * rows / fig.get_figheight()
    fig.tight_layout(rect=(0.0, 0.0, 1.0, top))
    fig.legend(
        labelled.values(), labelled.keys(), loc="upper center", ncol=ncol, fontsize=7, frameon=False
    )


def plot_coverage(
    summary: pd.DataFrame, *, max_spread_to_crlb: float, coverage: Sequence[float]
) -> Figure:
    """Draw the coverage of ML's 95 % intervals and its error spread over the bound.

    Parameters
    ----------
    summary : DataFrame
        :func:`quietstance.studies.identification.ml_tables.ml_summary`'s table.
    max_spread_to_crlb : float
        The target's largest spread-to-bound ratio (a dashed line).
    coverage : sequence of 2 float
        The target's coverage range (shaded).

    Returns
    -------
    matplotlib.figure.Figure
        Two rows (the coverage with its exact binomial 95 % interval, the 0.95 line
        and the target's range; the ratio SD(error) / RMS(bound), log scale, with 1
        and the target) and one column per design; per quantity one marker per fit,
        filled where the bound says the quantity is identifiable, hollow where not.

    Examples
    --------
    >>> s = pd.DataFrame({"design": "cohort", "fit": ["a", "b"], "quantity": "k_plus_kp",
    ...                   "coverage": [0.94, 0.8], "coverage_low": [0.83, 0.66],
    ...                   "coverage_high": [0.99, 0.9], "spread_to_crlb": [1.1, 2.0],
    ...                   "identifiable": [True, False]})
    >>> len(plot_coverage(s, max_spread_to_crlb=1.5, coverage=[0.9, 0.98]).axes)
    2
    """
    designs = _designs(summary)
    fits = list(dict.fromkeys(summary["fit"]))
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    markers = "osD^vP*X"
    fig, axes = plt.subplots(
        2, len(designs), figsize=(6.5 * len(designs), 6.5), squeeze=False, sharey="row"
    )
    for c, design in enumerate(designs):
        rows = summary[summary["design"] == design]
        quantities = [q for q in ML_LABELS if q in set(rows["quantity"])]
        quantities += [q for q in dict.fromkeys(rows["quantity"]) if q not in quantities]
        top, bottom = axes[0, c], axes[1, c]
        step = 0.8 / max(len(fits), 1)
        for j, fit in enumerate(fits):
            f = rows[rows["fit"] == fit].set_index("quantity")
            here = [q for q in quantities if q in f.index]
            if not here:
                continue
            f = f.loc[here]
            x = np.array([quantities.index(q) for q in here]) + (j - (len(fits) - 1) / 2) * step
            ok = f["identifiable"].astype(bool).to_numpy()
            color, marker = colors[j % len(colors)], markers[j % len(markers)]
            y = f["coverage"].to_numpy(float)
            err = np.abs(np.vstack([y - f["coverage_low"], f["coverage_high"] - y]))
            top.errorbar(x, y, yerr=err, fmt="none", ecolor=color, lw=0.8, alpha=0.7)
            ratio = f["spread_to_crlb"].to_numpy(float)
            for ax, v in ((top, y), (bottom, ratio)):
                ax.plot(x[ok], v[ok], marker, color=color, ms=5, ls="none", label=f"fit {fit}")
                ax.plot(
                    x[~ok],
                    v[~ok],
                    marker,
                    color=color,
                    mfc="white",
                    ms=5,
                    ls="none",
                    label=f"fit {fit}" if not ok.any() else None,
                )
        low, high = (float(v) for v in coverage)
        top.axhspan(low, high, color="0.85", zorder=0, label=f"coverage target {low:g}-{high:g}")
        top.axhline(0.95, color="k", lw=0.8, ls="--", label="nominal 0.95; ratio 1")
        # the axis from a little below the lowest interval (at most 0.7) to 1: the target
        # band readable, every point shown
        lowest = np.nanmin(summary["coverage_low"].to_numpy(float), initial=1.0)
        top.set_ylim(min(0.7, np.floor((lowest - 0.02) * 20) / 20), 1.02)
        top.set_title(f"{design} noise: coverage of ML's 95 % intervals", fontsize=9, loc="left")
        bottom.set_yscale("log")
        bottom.axhline(1.0, color="k", lw=0.8, ls="--")
        bottom.axhline(
            float(max_spread_to_crlb),
            color="#d62728",
            lw=0.8,
            ls=":",
            label=f"ratio target {max_spread_to_crlb:g}",
        )
        bottom.set_title(
            f"{design} noise: SD(estimate - true) / RMS(Cramer-Rao SE)", fontsize=9, loc="left"
        )
        for ax in (top, bottom):
            ax.set_xticks(
                range(len(quantities)), [ML_LABELS.get(q, q) for q in quantities], fontsize=8
            )
            ax.grid(axis="y", alpha=0.25, lw=0.5)
    axes[0, 0].set_ylabel("coverage (fraction of subjects)", fontsize=8)
    axes[1, 0].set_ylabel("spread / bound", fontsize=8)
    _figure_legend(fig, axes, ncol=len(fits) + 3)
    fig.text(0.01, 0.005, "filled: the bound says identifiable; hollow: it does not", fontsize=7)
    return fig
