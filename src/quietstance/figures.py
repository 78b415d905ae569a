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


# ----------------------------------------------------------------- Masani et al. 2014

_PENDULUM_COLORS = ["#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd", "#8c564b"]
_TERM_COLORS = {
    "Kp": "#1f77b4",
    "Ki": "#ff7f0e",
    "Kd": "#d62728",
    "K": "#2ca02c",
    "B": "#9467bd",
    "dTQ": "black",
}


def _p_text(p: float) -> str:
    return "p < 0.0001" if p < 1e-4 else f"p = {p:.4f}"


def _mixed(example: pd.DataFrame, quantity: str, sd: list[float]) -> np.ndarray:
    """An example quantity's series for noise SDs ``sd``: sum_s sd_s * response to s."""
    from .simulate import SOURCES

    return sum(
        s * example[f"{quantity}__{src}"].to_numpy() for s, src in zip(sd, SOURCES, strict=True)
    )


def masani2014_fig4(sims: pd.DataFrame, corr: pd.DataFrame) -> Figure:
    """Masani et al. Fig. 4: RMS scatter over all simulations with Pearson r and p.

    ``sims`` has one row per simulation (the RMS columns of
    :data:`quietstance.simulate.REPORT_UNITS` and ``pendulum``); ``corr`` is
    :func:`quietstance.sway.fig4`.
    """
    labels = {
        "com_disp_rms_mm": "COM displacement RMS (mm)",
        "cop_disp_rms_mm": "COP displacement RMS (mm)",
        "com_vel_rms_mm_s": "COM velocity RMS (mm/s)",
        "cop_vel_rms_mm_s": "COP velocity RMS (mm/s)",
        "com_acc_rms_mm_s2": "COM acceleration RMS (mm/s²)",
    }
    fig, axes = plt.subplots(1, 3, figsize=(12, 4))
    pendulums = list(dict.fromkeys(sims["pendulum"]))
    for ax, (_, row), letter in zip(axes, corr.iterrows(), "ABC", strict=True):
        for i, pend in enumerate(pendulums):
            sub = sims[sims["pendulum"] == pend]
            ax.scatter(
                sub[row["x"]],
                sub[row["y"]],
                s=5,
                alpha=0.5,
                color=_PENDULUM_COLORS[i % 5],
                label=pend,
                lw=0,
            )
        x, y = sims[row["x"]].to_numpy(), sims[row["y"]].to_numpy()
        slope, intercept = np.polyfit(x, y, 1)
        xs = np.linspace(x.min(), x.max(), 10)
        ax.plot(xs, slope * xs + intercept, color="0.2", lw=1)
        ax.set_xlabel(labels.get(row["x"], row["x"]))
        ax.set_ylabel(labels.get(row["y"], row["y"]))
        ax.set_title(
            f"{letter}: r = {row['r']:.3f}, {_p_text(row['p'])} (n = {row['n']})",
            fontsize=10,
            loc="left",
        )
        ax.grid(alpha=0.25, lw=0.5)
    axes[0].legend(fontsize=7, frameon=False, markerscale=2)
    fig.suptitle("Simulation: correlations of RMS sway measures over all simulations", fontsize=11)
    fig.tight_layout()
    return fig


def masani2014_fig5(
    sims: pd.DataFrame,
    contributions: pd.DataFrame,
    friedman: pd.DataFrame,
    order: pd.DataFrame,
    corr: pd.DataFrame,
    example: pd.DataFrame,
    sd: list[float],
) -> Figure:
    """Masani et al. Fig. 5: A example channel derivatives, B term contributions
    (box plots, Friedman p and the Wilcoxon-Bonferroni order), C RMS(dTQ/dt) against
    each term's RMS with r.

    ``example`` holds the example simulations' per-source series (columns
    ``<quantity>__n1`` ...; the first example is drawn), combined here with the noise
    SDs ``sd``.
    """

    if "example" in example.columns:
        example = example[example["example"] == example["example"].min()]
    terms = ["Kp", "Ki", "Kd", "K", "B"]
    cols = {
        "Kp": "kp_term",
        "Ki": "ki_term",
        "Kd": "kd_term",
        "K": "k_term",
        "B": "b_term",
        "dTQ": "torque_deriv",
    }
    fig = plt.figure(figsize=(13, 8.5))
    grid = fig.add_gridspec(3, 5, height_ratios=[1.2, 1.0, 0.9])
    ax_a = fig.add_subplot(grid[0, :])
    t = example["time_s"].to_numpy()
    offset = 0.0
    series = {name: _mixed(example, q, sd) for name, q in cols.items()}
    span = max(np.ptp(v) for v in series.values())
    for name in ["dTQ", *terms]:
        v = series[name]
        ax_a.plot(t, v - v.mean() - offset, color=_TERM_COLORS[name], lw=0.7)
        ax_a.text(
            t[-1] * 1.005,
            -offset,
            "dTQ/dt" if name == "dTQ" else f"{name} term",
            fontsize=8,
            va="center",
            color=_TERM_COLORS[name],
        )
        offset += 0.8 * span
    ax_a.set_yticks([])
    ax_a.set_xlabel("time (s)")
    ax_a.set_title(
        f"A: derivative of each channel output (offset; vertical span {span:.0f} N m/s)",
        fontsize=10,
        loc="left",
    )
    ax_a.set_xlim(t[0], t[-1] * 1.08)
    ax_b = fig.add_subplot(grid[1, :3])
    data = [contributions.loc[contributions["term"] == term, "contribution"] for term in terms]
    ax_b.boxplot(data, tick_labels=[f"{t}-term" for t in terms], showfliers=False)
    ax_b.set_ylabel("RMS(term) / RMS(dTQ/dt)")
    strict = bool(order["strict"].iloc[0])
    top = bool(order["dominant_significant"].iloc[0])
    largest = order["largest_median"].iloc[0]
    if strict:
        verdict = "every pair differs, Wilcoxon-Bonferroni"
    elif top:
        verdict = f"{largest} above all others; not every pair differs"
    else:
        verdict = f"{largest} not significantly above every other term"
    ax_b.set_title(
        f"B: Friedman {_p_text(float(friedman['p'].iloc[0]))}; medians "
        f"{order['order'].iloc[0]} ({verdict})",
        fontsize=10,
        loc="left",
    )
    ax_b.grid(alpha=0.25, lw=0.5, axis="y")
    ax_info = fig.add_subplot(grid[1, 3:])
    ax_info.axis("off")
    ax_info.text(
        0.0,
        0.9,
        f"{len(sims)} simulations\nnoise SDs: n1 {sd[0]:g} rad, n2 {sd[1]:g} N m, n3 {sd[2]:g} N m",
        fontsize=9,
        va="top",
    )
    for i, term in enumerate(terms):
        ax = fig.add_subplot(grid[2, i])
        row = corr[corr["pair"] == f"dTQ - {term}"].iloc[0]
        ax.scatter(sims[row["x"]], sims[row["y"]], s=4, alpha=0.4, lw=0, color=_TERM_COLORS[term])
        ax.set_xlabel(f"{term}-term RMS (N m/s)", fontsize=8)
        if i == 0:
            ax.set_ylabel("dTQ/dt RMS (N m/s)", fontsize=8)
        ax.set_title(f"{'C: ' if i == 0 else ''}r = {row['r']:.3f}", fontsize=9, loc="left")
        ax.tick_params(labelsize=7)
    fig.tight_layout()
    return fig


def masani2014_screening(table: pd.DataFrame, reading: str) -> Figure:
    """Where the loop is accepted in the gain grid, per pendulum (rows) and Kd (columns).

    Each cell counts the accepted configurations over Ki and 1/wn at that (K, Kp).
    """
    verdict = f"accepted_{reading}"
    pendulums = list(dict.fromkeys(table["pendulum"]))
    kds = sorted(table["kd"].unique())
    kps, ks = sorted(table["kp"].unique()), sorted(table["k"].unique())
    n_max = table.groupby(["pendulum", "kd", "kp", "k"]).size().max()
    fig, axes = plt.subplots(
        len(pendulums),
        len(kds),
        figsize=(2.6 * len(kds) + 1, 2.2 * len(pendulums) + 0.6),
        squeeze=False,
        sharex=True,
        sharey=True,
    )
    image = None
    for r, pend in enumerate(pendulums):
        for c, kd in enumerate(kds):
            sub = table[(table["pendulum"] == pend) & (table["kd"] == kd)]
            counts = (
                sub.groupby(["kp", "k"])[verdict].sum().unstack("k").reindex(index=kps, columns=ks)
            )
            ax = axes[r, c]
            image = ax.imshow(
                counts.to_numpy(),
                origin="lower",
                aspect="auto",
                cmap="viridis",
                vmin=0,
                vmax=n_max,
                extent=(-0.5, len(ks) - 0.5, -0.5, len(kps) - 0.5),
            )
            ax.set_xticks(range(len(ks))[::2], [f"{k:g}" for k in ks][::2], fontsize=7)
            ax.set_yticks(range(len(kps)), [f"{k:g}" for k in kps], fontsize=7)
            if r == 0:
                ax.set_title(f"Kd = {kd:g} N m s/rad", fontsize=9)
            if c == 0:
                ax.set_ylabel(f"{pend}\nKp (N m/rad)", fontsize=8)
            if r == len(pendulums) - 1:
                ax.set_xlabel("K (N m/rad)", fontsize=8)
            ax.text(
                0.02,
                0.95,
                f"{int(sub[verdict].sum())}",
                transform=ax.transAxes,
                fontsize=8,
                va="top",
                color="white",
            )
    fig.colorbar(image, ax=axes, shrink=0.8, label=f"accepted of {n_max} (Ki x 1/wn)")
    fig.suptitle(
        f"Nyquist screening: accepted configurations ('{reading}' gain-margin "
        f"reading; {int(table[verdict].sum())} of {len(table)})",
        fontsize=11,
    )
    return fig


def masani2014_sway(example: pd.DataFrame, sd: list[float]) -> Figure:
    """Example sway: COP and COM displacement, and COP and COM velocity, over time
    (the first example configuration)."""

    if "example" in example.columns:
        example = example[example["example"] == example["example"].min()]

    def mix(q: str) -> np.ndarray:
        return _mixed(example, q, sd)

    t = example["time_s"].to_numpy()
    fig, axes = plt.subplots(2, 1, figsize=(10, 5.5), sharex=True)
    for q, label, color in [("cop", "COP", "#d62728"), ("com", "COM", "#1f77b4")]:
        v = mix(q) * 1e3
        axes[0].plot(t, v - v.mean(), color=color, lw=0.9, label=label)
    for q, label, color in [
        ("cop_vel", "COP velocity", "#d62728"),
        ("com_vel", "COM velocity", "#1f77b4"),
    ]:
        v = mix(q) * 1e3
        axes[1].plot(t, v - v.mean(), color=color, lw=0.7, label=label)
    axes[0].set_ylabel("AP displacement (mm)")
    axes[1].set_ylabel("AP velocity (mm/s)")
    axes[1].set_xlabel("time (s)")
    for ax in axes:
        ax.legend(fontsize=8, frameon=False, loc="upper right")
        ax.grid(alpha=0.25, lw=0.5)
    fig.suptitle("Simulated quiet standing: the example configuration", fontsize=11)
    fig.tight_layout()
    return fig


def masani2014_sensitivity(table: pd.DataFrame) -> Figure:
    """The two conclusions across noise-amplitude mixes.

    Top: r(COP vel, COM vel) and r(COP vel, COM acc) per mix; bottom: the median COM
    displacement and COP velocity RMS. Mixes where Kd is not the dominant term are
    shaded.
    """
    fig, axes = plt.subplots(2, 1, figsize=(max(8, 0.35 * len(table) + 2), 6), sharex=True)
    x = np.arange(len(table))
    axes[0].plot(
        x, table["r_copvel_comvel"], "o", color="#1f77b4", ms=4, label="r(COP vel, COM vel)"
    )
    axes[0].plot(
        x, table["r_copvel_comacc"], "s", color="#d62728", ms=4, label="r(COP vel, COM acc)"
    )
    for ax in axes:
        for xi in x[~table["kd_dominant"].to_numpy(bool)]:
            ax.axvspan(xi - 0.5, xi + 0.5, color="0.85", lw=0)
        ax.grid(alpha=0.25, lw=0.5)
    axes[0].set_ylabel("Pearson r")
    axes[0].legend(fontsize=8, frameon=False)
    axes[0].set_title(
        f"acc > vel in {int(table['acc_beats_vel'].sum())} of {len(table)} mixes; Kd term "
        f"largest in {int(table['kd_largest_median'].sum())}, significantly above all "
        f"others in {int(table['kd_dominant'].sum())} (grey: not)",
        fontsize=10,
        loc="left",
    )
    axes[1].plot(
        x,
        table["median_com_disp_rms_mm"],
        "o-",
        ms=3,
        color="#1f77b4",
        label="median COM displacement RMS (mm)",
    )
    axes[1].plot(
        x,
        table["median_cop_vel_rms_mm_s"],
        "s-",
        ms=3,
        color="#d62728",
        label="median COP velocity RMS (mm/s)",
    )
    axes[1].set_yscale("log")
    axes[1].legend(fontsize=8, frameon=False)
    labels = [
        f"{a:g}/{b:g}/{c:g}" for a, b, c in table[["scale_n1", "scale_n2", "scale_n3"]].to_numpy()
    ]
    axes[1].set_xticks(x, labels, rotation=90, fontsize=7)
    axes[1].set_xlabel("noise SD scale factors n1/n2/n3 (relative to the configured SDs)")
    fig.tight_layout()
    return fig


__all__ += [
    "masani2014_fig4",
    "masani2014_fig5",
    "masani2014_screening",
    "masani2014_sensitivity",
    "masani2014_sway",
]


def lee2021_dip_heatmaps(cells: pd.DataFrame, case: str) -> Figure:
    """Lee et al. Figs. 4-5: mean e_A and e_K (%) per (sigma_e, sigma_v); OLS on top,
    CR below, each cell annotated. ``cells`` has columns method, error, sigma_e,
    sigma_v and mean_value_pct for one case."""
    methods = ["OLS", *sorted(m for m in cells["method"].unique() if m.startswith("CR"))]
    errors = ["e_A", "e_K"]
    fig, axes = plt.subplots(len(methods), 2, figsize=(9.5, 3.6 * len(methods)), squeeze=False)
    for r, method in enumerate(methods):
        for c, err in enumerate(errors):
            sub = cells[(cells["method"] == method) & (cells["error"] == err)]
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
            ax.set_title(f"{method}: mean {label} (%)", fontsize=10)
            fig.colorbar(image, ax=ax, shrink=0.85)
    eta = cells["sigma_eta"].iloc[0] if "sigma_eta" in cells.columns else None
    fig.suptitle(
        f"Double inverted pendulum, LQR {case}"
        + (f", $\\sigma_\\eta$ = {eta:g}" if eta is not None else ""),
        fontsize=11,
    )
    fig.tight_layout()
    return fig


__all__ += ["lee2021_dip_heatmaps"]


_MEASURE_LABELS = {
    "cop_disp_rms_mm": "COP disp (mm)",
    "com_disp_rms_mm": "COM disp (mm)",
    "com_vel_rms_mm_s": "COM vel (mm/s)",
    "cop_vel_rms_mm_s": "COP vel (mm/s)",
    "com_acc_f_rms_mm_s2": "COMaccf (mm/s²)",
    "com_acc_l_rms_mm_s2": "COMaccl (mm/s²)",
    "dcom_acc_f_rms_mm_s3": "dCOMaccf (mm/s³)",
    "dcom_acc_l_rms_mm_s3": "dCOMaccl (mm/s³)",
    "eq1_f_rms_mm": "Eq. 1 RHS, COMaccf (mm)",
    "eq1_l_rms_mm": "Eq. 1 RHS, COMaccl (mm)",
    "eq2_f_rms_mm_s": "Eq. 2 RHS, dCOMaccf (mm/s)",
    "eq2_l_rms_mm_s": "Eq. 2 RHS, dCOMaccl (mm/s)",
}
_GROUP_COLORS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd"]


def masani2014_fig2(
    subjects: pd.DataFrame, ttests: pd.DataFrame, corr: pd.DataFrame, groups: list[str]
) -> Figure:
    """Masani et al. Fig. 2: A group means +- SD of each RMS measure with the t-test p;
    B the six pooled scatters with Pearson r."""
    fig = plt.figure(figsize=(14, 7.5))
    top = fig.add_gridspec(2, 6, height_ratios=[1, 1.05])
    for i, (_, row) in enumerate(ttests.iterrows()):
        ax = fig.add_subplot(top[0, i])
        means = [row[f"mean_{g}"] for g in groups]
        sds = [row[f"sd_{g}"] for g in groups]
        ax.bar(
            range(len(groups)),
            means,
            yerr=sds,
            capsize=3,
            color=_GROUP_COLORS[: len(groups)],
            alpha=0.8,
        )
        ax.set_xticks(range(len(groups)), groups, fontsize=8)
        ax.set_title(
            f"{_MEASURE_LABELS.get(row['measure'], row['measure'])}\n{_p_text(row['p_student'])}",
            fontsize=8,
        )
        ax.tick_params(labelsize=7)
        if i == 0:
            ax.set_ylabel("RMS", fontsize=9)
    for i, (_, row) in enumerate(corr.iterrows()):
        ax = fig.add_subplot(top[1, i])
        for j, g in enumerate(groups):
            sub = subjects[subjects["group"] == g]
            ax.scatter(
                sub[row["x"]], sub[row["y"]], s=12, color=_GROUP_COLORS[j], label=g, alpha=0.8, lw=0
            )
        ax.set_xlabel(_MEASURE_LABELS.get(row["x"], row["x"]), fontsize=8)
        ax.set_ylabel(_MEASURE_LABELS.get(row["y"], row["y"]), fontsize=8)
        ax.set_title(f"r = {row['r']:.3f}", fontsize=9)
        ax.tick_params(labelsize=7)
        if i == 0:
            ax.legend(fontsize=7, frameon=False)
    fig.suptitle(
        f"Experiment: {', '.join(groups)} (A: group means ± SD, Student t-test; "
        "B: pooled Pearson r)",
        fontsize=11,
    )
    fig.tight_layout()
    return fig


def masani2014_fig3(subjects: pd.DataFrame, regressions: pd.DataFrame, groups: list[str]) -> Figure:
    """Masani et al. Fig. 3: right- against left-hand sides of Eqs. (1) and (2), with
    the OLS regression line (thick) and the identity line (thin)."""
    fig, axes = plt.subplots(2, 2, figsize=(9, 8.5))
    for ax, (_, row) in zip(axes.ravel(), regressions.iterrows(), strict=True):
        for j, g in enumerate(groups):
            sub = subjects[subjects["group"] == g]
            ax.scatter(
                sub[row["x"]], sub[row["y"]], s=14, color=_GROUP_COLORS[j], label=g, alpha=0.8, lw=0
            )
        lo = float(min(subjects[row["x"]].min(), subjects[row["y"]].min()))
        hi = float(max(subjects[row["x"]].max(), subjects[row["y"]].max()))
        xs = np.linspace(lo, hi, 10)
        ax.plot(xs, row["intercept"] + row["slope"] * xs, color="black", lw=2, label="regression")
        ax.plot(xs, xs, color="0.4", lw=0.8, label="identity")
        ax.set_xlabel(_MEASURE_LABELS.get(row["x"], row["x"]) + " (left side)", fontsize=9)
        ax.set_ylabel(_MEASURE_LABELS.get(row["y"], row["y"]), fontsize=9)
        ax.set_title(
            f"{row['pair']}: r = {row['r']:.3f}, slope {row['slope']:.2f} "
            f"[{row['slope_ci_low']:.2f}, {row['slope_ci_high']:.2f}]",
            fontsize=9,
        )
        ax.grid(alpha=0.25, lw=0.5)
    axes[0, 0].legend(fontsize=7, frameon=False)
    fig.suptitle("Experiment: Eqs. (1) and (2) checked on the measurements", fontsize=11)
    fig.tight_layout()
    return fig


__all__ += ["masani2014_fig2", "masani2014_fig3"]
