"""Sway measures of the simulated loop and the analyses of Masani et al. 2014, Figs. 4-5.

From the per-simulation RMS values (:func:`quietstance.simulate.mix_rms`):

* Fig. 4: Pearson r over all simulations of COM vs COP displacement, COP velocity vs
  COM velocity and COP velocity vs COM acceleration;
* Fig. 5B: each term's contribution to the torque derivative of Eq. (4'),
  RMS(d/dt channel) / RMS(dTQ/dt), compared by a Friedman test and Wilcoxon signed-rank
  tests with Bonferroni correction; Fig. 5C: r of RMS(dTQ/dt) with each term's RMS;
* the sensitivity of the two conclusions -- r(COP vel, COM acc) > r(COP vel, COM vel)
  and the Kd term dominating -- to the noise amplitudes, computed exactly from the same
  simulations.
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence

import numpy as np
import pandas as pd

from .simulate import mix_rms
from .stats import contributions, correlations, dominance_order, friedman, pairwise_wilcoxon

__all__ = ["FIG4_PAIRS", "TERMS", "fig4", "fig5", "sensitivity"]

FIG4_PAIRS = [
    ("COM disp - COP disp", "com_disp_rms_mm", "cop_disp_rms_mm"),
    ("COP vel - COM vel", "com_vel_rms_mm_s", "cop_vel_rms_mm_s"),
    ("COP vel - COM acc", "com_acc_rms_mm_s2", "cop_vel_rms_mm_s"),
]
#: the five terms of Eq. (4'), in the paper's order, and their RMS columns
TERMS = {
    "Kp": "kp_term_rms_nm_s",
    "Ki": "ki_term_rms_nm_s",
    "Kd": "kd_term_rms_nm_s",
    "K": "k_term_rms_nm_s",
    "B": "b_term_rms_nm_s",
}
TOTAL = "torque_deriv_rms_nm_s"


def fig4(rms: pd.DataFrame) -> pd.DataFrame:
    """Fig. 4 correlations over all simulations (see :func:`quietstance.stats.correlations`)."""
    return correlations(rms, FIG4_PAIRS)


def fig5(rms: pd.DataFrame, alpha: float) -> dict[str, pd.DataFrame]:
    """Fig. 5B and 5C: contributions, Friedman, Wilcoxon-Bonferroni, order, correlations.

    Returns a dict of tables: ``contributions`` (long: sim_id, term, contribution),
    ``friedman`` (one row), ``wilcoxon`` (one row per pair, Bonferroni at ``alpha``),
    ``order`` (one row: the terms by median contribution, whether every pair differs in
    that order, and whether the first is significantly above every other) and
    ``correlations`` (r of RMS(dTQ/dt) with each term's RMS).
    """
    wide = contributions(rms, TERMS, TOTAL)
    long = wide.assign(sim_id=rms["sim_id"].to_numpy()).melt(
        id_vars="sim_id", var_name="term", value_name="contribution"
    )
    fr = pd.DataFrame([friedman(wide)])
    pairs = pairwise_wilcoxon(wide, alpha)
    order, strict, top = dominance_order(wide, pairs)
    medians = wide.median()
    order_table = pd.DataFrame(
        [
            {
                "order": " > ".join(order),
                "strict": strict,
                "largest_median": order[0],
                "dominant_significant": top,
                **{f"median_{t}": float(medians[t]) for t in TERMS},
            }
        ]
    )
    corr = correlations(rms, [(f"dTQ - {t}", col, TOTAL) for t, col in TERMS.items()])
    return {
        "contributions": long,
        "friedman": fr,
        "wilcoxon": pairs,
        "order": order_table,
        "correlations": corr,
    }


def sensitivity(
    covariances: pd.DataFrame, sd: Sequence[float], scales: Sequence[float], alpha: float
) -> pd.DataFrame:
    """The two conclusions under every mix of noise SDs sd * (s1, s2, s3), s_i in scales.

    One row per mix: the scale factors and SDs, r(COP vel, COM vel), r(COP vel, COM acc),
    ``acc_beats_vel``, the median COM displacement and COP velocity RMS (mm, mm/s), the
    term order by median contribution, whether Kd has the largest median, whether Kd
    dominates (significantly above every other term, Wilcoxon-Bonferroni at ``alpha``)
    and whether the full order is strict (every pair different).
    """
    rows = []
    sd = np.asarray(sd, dtype=float)
    for combo in itertools.product(scales, repeat=3):
        mix = sd * np.asarray(combo, dtype=float)
        rms = mix_rms(covariances, mix)
        corr = fig4(rms).set_index("pair")["r"]
        wide = contributions(rms, TERMS, TOTAL)
        order, strict, top = dominance_order(wide, pairwise_wilcoxon(wide, alpha))
        rows.append(
            {
                "scale_n1": combo[0],
                "scale_n2": combo[1],
                "scale_n3": combo[2],
                "sd_n1_rad": mix[0],
                "sd_n2_nm": mix[1],
                "sd_n3_nm": mix[2],
                "r_copvel_comvel": float(corr["COP vel - COM vel"]),
                "r_copvel_comacc": float(corr["COP vel - COM acc"]),
                "acc_beats_vel": bool(corr["COP vel - COM acc"] > corr["COP vel - COM vel"]),
                "median_com_disp_rms_mm": float(rms["com_disp_rms_mm"].median()),
                "median_cop_vel_rms_mm_s": float(rms["cop_vel_rms_mm_s"].median()),
                "order": " > ".join(order),
                "kd_largest_median": order[0] == "Kd",
                "kd_dominant": order[0] == "Kd" and top,
                "order_strict": strict,
            }
        )
    return pd.DataFrame(rows)
