"""Paper-style figures, drawn from result tables only (never from raw simulations).

Every function takes tidy tables, returns a Matplotlib ``Figure`` and leaves saving to
:func:`quietstance.io.save_figure`. The Agg backend is used: no display is needed.
"""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

__all__ = ["lee2021_fig1", "lee2021_fig2"]

METHOD_STYLE = {
    "OLS": {"color": "#1f77b4", "marker": "o"},
    "CR(1)": {"color": "#d62728", "marker": "s"},
    "CR(10)": {"color": "#2ca02c", "marker": "^"},
}
_FALLBACK_COLORS = ["#9467bd", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"]


def _method_order(methods: list[str]) -> list[str]:
    def key(name: str) -> tuple[int, int]:
        if name == "OLS":
            return (0, 0)
        return (1, int(name[3:-1]) if name.startswith("CR(") else 0)

    return sorted(methods, key=key)


def _fraction_label(value: float) -> str:
    for num, den in [(1, 2), (1, 3), (1, 4), (2, 3), (3, 4)]:
        if np.isclose(value, num / den):
            return f"{num}/{den}"
    return f"{value:g}"


def lee2021_fig1(summary: pd.DataFrame, clip_quantile: float = 0.95) -> Figure:
    """Lee et al. Fig. 1: mean +- sd of a_hat - a against a, one panel per sigma_r.

    ``summary`` is the table of :func:`quietstance.montecarlo.summarise_method_comparison`
    (columns method, sigma_r, a, mean_error, sd_error, ols_expected_error_eq17,
    n_iterations). The
    dashed line is the large-sample OLS error of Eq. (17). The y-range covers the
    ``clip_quantile`` of the error bars; bars beyond it are clipped and listed in the
    panel so that nothing is hidden.
    """
    sigmas = sorted(summary["sigma_r"].unique())
    methods = _method_order(list(summary["method"].unique()))
    fig, axes = plt.subplots(1, len(sigmas), figsize=(3.3 * len(sigmas), 4.4), squeeze=False)
    a_values = np.sort(summary["a"].unique())
    step = float(np.min(np.diff(a_values))) if a_values.size > 1 else 0.1
    dodge = 0.18 * step
    for ax, sr in zip(axes[0], sigmas, strict=True):
        panel = summary[summary["sigma_r"] == sr]
        extent = (panel["mean_error"].abs() + panel["sd_error"].fillna(0)).to_numpy()
        ols_extent = extent[(panel["method"] == "OLS").to_numpy()]
        ylim = 1.15 * max(
            float(np.quantile(extent, clip_quantile)),
            float(ols_extent.max()) if ols_extent.size else 0.0,
            1e-3,
        )
        off_scale: list[str] = []
        for j, method in enumerate(methods):
            rows = panel[panel["method"] == method].sort_values("a")
            style = METHOD_STYLE.get(method, {"color": _FALLBACK_COLORS[j % 6], "marker": "D"})
            x = rows["a"].to_numpy() + (j - (len(methods) - 1) / 2) * dodge
            ax.errorbar(
                x,
                rows["mean_error"],
                yerr=rows["sd_error"],
                fmt=style["marker"],
                color=style["color"],
                ms=3.5,
                lw=1.0,
                capsize=1.5,
                label=method,
            )
            for _, r in rows.iterrows():
                if abs(r["mean_error"]) + r["sd_error"] > ylim:
                    off_scale.append(
                        f"{method}, a={r['a']:+.1f}: {r['mean_error']:+.2f} ± {r['sd_error']:.2f}"
                    )
        ols = panel[panel["method"] == "OLS"].sort_values("a")
        if not ols.empty:
            ax.plot(
                ols["a"],
                ols["ols_expected_error_eq17"],
                "--",
                color=METHOD_STYLE["OLS"]["color"],
                lw=0.8,
                label="OLS expected, Eq. (17)",
            )
        ax.axhline(0.0, color="0.3", lw=0.6)
        ax.set_ylim(-ylim, ylim)
        ax.set_title(rf"$\sigma_r = \sigma_v/\sigma_w = {_fraction_label(sr)}$", fontsize=10)
        ax.set_xlabel("true $a$ (dimensionless)")
        if off_scale:
            ax.text(
                0.0,
                -0.2,
                "off scale (mean ± SD):\n"
                + "\n".join(off_scale[:5])
                + (f"\n+ {len(off_scale) - 5} more" if len(off_scale) > 5 else ""),
                transform=ax.transAxes,
                fontsize=6,
                va="top",
                color="0.25",
            )
        ax.grid(alpha=0.25, lw=0.5)
    axes[0, 0].set_ylabel(r"estimate error $\hat a - a$")
    n_it = int(summary["n_iterations"].max())
    handles, labels = axes[0, 0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=len(labels), fontsize=8, frameon=False)
    fig.suptitle(f"Scalar system: OLS vs CR(m), mean ± SD over {n_it} iterations", fontsize=11)
    fig.tight_layout(rect=(0, 0.05, 1, 1))
    return fig


def lee2021_fig2(summary: pd.DataFrame) -> Figure:
    """Lee et al. Fig. 2: mean and variance of |a_CR(m) - a| against a (log scale).

    Column A varies m at fixed n_T; column B varies n_T at fixed m. ``summary`` has
    columns panel, m, n_trials, sigma_w, sigma_v, a, mean_abs_error, var_abs_error.
    """
    fig, axes = plt.subplots(2, 2, figsize=(9.0, 6.4), sharex=True)
    specs = [("A", "m", "n_trials", "$m$", "$n_T$"), ("B", "n_trials", "m", "$n_T$", "$m$")]
    for col, (panel, vary, fixed, vary_tex, fixed_tex) in enumerate(specs):
        data = summary[summary["panel"] == panel]
        levels = sorted(data[vary].unique())
        cmap = plt.get_cmap("viridis")
        fixed_value = int(data[fixed].iloc[0]) if not data.empty else 0
        for i, level in enumerate(levels):
            rows = data[data[vary] == level].sort_values("a")
            color = cmap(i / max(1, len(levels) - 1) * 0.9)
            for row, stat in enumerate(["mean_abs_error", "var_abs_error"]):
                axes[row, col].plot(
                    rows["a"],
                    rows[stat],
                    "-o",
                    ms=2.5,
                    lw=1.0,
                    color=color,
                    label=f"{vary_tex} = {int(level)}",
                )
        axes[0, col].set_title(
            f"{panel}: {vary_tex} varied, {fixed_tex} = {fixed_value}", fontsize=10, loc="left"
        )
        for row in range(2):
            axes[row, col].set_yscale("log")
            axes[row, col].grid(alpha=0.25, lw=0.5, which="both")
        axes[1, col].set_xlabel("true $a$ (dimensionless)")
        axes[0, col].legend(fontsize=7, ncol=2, frameon=False)
    axes[0, 0].set_ylabel(r"mean $|\hat a_{CR(m)} - a|$")
    axes[1, 0].set_ylabel(r"variance of $|\hat a_{CR(m)} - a|$")
    n_it = int(summary["n_iterations"].max()) if not summary.empty else 0
    sw = ", ".join(f"{v:g}" for v in sorted(summary["sigma_w"].unique()))
    sv = ", ".join(f"{v:g}" for v in sorted(summary["sigma_v"].unique()))
    fig.suptitle(
        rf"CR(m) hyper-parameters, $\sigma_w$ = {sw}, $\sigma_v$ = {sv}, {n_it} iterations",
        fontsize=11,
    )
    fig.tight_layout()
    return fig
