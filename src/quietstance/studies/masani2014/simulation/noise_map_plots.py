"""The noise map's figure: where each of Masani et al.'s simulation claims holds.

Studies layer: imports :mod:`quietstance.plotting` (Matplotlib) and pandas; draws from
the tidy tables of :mod:`.noise_map` only.
"""

from __future__ import annotations

from collections.abc import Sequence

import matplotlib
import numpy as np
import pandas as pd
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.ticker import NullLocator

from ....plotting import plt

__all__ = ["MAP_LABELS", "plot_noise_map"]


MAP_LABELS = {
    "masani_fig4_r_disp": "Fig. 4A: r(COM, COP displacement)",
    "masani_fig4_r_vel": "Fig. 4B: r(COP vel, COM vel)",
    "masani_fig4_r_acc": "Fig. 4C: r(COP vel, COM acc)",
    "masani_fig4_p": "Fig. 4: all three significant",
    "masani_fig4_acc_beats_vel": "Fig. 4B-C: acc beats vel",
    "masani_fig5_friedman": "Fig. 5B: Friedman",
    "masani_fig5_order": "Fig. 5B: term order",
    "masani_fig5_all_pairs": "Fig. 5B: every pair differs",
    "masani_fig5_kd_dominant": "Fig. 5B: Kd term largest",
    "masani_fig5c_top_two": "Fig. 5C: top two terms",
}
"""Short panel titles of the noise map's claims (claim id of the claims spec -> title)."""

_MARK_STYLE = {"configured": ("*", 14), "cohort": ("o", 8)}


def _edges(values: np.ndarray) -> np.ndarray:
    """Cell edges of a log-spaced axis: geometric midpoints, extended at both ends."""
    v = np.log10(values)
    mid = 0.5 * (v[1:] + v[:-1])
    step = v[1] - v[0] if v.size > 1 else 1.0
    return 10 ** np.concatenate([[v[0] - step / 2], mid, [v[-1] + step / 2]])


def _criterion_text(spec: dict) -> str:
    """Return a claim's criterion in a few characters, with the paper's value."""
    c, paper = spec["criterion"], spec["paper_value"]
    if "tolerance" in c:
        return f"{paper} ± {c['tolerance']:g}"
    if "below" in c:
        return f"p < {c['below']:g}"
    if "above" in c:
        return f"> {c['above']:g}"
    return str(c["equals"])


def plot_noise_map(
    table: pd.DataFrame, marks: pd.DataFrame, claims: Sequence[dict], bound_m: float
) -> Figure:
    """Draw where each simulation claim holds over the map of noise-amplitude ratios.

    One panel per claim (teal: holds, grey: does not; the paper's value and the
    criterion in the title, the share of the map's area that holds), the region where
    every claim holds, where the qualitative conclusions hold, the median COM and COP
    RMS at the configured overall scale, and the share of simulations whose COP would
    leave the feet. The region panels are
    "all ten claims" and "the qualitative conclusions"
    (:data:`~quietstance.studies.masani2014.simulation.verdicts.CONCLUSIONS`). Every
    panel marks the
    configured mix (star) and the synthetic cohort's groups (circles).

    Parameters
    ----------
    table : DataFrame
        :func:`~quietstance.studies.masani2014.simulation.noise_map.noise_map`'s table.
    marks : DataFrame
        :func:`~quietstance.studies.masani2014.simulation.noise_map.map_marks`' table.
    claims : sequence of dict
        The claims spec's entries (for the paper values and criteria).
    bound_m : float
        The plausibility bound (m), for the last panel's title.

    Returns
    -------
    matplotlib.figure.Figure
        A 4 x 4 grid: the 12 claim and region panels, the two RMS panels, the
        plausibility panel and the legend.

    Examples
    --------
    >>> from quietstance.studies.masani2014.simulation.verdicts import MAP_CLAIMS
    >>> cells = [(i, j, 10.0 ** i, 10.0 ** -j) for i in range(3) for j in range(2)]
    >>> table = pd.DataFrame(cells, columns=["i", "j", "rho21", "rho32"])
    >>> for c in [*MAP_CLAIMS, "all", "conclusions"]:
    ...     table[f"holds_{c}"] = table["i"] > 0
    >>> table = table.assign(median_com_rms_mm=5.0, median_cop_rms_mm=6.0, n_implausible=1,
    ...                      n_sims=10)
    >>> marks = pd.DataFrame({"mark": ["configured"], "rho21": [10.0], "rho32": [0.5],
    ...                       "holds_all": [True]})
    >>> spec = [{"id": c, "paper_value": 1.0, "criterion": {"equals": True}} for c in MAP_CLAIMS]
    >>> len(plot_noise_map(table, marks, spec, 0.125).axes) >= 14
    True
    """
    by_id = {c["id"]: c for c in claims}
    edges = (_edges(np.sort(table["rho21"].unique())), _edges(np.sort(table["rho32"].unique())))
    fig, axes = plt.subplots(4, 4, figsize=(15, 14), sharex=True, sharey=True)
    flat = axes.ravel()
    panels = _claim_panels(by_id)
    for ax, (column, title, criterion) in zip(flat, panels, strict=False):
        _draw_holds(ax, table, column, title, criterion, edges)
    n = len(panels)
    _draw_rms(fig, flat[n : n + 2], table, edges)
    _draw_plausibility(fig, flat[n + 2], table, edges, bound_m)
    for ax in flat[: n + 3]:
        _draw_marks(ax, marks)
    _draw_legend(flat[n + 3])
    for ax in flat[n + 4 :]:
        ax.axis("off")
    _format_axes(axes)
    fig.suptitle(
        "Masani et al.'s simulation claims across noise-amplitude mixes (from the stored "
        "covariances; the RMS panels at the configured overall scale)",
        fontsize=11,
    )
    fig.tight_layout(rect=(0, 0, 1, 0.97))
    return fig


_Edges = tuple[np.ndarray, np.ndarray]
_HOLDS_CMAP = matplotlib.colors.ListedColormap(["#d9d9d9", "#1b9e77"])


def _grid(table: pd.DataFrame, column: str) -> np.ndarray:
    """One column of the map's table as a (rho32, rho21) array, NaN where no cell."""
    shape = (table["rho32"].nunique(), table["rho21"].nunique())
    out = np.full(shape, np.nan)
    out[table["j"].to_numpy(), table["i"].to_numpy()] = table[column].to_numpy(float)
    return out


def _claim_panels(by_id: dict[str, dict]) -> list[tuple[str, str, str]]:
    """Return the claim and region panels: (holds column, title, criterion text)."""
    return [
        *[(f"holds_{c}", MAP_LABELS.get(c, c), _criterion_text(by_id[c])) for c in MAP_LABELS],
        ("holds_all", "All ten claims hold", ""),
        (
            "holds_conclusions",
            "The qualitative conclusions hold",
            "(p, acc > vel, Friedman, pairs, Kd, 5C)",
        ),
    ]


def _draw_holds(
    ax: Axes, table: pd.DataFrame, column: str, title: str, criterion: str, edges: _Edges
) -> None:
    """One claim or region panel: where it holds, and the share of the map that holds."""
    holds = _grid(table, column)
    ax.pcolormesh(*edges, holds, cmap=_HOLDS_CMAP, vmin=0, vmax=1, shading="flat")
    share = 100 * np.nanmean(holds)
    sub = (
        f"{criterion}; holds in {share:.0f} % of the map"
        if criterion
        else (f"holds in {share:.1f} % of the map")
    )
    ax.set_title(f"{title}\n{sub}", fontsize=8.5, loc="left")


def _draw_rms(fig: Figure, axes: Sequence[Axes], table: pd.DataFrame, edges: _Edges) -> None:
    """Draw the two RMS panels (COM, COP) at the configured overall scale, log colour."""
    for ax, (column, title) in zip(
        axes,
        [
            ("median_com_rms_mm", "median COM displacement RMS (mm)"),
            ("median_cop_rms_mm", "median COP displacement RMS (mm)"),
        ],
        strict=True,
    ):
        values = _grid(table, column)
        mesh = ax.pcolormesh(
            *edges,
            values,
            cmap="viridis",
            shading="flat",
            norm=matplotlib.colors.LogNorm(np.nanmin(values), np.nanmax(values))
            if np.nanmin(values) > 0
            else None,
        )
        fig.colorbar(mesh, ax=ax, fraction=0.046, pad=0.02)
        ax.set_title(f"{title}\nat the configured overall scale", fontsize=8.5, loc="left")


def _draw_plausibility(
    fig: Figure, ax: Axes, table: pd.DataFrame, edges: _Edges, bound_m: float
) -> None:
    """Draw the share of simulations whose COP would leave the feet (bound ``bound_m``, m)."""
    share = _grid(table, "n_implausible") / _grid(table, "n_sims")
    mesh = ax.pcolormesh(*edges, 100 * share, cmap="magma_r", vmin=0, shading="flat")
    fig.colorbar(mesh, ax=ax, fraction=0.046, pad=0.02)
    ax.set_title(
        f"% of simulations whose COP would leave the feet\n(RMS or expected peak > "
        f"{1e3 * bound_m:.0f} mm)",
        fontsize=8.5,
        loc="left",
    )


def _draw_marks(ax: Axes, marks: pd.DataFrame) -> None:
    """Mark the configured mix (star) and the cohort's groups (labelled circles)."""
    for _, m in marks.iterrows():
        style, size = _MARK_STYLE["configured" if m["mark"] == "configured" else "cohort"]
        ax.plot(
            m["rho21"],
            m["rho32"],
            style,
            ms=size,
            mfc="white" if style == "o" else "k",
            mec="k",
            mew=1.2,
            zorder=5,
        )
        if m["mark"] != "configured":
            ax.annotate(
                m["mark"].removeprefix("cohort "),
                (m["rho21"], m["rho32"]),
                xytext=(5, 4),
                textcoords="offset points",
                fontsize=7,
            )


def _draw_legend(ax: Axes) -> None:
    """Draw the legend panel: the two colours and the two marks."""
    ax.axis("off")
    handles = [
        matplotlib.patches.Patch(color="#1b9e77", label="claim holds"),
        matplotlib.patches.Patch(color="#d9d9d9", label="claim does not hold"),
        matplotlib.lines.Line2D(
            [], [], marker="*", ls="", mfc="k", mec="k", ms=12, label="configured noise mix"
        ),
        matplotlib.lines.Line2D(
            [],
            [],
            marker="o",
            ls="",
            mfc="white",
            mec="k",
            ms=8,
            label="synthetic cohort group (geometric mean)",
        ),
    ]
    ax.legend(handles=handles, loc="center", frameon=False, fontsize=9)


def _format_axes(axes: np.ndarray) -> None:
    """Log axes with decade ticks only; axis labels on the outer row and column."""
    for ax in axes.ravel():
        ax.set_xscale("log")
        ax.set_yscale("log")
        # decade ticks only: the minor ticks of 16 shared log axes were more than half
        # of the figure's drawing time, and the cells are a decade apart or less
        ax.xaxis.set_minor_locator(NullLocator())
        ax.yaxis.set_minor_locator(NullLocator())
    for ax in axes[-1]:
        ax.set_xlabel("σ2/σ1: motor / sensory noise (N m/rad)", fontsize=8)
    for ax in axes[:, 0]:
        ax.set_ylabel("σ3/σ2: neuro-mechanical / motor noise", fontsize=8)
