"""The figures of Masani et al. 2014's simulation study: Figs. 4-5 and our own.

Studies layer: imports the tools (:mod:`quietstance.plotting`,
:mod:`quietstance.simulation`) and pandas. Figs. 4 and 5 are the paper's; the screening
map, the example sway and the noise-sensitivity figure are ours (the noise map is in
:mod:`.noise_map_plots`). Every function draws
from tidy tables only and returns a Matplotlib ``Figure``.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from ....plotting import p_text, plt
from ....simulation.noise import SOURCES

__all__ = ["plot_fig4", "plot_fig5", "plot_screening", "plot_sensitivity", "plot_sway"]

_PENDULUM_COLORS = ["#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd", "#8c564b"]
_TERM_COLORS = {
    "Kp": "#1f77b4",
    "Ki": "#ff7f0e",
    "Kd": "#d62728",
    "K": "#2ca02c",
    "B": "#9467bd",
    "dTQ": "black",
}


def _mixed(example: pd.DataFrame, quantity: str, sd: Sequence[float]) -> np.ndarray:
    """Return an example quantity's series for noise SDs ``sd``: sum_s sd_s * response."""
    return sum(
        s * example[f"{quantity}__{src}"].to_numpy() for s, src in zip(sd, SOURCES, strict=True)
    )


def plot_fig4(sims: pd.DataFrame, corr: pd.DataFrame) -> Figure:
    """Draw Masani et al. Fig. 4: RMS scatters over all simulations with Pearson r and p.

    Parameters
    ----------
    sims : DataFrame
        One row per simulation: ``pendulum`` and the RMS columns of
        :data:`quietstance.simulation.REPORT_UNITS`.
    corr : DataFrame
        :func:`~quietstance.studies.masani2014.simulation.tables.fig4_tables`'s table.

    Returns
    -------
    matplotlib.figure.Figure
        Panels A-C, one per pair, coloured by pendulum, with the regression line.

    Examples
    --------
    >>> from quietstance.studies.masani2014.simulation.tables import fig4_tables
    >>> rng = np.random.default_rng(0)
    >>> sims = pd.DataFrame({c: rng.uniform(1, 2, 12) for c in ["com_disp_rms_mm",
    ...     "cop_disp_rms_mm", "com_vel_rms_mm_s", "cop_vel_rms_mm_s", "com_acc_rms_mm_s2"]})
    >>> sims["pendulum"] = ["a", "b"] * 6
    >>> len(plot_fig4(sims, fig4_tables(sims)).axes)
    3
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
            f"{letter}: r = {row['r']:.3f}, {p_text(row['p'])} (n = {row['n']})",
            fontsize=10,
            loc="left",
        )
        ax.grid(alpha=0.25, lw=0.5)
    axes[0].legend(fontsize=7, frameon=False, markerscale=2)
    fig.suptitle("Simulation: correlations of RMS sway measures over all simulations", fontsize=11)
    fig.tight_layout()
    return fig


def plot_fig5(
    sims: pd.DataFrame,
    contributions: pd.DataFrame,
    friedman: pd.DataFrame,
    order: pd.DataFrame,
    corr: pd.DataFrame,
    example: pd.DataFrame,
    sd: Sequence[float],
) -> Figure:
    """Draw Masani et al. Fig. 5: the channel derivatives, term contributions and r.

    A: the example simulation's channel derivatives over time; B: the term
    contributions (box plots, Friedman p and the Wilcoxon-Bonferroni order);
    C: RMS(dTQ/dt) against each term's RMS with r.

    Parameters
    ----------
    sims : DataFrame
        One row per simulation with the term RMS columns.
    contributions, friedman, order, corr : DataFrame
        The tables of
        :func:`~quietstance.studies.masani2014.simulation.tables.fig5_tables`.
    example : DataFrame
        The example simulations' per-source series (columns ``time_s``,
        ``<quantity>__n1`` ...; the first example is drawn).
    sd : sequence of float, length 3
        Noise SDs (rad, N m, N m) with which the example's sources are mixed.

    Returns
    -------
    matplotlib.figure.Figure
        Panels A, B and C (one C panel per term).

    Examples
    --------
    >>> from quietstance.studies.masani2014.simulation.tables import TERMS, TOTAL, fig5_tables
    >>> rng = np.random.default_rng(0)
    >>> sims = pd.DataFrame({c: rng.uniform(1, 2, 30) * w for c, w in
    ...                      zip(TERMS.values(), [1, 2, 8, 4, 0.5])}).assign(sim_id=range(30))
    >>> sims[TOTAL] = sims[list(TERMS.values())].sum(axis=1)
    >>> t = fig5_tables(sims, 0.05)
    >>> cols = ["kp_term", "ki_term", "kd_term", "k_term", "b_term", "torque_deriv"]
    >>> example = pd.DataFrame({f"{q}__{s}": np.sin(np.arange(100) / 9.0)
    ...                         for q in cols for s in ("n1", "n2", "n3")})
    >>> example["time_s"] = np.arange(100) / 100.0
    >>> fig = plot_fig5(sims, t["contributions"], t["friedman"], t["order"],
    ...                 t["correlations"], example, [1.0, 1.0, 1.0])
    >>> len(fig.axes)  # A, B, the note and five C panels
    8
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
        f"B: Friedman {p_text(float(friedman['p'].iloc[0]))}; medians "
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


def plot_screening(table: pd.DataFrame, reading: str) -> Figure:
    """Draw where the loop is accepted in the gain grid, per pendulum (rows) and Kd.

    Each cell counts the accepted configurations over Ki and 1/wn at that (K, Kp).

    Parameters
    ----------
    table : DataFrame
        A screened grid
        (:func:`~quietstance.studies.masani2014.simulation.grid.screen_grid`).
    reading : {"upper", "both"}
        The gain-margin reading whose verdict is drawn.

    Returns
    -------
    matplotlib.figure.Figure
        A (pendulums x Kd values) grid of count maps over (K, Kp).

    Examples
    --------
    >>> from quietstance.studies.masani2014.simulation.grid import build_grid, screen_grid
    >>> grid = build_grid([{"name": "p", "h": 0.85, "m": 60.0, "inertia": 55.0}],
    ...                   kp=[0, 100], ki=[0], kd=[100, 200], k=[500, 600], inv_omega_n=[0.1])
    >>> table = screen_grid(grid, b=5.0, tau=0.08, derivative_n=np.inf,
    ...                     phase_margin_deg=5.0, gain_margin_db=2.0)
    >>> len(plot_screening(table, "upper").axes)  # two panels and the colour bar
    3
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


def plot_sway(example: pd.DataFrame, sd: Sequence[float]) -> Figure:
    """Draw example sway: COP and COM displacement and velocity over time.

    Parameters
    ----------
    example : DataFrame
        The example series (columns ``time_s`` and ``<quantity>__<source>``); the first
        example configuration is drawn.
    sd : sequence of float, length 3
        Noise SDs (rad, N m, N m) mixing the sources.

    Returns
    -------
    matplotlib.figure.Figure
        Displacements (top) and velocities (bottom).

    Examples
    --------
    >>> example = pd.DataFrame({f"{q}__{s}": np.sin(np.arange(100) / 9.0)
    ...     for q in ["cop", "com", "cop_vel", "com_vel"] for s in ("n1", "n2", "n3")})
    >>> example["time_s"] = np.arange(100) / 100.0
    >>> len(plot_sway(example, [1e-3, 1e-3, 1e-3]).axes)
    2
    """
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


def plot_sensitivity(table: pd.DataFrame) -> Figure:
    """Draw the two conclusions across noise-amplitude mixes.

    Top: r(COP vel, COM vel) and r(COP vel, COM acc) per mix; bottom: the median COM
    displacement and COP velocity RMS. Mixes where Kd is not the dominant term are
    shaded.

    Parameters
    ----------
    table : DataFrame
        :func:`~quietstance.studies.masani2014.simulation.noise_map.sensitivity_tables`'s
        table.

    Returns
    -------
    matplotlib.figure.Figure
        Two panels sharing the mix axis.

    Examples
    --------
    >>> table = pd.DataFrame({"scale_n1": [1.0, 2.0], "scale_n2": 1.0, "scale_n3": 1.0,
    ...     "r_copvel_comvel": [0.5, 0.6], "r_copvel_comacc": [0.9, 0.8],
    ...     "acc_beats_vel": True, "kd_largest_median": True, "kd_dominant": [True, False],
    ...     "median_com_disp_rms_mm": [4.0, 5.0], "median_cop_vel_rms_mm_s": [9.0, 10.0]})
    >>> len(plot_sensitivity(table).axes)
    2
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
