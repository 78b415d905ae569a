"""The figures of Lee, Zhang & Hogan: Figs. 1-2 (scalar system) and 4-5 (the DIP).

Studies layer: imports the tools (:mod:`quietstance.plotting`) and pandas. Every
function draws from tidy tables only and returns a Matplotlib ``Figure``.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from ...plotting import fraction_label, plt

__all__ = ["plot_fig1", "plot_fig2", "plot_fig4", "plot_fig5"]

ESTIMATOR_STYLE = {
    "OLS": {"color": "#1f77b4", "marker": "o"},
    "CR(1)": {"color": "#d62728", "marker": "s"},
    "CR(10)": {"color": "#2ca02c", "marker": "^"},
}
_FALLBACK_COLORS = ["#9467bd", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"]


def _estimator_order(estimators: list[str]) -> list[str]:
    """Order the estimators: OLS first, then CR(m) by m."""

    def key(name: str) -> tuple[int, int]:
        if name == "OLS":
            return (0, 0)
        return (1, int(name[3:-1]) if name.startswith("CR(") else 0)

    return sorted(estimators, key=key)


def plot_fig1(summary: pd.DataFrame, clip_quantile: float = 0.95) -> Figure:
    """Draw Lee et al. Fig. 1: mean +- SD of a_hat - a against a, one panel per sigma_r.

    The dashed line is the large-sample OLS error of Eq. (17). The y-range covers the
    ``clip_quantile`` of the error bars; bars beyond it are clipped and listed in the
    panel so that nothing is hidden.

    Parameters
    ----------
    summary : DataFrame
        :func:`~quietstance.studies.lee2021.scalar.fig1_tables`'s table (columns
        estimator, sigma_r, a, mean_error, sd_error, ols_expected_error_eq17,
        n_iterations).
    clip_quantile : float, default 0.95
        Quantile of the error-bar extents that sets the y-range, in (0, 1].

    Returns
    -------
    matplotlib.figure.Figure
        One panel per sigma_r.

    Examples
    --------
    >>> from quietstance.studies.lee2021.scalar import fig1_tables, scalar_method_comparison
    >>> est = scalar_method_comparison([-0.5, 0.5], [0.0, 1.0], n_trials=2, n_samples=200,
    ...                                iterations=3, m_values=[1], seed=1)
    >>> len(plot_fig1(fig1_tables(est)).axes)
    2
    """
    sigmas = sorted(summary["sigma_r"].unique())
    estimators = _estimator_order(list(summary["estimator"].unique()))
    fig, axes = plt.subplots(1, len(sigmas), figsize=(3.3 * len(sigmas), 4.4), squeeze=False)
    a_values = np.sort(summary["a"].unique())
    step = float(np.min(np.diff(a_values))) if a_values.size > 1 else 0.1
    dodge = 0.18 * step
    for ax, sr in zip(axes[0], sigmas, strict=True):
        panel = summary[summary["sigma_r"] == sr]
        extent = (panel["mean_error"].abs() + panel["sd_error"].fillna(0)).to_numpy()
        ols_extent = extent[(panel["estimator"] == "OLS").to_numpy()]
        ylim = 1.15 * max(
            float(np.quantile(extent, clip_quantile)),
            float(ols_extent.max()) if ols_extent.size else 0.0,
            1e-3,
        )
        off_scale: list[str] = []
        for j, estimator in enumerate(estimators):
            rows = panel[panel["estimator"] == estimator].sort_values("a")
            style = ESTIMATOR_STYLE.get(
                estimator, {"color": _FALLBACK_COLORS[j % 6], "marker": "D"}
            )
            x = rows["a"].to_numpy() + (j - (len(estimators) - 1) / 2) * dodge
            ax.errorbar(
                x,
                rows["mean_error"],
                yerr=rows["sd_error"],
                fmt=style["marker"],
                color=style["color"],
                ms=3.5,
                lw=1.0,
                capsize=1.5,
                label=estimator,
            )
            for _, r in rows.iterrows():
                if abs(r["mean_error"]) + r["sd_error"] > ylim:
                    off_scale.append(
                        f"{estimator}, a={r['a']:+.1f}: "
                        f"{r['mean_error']:+.2f} ± {r['sd_error']:.2f}"
                    )
        ols = panel[panel["estimator"] == "OLS"].sort_values("a")
        if not ols.empty:
            ax.plot(
                ols["a"],
                ols["ols_expected_error_eq17"],
                "--",
                color=ESTIMATOR_STYLE["OLS"]["color"],
                lw=0.8,
                label="OLS expected, Eq. (17)",
            )
        ax.axhline(0.0, color="0.3", lw=0.6)
        ax.set_ylim(-ylim, ylim)
        ax.set_title(rf"$\sigma_r = \sigma_v/\sigma_w = {fraction_label(sr)}$", fontsize=10)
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


def plot_fig2(summary: pd.DataFrame) -> Figure:
    """Draw Lee et al. Fig. 2: mean and variance of |a_CR(m) - a| against a (log scale).

    Column A varies m at fixed n_T; column B varies n_T at fixed m.

    Parameters
    ----------
    summary : DataFrame
        :func:`~quietstance.studies.lee2021.scalar.fig2_tables`'s table (columns panel,
        m, n_trials, sigma_w, sigma_v, a, mean_abs_error, var_abs_error).

    Returns
    -------
    matplotlib.figure.Figure
        Four panels: mean (top) and variance (bottom) for A and B.

    Examples
    --------
    >>> from quietstance.studies.lee2021.scalar import cr_hyperparameter_study, fig2_tables
    >>> est = cr_hyperparameter_study([-0.5, 0.5], m_values=[1, 2], n_trials_fixed=2,
    ...                               n_trials_values=[1, 2], m_fixed=1, n_samples=200,
    ...                               iterations=3, seed=1)
    >>> len(plot_fig2(fig2_tables(est)).axes)
    4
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


def _heatmaps(cells: pd.DataFrame, case: str) -> Figure:
    """Draw mean e_A and e_K (%) per (sigma_e, sigma_v) of one case: OLS on top, CR below."""
    cells = cells[cells["case"] == case] if "case" in cells.columns else cells
    if cells.empty:
        raise ValueError(f"the cell table has no rows for case {case!r}")
    estimators = ["OLS", *sorted(m for m in cells["estimator"].unique() if m.startswith("CR"))]
    errors = ["e_A", "e_K"]
    fig, axes = plt.subplots(
        len(estimators), 2, figsize=(9.5, 3.6 * len(estimators)), squeeze=False
    )
    for r, estimator in enumerate(estimators):
        for c, err in enumerate(errors):
            sub = cells[(cells["estimator"] == estimator) & (cells["error"] == err)]
            grid = sub.pivot(index="sigma_e", columns="sigma_v", values="mean_value_pct")
            ax = axes[r, c]
            image = ax.imshow(grid.to_numpy(), origin="lower", cmap="viridis", aspect="auto")
            ax.set_xticks(range(grid.shape[1]), [f"{v:g}" for v in grid.columns], fontsize=8)
            ax.set_yticks(range(grid.shape[0]), [f"{v:g}" for v in grid.index], fontsize=8)
            vmax = float(np.nanmax(grid.to_numpy()))
            for i in range(grid.shape[0]):
                for j in range(grid.shape[1]):
                    v = grid.to_numpy()[i, j]
                    ax.text(
                        j,
                        i,
                        f"{v:.1f}",
                        ha="center",
                        va="center",
                        fontsize=7,
                        color="white" if v < 0.6 * vmax else "black",
                    )
            ax.set_xlabel(r"measurement noise $\sigma_v$")
            ax.set_ylabel(r"sensory noise $\sigma_e$")
            label = "$e_A$" if err == "e_A" else "$e_K$"
            ax.set_title(f"{estimator}: mean {label} (%)", fontsize=10)
            fig.colorbar(image, ax=ax, shrink=0.85)
    eta = cells["sigma_eta"].iloc[0] if "sigma_eta" in cells.columns else None
    fig.suptitle(
        f"Double inverted pendulum, LQR {case}"
        + (f", $\\sigma_\\eta$ = {eta:g}" if eta is not None else ""),
        fontsize=11,
    )
    fig.tight_layout()
    return fig


def plot_fig4(cells: pd.DataFrame, case: str) -> Figure:
    """Draw Lee et al. Fig. 4: mean e_A and e_K (%) over the noise grid of one LQR case.

    The paper's Fig. 4 is Case 1; which case is drawn is config
    (``lee2021.dip.figures.fig4``). OLS is on top, CR below, every cell annotated.

    Parameters
    ----------
    cells : DataFrame
        :func:`~quietstance.studies.lee2021.dip.summary_tables`'s ``cells`` table
        (columns case, estimator, error, sigma_e, sigma_v, sigma_eta, mean_value_pct).
    case : str
        The LQR case drawn.

    Returns
    -------
    matplotlib.figure.Figure
        A (estimators x 2) grid of heatmaps.

    Raises
    ------
    ValueError
        If ``cells`` has no rows for ``case``.

    Examples
    --------
    >>> cells = pd.DataFrame([(c, m, e, se, sv, 0.01, 10.0 * se + sv)
    ...     for c in ["case1"] for m in ["OLS", "CR(10)"] for e in ["e_A", "e_K"]
    ...     for se in [0.01, 0.03] for sv in [0.001, 0.005]],
    ...     columns=["case", "estimator", "error", "sigma_e", "sigma_v", "sigma_eta",
    ...              "mean_value_pct"])
    >>> len(plot_fig4(cells, "case1").axes)  # 4 heatmaps and their colour bars
    8
    """
    return _heatmaps(cells, case)


def plot_fig5(cells: pd.DataFrame, case: str) -> Figure:
    """Draw Lee et al. Fig. 5: as :func:`plot_fig4`, for the case of ``figures.fig5``.

    The paper's Fig. 5 is Case 2 (``lee2021.dip.figures.fig5``).

    Parameters
    ----------
    cells : DataFrame
        As in :func:`plot_fig4`.
    case : str
        The LQR case drawn.

    Returns
    -------
    matplotlib.figure.Figure
        A (estimators x 2) grid of heatmaps.

    Examples
    --------
    >>> cells = pd.DataFrame([("case2", m, e, 0.01, sv, 0.01, 5.0)
    ...     for m in ["OLS", "CR(10)"] for e in ["e_A", "e_K"] for sv in [0.001, 0.005]],
    ...     columns=["case", "estimator", "error", "sigma_e", "sigma_v", "sigma_eta",
    ...              "mean_value_pct"])
    >>> plot_fig5(cells, "case2").axes[0].get_title()
    'OLS: mean $e_A$ (%)'
    """
    return _heatmaps(cells, case)
