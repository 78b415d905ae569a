"""The ids of the simulation claims judged over the noise map.

Studies layer (Masani et al. 2014's simulation study). No imports: the workflow reads
them at parse time, to hand each rule the entries of the claims spec that it judges.
"""

__all__ = ["CONCLUSIONS", "MAP_CLAIMS"]

MAP_CLAIMS = {
    "masani_fig4_r_disp": "r_disp",
    "masani_fig4_r_vel": "r_vel",
    "masani_fig4_r_acc": "r_acc",
    "masani_fig4_p": "p_max",
    "masani_fig4_acc_beats_vel": "acc_beats_vel",
    "masani_fig5_friedman": "friedman_p",
    "masani_fig5_order": "order",
    "masani_fig5_all_pairs": "strict",
    "masani_fig5_kd_dominant": "largest_median",
    "masani_fig5c_top_two": "top_two",
}
"""The simulation claims judged at every mix (claim id of the claims spec -> column of
:func:`mix_verdicts`); their paper values and criteria come from the claims spec."""

CONCLUSIONS = (
    "masani_fig4_p",
    "masani_fig4_acc_beats_vel",
    "masani_fig5_friedman",
    "masani_fig5_all_pairs",
    "masani_fig5_kd_dominant",
    "masani_fig5c_top_two",
)
"""The claims that are the paper's qualitative conclusions (COP velocity follows COM
acceleration more than COM velocity; the terms differ, every pair of them, and the Kd
term is the largest; dTQ/dt follows the B and Kd terms most), as opposed to its numbers
(the three r values within 0.03, the full term order)."""
