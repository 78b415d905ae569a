"""The figure of the HBEDB's ML fits: estimates with 95 % intervals over m g h.

Studies layer: imports :mod:`quietstance.plotting` (Matplotlib) and pandas; draws from
:func:`~.realdata_ml.fit_hbedb_ml`'s table only and returns a ``Figure``.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import pandas as pd
from matplotlib.figure import Figure

from ...plotting import plt

__all__ = ["ML_PANELS", "plot_realdata_ml"]

ML_PANELS = [
    ("stiffness", "k", "K / (m g h)"),
    ("stiffness", "kp", "Kp / (m g h)"),
    ("stiffness", "k+kp", "(K + Kp) / (m g h)"),
    ("damping", "b", "B / (m g h) (s)"),
    ("damping", "kd", "Kd / (m g h) (s)"),
    ("damping", "b+kd", "(B + Kd) / (m g h) (s)"),
]
"""The panels: (kind of the published values drawn, quantity, axis label)."""

_CONDITIONS = {
    ("Open", "Firm"): "#1f77b4",
    ("Closed", "Firm"): "#d62728",
    ("Open", "Foam"): "#2ca02c",
    ("Closed", "Foam"): "#9467bd",
}
_SIGNALS = {"torque": ("o", True), "lean": ("s", False)}
_REFERENCE_STYLES = [":", "--", "-.", (0, (6, 2, 1, 2, 1, 2))]
"""One line style per published value, in the references' order (named in the legend)."""


def plot_realdata_ml(
    table: pd.DataFrame,
    references: Sequence[Mapping[str, object]],
    *,
    reading: str = "population",
) -> Figure:
    """Draw each subject's ML stiffnesses and dampings over m g h, per condition and signal.

    Parameters
    ----------
    table : DataFrame
        :func:`~.realdata_ml.fit_hbedb_ml`'s rows (the pooled fits of ``reading``).
    references : sequence of mapping
        Published values: ``kind`` ("stiffness" or "damping"), ``value`` (over m g h)
        and ``source``, drawn as lines on the panels of their kind, one style each, the
        sources named in the figure's legend (no label inside a panel, where close
        values would overlap).
    reading : str, default "population"
        The reading drawn.

    Returns
    -------
    matplotlib.figure.Figure
        Six panels (:data:`ML_PANELS`): per subject, one point per condition (colour)
        and signal (filled: torque, open: lean) with its 95 % interval; a quantity not
        identifiable in a fit is a grey cross at the panel's foot, with no estimate.

    Examples
    --------
    >>> t = pd.DataFrame([dict(subject="1", group="Young", vision="Open", surface="Firm",
    ...                        signal="torque", reading="population", fit="pooled",
    ...                        quantity=q, status="identified", normalised_estimate=1.2,
    ...                        normalised_ci_low=1.0, normalised_ci_high=1.4)
    ...                   for q in ("k", "kp", "k+kp", "b", "kd", "b+kd")])
    >>> refs = [{"kind": "stiffness", "value": 1.0, "source": "m g h"}]
    >>> len(plot_realdata_ml(t, refs).axes)
    6
    """
    pooled = table[(table["fit"] == "pooled") & (table["reading"] == reading)]
    subjects = sorted(pooled["subject"].astype(str).unique(), key=lambda s: (len(s), s))
    groups = pooled.drop_duplicates("subject").set_index("subject")["group"]
    keys = [(c, s) for c in _CONDITIONS for s in _SIGNALS]
    width = 0.8 / len(keys)
    fig, axes = plt.subplots(2, 3, figsize=(13, 7.6), sharex=True)
    styles = {
        str(r["source"]): _REFERENCE_STYLES[i % len(_REFERENCE_STYLES)]
        for i, r in enumerate(references)
    }
    for ax, (kind, quantity, label) in zip(axes.flat, ML_PANELS, strict=True):
        sub = pooled[pooled["quantity"] == quantity]
        n_no = 0
        for j, ((vision, surface), signal) in enumerate(keys):
            rows = sub[(sub["vision"] == vision) & (sub["surface"] == surface)]
            rows = rows[rows["signal"] == signal].set_index("subject")
            marker, filled = _SIGNALS[signal]
            color = _CONDITIONS[(vision, surface)]
            for i, s in enumerate(subjects):
                if s not in rows.index:
                    continue
                r = rows.loc[s]
                x = i - 0.4 + (j + 0.5) * width
                if r["status"] != "identified":
                    n_no += 1
                    ax.plot(x, 0.02, "x", color="0.6", ms=3, transform=ax.get_xaxis_transform())
                    continue
                y = float(r["normalised_estimate"])
                err = [[y - float(r["normalised_ci_low"])], [float(r["normalised_ci_high"]) - y]]
                ax.errorbar(
                    x,
                    y,
                    yerr=err,
                    fmt=marker,
                    color=color,
                    ms=4,
                    lw=0.8,
                    mfc=color if filled else "white",
                )
        for ref in references:  # each value's own line style, named in the legend
            if ref["kind"] == kind:
                ax.axhline(float(ref["value"]), lw=1, color="0.35", ls=styles[str(ref["source"])])
        ax.set_ylabel(label, fontsize=8)
        ax.set_title(f"{quantity}: {n_no} fit(s) not identifiable (x)", fontsize=8, loc="left")
        ax.grid(alpha=0.25, lw=0.5)
        ax.set_xticks(range(len(subjects)), [f"{s}\n{groups[s]}" for s in subjects], fontsize=7)
    handles = [
        plt.Line2D([], [], color=c, marker="o", ls="", label=f"eyes {v.lower()}, {s.lower()}")
        for (v, s), c in _CONDITIONS.items()
    ]
    handles += [
        plt.Line2D(
            [], [], color="k", marker=m, ls="", mfc="k" if f else "white", label=f"{sig} reading"
        )
        for sig, (m, f) in _SIGNALS.items()
    ]
    fig.legend(
        handles=handles, loc="lower center", bbox_to_anchor=(0.5, 0.05), ncol=6, fontsize=7,
        frameon=False,
    )  # fmt: skip
    lines = [
        plt.Line2D([], [], color="0.35", lw=1, ls=style, label=source)
        for source, style in styles.items()
    ]
    if lines:
        fig.legend(handles=lines, loc="lower center", ncol=2, fontsize=7, frameon=False)
    fig.suptitle(
        f"HBEDB, ML ({reading} reading): per subject and condition, trials pooled", fontsize=9
    )
    fig.tight_layout(rect=(0, 0.1, 1, 0.97))
    return fig
