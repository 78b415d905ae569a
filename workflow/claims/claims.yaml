# Every number and statement of ../shared/TARGETS.md, with where our value comes from and
# the criterion that judges it (see quietstance.claims). The paper's values judge; no
# code reads them to produce a result. Entries without `ours` are studies not built yet.
# The `reason` is shown when a claim is not reproduced.

# ----------------------------------------------------------------- Lee et al., scalar
- id: lee_ols_zero_bias_at_a0
  paper: Lee et al.
  where: Fig. 1
  statement: OLS bias is zero at a = 0 (max |mean error| over sigma_r)
  paper_value: 0.0
  ours: {table: results/lee2021/scalar/tables/fig1_error_summary.csv, select: {estimator: OLS, a: 0.0}, column: mean_error, reduce: max_abs}
  criterion: {tolerance: 0.01}
- id: lee_ols_bias_grows_with_sigma_r
  paper: Lee et al.
  where: Fig. 1, Eq. (17)
  statement: OLS bias (max |mean error| over a) grows with sigma_r
  paper_value: true
  ours: {table: results/lee2021/scalar/tables/fig1_error_summary.csv, select: {estimator: OLS}, column: mean_error, reduce: monotonic, by: sigma_r, within: max_abs, direction: increasing}
  criterion: {equals: true}
- id: lee_ols_large_bias
  paper: Lee et al.
  where: Fig. 1
  statement: OLS bias is large at large |a| (max |mean error| at sigma_r = 1, |a| >= 0.5)
  paper_value: "> 0.1"
  ours: {table: results/lee2021/scalar/tables/fig1_error_summary.csv, select: {estimator: OLS, sigma_r: 1.0, a: {abs_min: 0.5}}, column: mean_error, reduce: max_abs}
  criterion: {above: 0.1}
- id: lee_ols_small_variance
  paper: Lee et al.
  where: Fig. 1
  statement: OLS has a small variance (max SD of the error over a and sigma_r)
  paper_value: "< 0.02"
  ours: {table: results/lee2021/scalar/tables/fig1_error_summary.csv, select: {estimator: OLS}, column: sd_error, reduce: max}
  criterion: {below: 0.02}
- id: lee_cr1_unbiased_large_a
  paper: Lee et al.
  where: Fig. 1, Eq. (18)
  statement: CR(1) is unbiased for large |a| (max |mean error| for |a| >= 0.5)
  paper_value: 0.0
  ours: {table: results/lee2021/scalar/tables/fig1_error_summary.csv, select: {estimator: CR(1), a: {abs_min: 0.5}}, column: mean_error, reduce: max_abs}
  criterion: {tolerance: 0.02}
- id: lee_cr1_imprecise_near_0
  paper: Lee et al.
  where: Fig. 1
  statement: CR(1) is imprecise near a = 0 (min SD of the error at a = 0 over sigma_r)
  paper_value: "> 1"
  ours: {table: results/lee2021/scalar/tables/fig1_error_summary.csv, select: {estimator: CR(1), a: 0.0}, column: sd_error, reduce: min}
  criterion: {above: 1.0}
- id: lee_cr10_accurate_every_a
  paper: Lee et al.
  where: Fig. 1
  statement: CR(10) is accurate at every a (max |mean error| over a and sigma_r)
  paper_value: 0.0
  ours: {table: results/lee2021/scalar/tables/fig1_error_summary.csv, select: {estimator: CR(10)}, column: mean_error, reduce: max_abs}
  criterion: {tolerance: 0.1}
- id: lee_fig2_mean_falls_with_m
  paper: Lee et al.
  where: Fig. 2A
  statement: mean |a_CR(m) - a| (averaged over a) falls monotonically with m
  paper_value: true
  ours: {table: results/lee2021/scalar/tables/fig2_abs_error_summary.csv, select: {panel: A}, column: mean_abs_error, reduce: monotonic, by: m, within: mean, direction: decreasing}
  criterion: {equals: true}
- id: lee_fig2_var_falls_with_m
  paper: Lee et al.
  where: Fig. 2A
  statement: the variance of |a_CR(m) - a| (averaged over a) falls monotonically with m
  paper_value: true
  ours: {table: results/lee2021/scalar/tables/fig2_abs_error_summary.csv, select: {panel: A}, column: var_abs_error, reduce: monotonic, by: m, within: mean, direction: decreasing}
  criterion: {equals: true}
- id: lee_fig2_mean_falls_with_nt
  paper: Lee et al.
  where: Fig. 2B
  statement: mean |a_CR(m) - a| (averaged over a) falls monotonically with n_T
  paper_value: true
  ours: {table: results/lee2021/scalar/tables/fig2_abs_error_summary.csv, select: {panel: B}, column: mean_abs_error, reduce: monotonic, by: n_trials, within: mean, direction: decreasing}
  criterion: {equals: true}
- id: lee_fig2_var_falls_with_nt
  paper: Lee et al.
  where: Fig. 2B
  statement: the variance of |a_CR(m) - a| (averaged over a) falls monotonically with n_T
  paper_value: true
  ours: {table: results/lee2021/scalar/tables/fig2_abs_error_summary.csv, select: {panel: B}, column: var_abs_error, reduce: monotonic, by: n_trials, within: mean, direction: decreasing}
  criterion: {equals: true}
  reason: at a = 0 the CR(m) error does not shrink with n_T (a ratio of zero-mean autocorrelations), and that a dominates the average

# ------------------------------------------------------------ Lee et al., double pendulum
- id: lee_dip_case1_ols_ea_low_noise
  paper: Lee et al.
  where: Fig. 4 (Case 1)
  statement: "mean e_A,OLS (%) at sigma_e = sigma_eta = 0.01, sigma_v = 0.001"
  paper_value: 284.5
  ours: {table: results/lee2021/dip/tables/cell_means.csv, select: {case: case1, estimator: OLS, error: e_A, sigma_e: 0.01, sigma_v: 0.001}, column: mean_value_pct}
  criterion: {tolerance: 20}
  reason: "the paper's OLS error is larger at the smaller measurement noise, against its own remark that measurement noise degrades estimation; ours grows with sigma_v (see the next claim)"
- id: lee_dip_case1_ols_ea_high_noise
  paper: Lee et al.
  where: Fig. 4 (Case 1)
  statement: "mean e_A,OLS (%) at sigma_e = sigma_eta = 0.01, sigma_v = 0.005"
  paper_value: 86.9
  ours: {table: results/lee2021/dip/tables/cell_means.csv, select: {case: case1, estimator: OLS, error: e_A, sigma_e: 0.01, sigma_v: 0.005}, column: mean_value_pct}
  criterion: {tolerance: 10}
- id: lee_dip_case1_ols_ek_max
  paper: Lee et al.
  where: Fig. 4 (Case 1)
  statement: "largest mean e_K,OLS (%) over the noise grid (about 150 %)"
  paper_value: 150
  ours: {table: results/lee2021/dip/tables/cell_means.csv, select: {case: case1, estimator: OLS, error: e_K}, column: mean_value_pct, reduce: max}
  criterion: {tolerance: 25}
- id: lee_dip_case1_cr_ea
  paper: Lee et al.
  where: Fig. 4 (Case 1)
  statement: "CR: mean e_A (%) over all conditions (about 10 %)"
  paper_value: 10
  ours: {table: results/lee2021/dip/tables/summary.csv, select: {case: case1, estimator: CR(10), error: e_A}, column: mean_value_pct}
  criterion: {tolerance: 3}
- id: lee_dip_case1_cr_ea_sd
  paper: Lee et al.
  where: Fig. 4 (Case 1)
  statement: "CR: SD of e_A (%) over all conditions (about 9 %)"
  paper_value: 9
  ours: {table: results/lee2021/dip/tables/summary.csv, select: {case: case1, estimator: CR(10), error: e_A}, column: sd_value_pct}
  criterion: {tolerance: 3}
- id: lee_dip_case1_cr_ek
  paper: Lee et al.
  where: Fig. 4 (Case 1)
  statement: "CR: mean e_K (%) over all conditions (about 11 %)"
  paper_value: 11
  ours: {table: results/lee2021/dip/tables/summary.csv, select: {case: case1, estimator: CR(10), error: e_K}, column: mean_value_pct}
  criterion: {tolerance: 3}
- id: lee_dip_case1_cr_ek_sd
  paper: Lee et al.
  where: Fig. 4 (Case 1)
  statement: "CR: SD of e_K (%) over all conditions (about 10 %)"
  paper_value: 10
  ours: {table: results/lee2021/dip/tables/summary.csv, select: {case: case1, estimator: CR(10), error: e_K}, column: sd_value_pct}
  criterion: {tolerance: 3}
- id: lee_dip_case2_ols_ek_max
  paper: Lee et al.
  where: Fig. 5 (Case 2)
  statement: "largest mean e_K,OLS (%) over the noise grid (above 400 %)"
  paper_value: "> 400"
  ours: {table: results/lee2021/dip/tables/cell_means.csv, select: {case: case2, estimator: OLS, error: e_K}, column: mean_value_pct, reduce: max}
  criterion: {above: 400}
  reason: "ours peaks at the same corner (smallest sigma_e, largest sigma_v) but lower; the paper's value depends on its ten noise draws and its exact grid, which it does not list"
- id: lee_dip_case2_cr_ea
  paper: Lee et al.
  where: Fig. 5 (Case 2)
  statement: "CR: mean e_A (%) over all conditions (about 10 %)"
  paper_value: 10
  ours: {table: results/lee2021/dip/tables/summary.csv, select: {case: case2, estimator: CR(10), error: e_A}, column: mean_value_pct}
  criterion: {tolerance: 3}
- id: lee_dip_case2_cr_ea_sd
  paper: Lee et al.
  where: Fig. 5 (Case 2)
  statement: "CR: SD of e_A (%) over all conditions (about 7 %)"
  paper_value: 7
  ours: {table: results/lee2021/dip/tables/summary.csv, select: {case: case2, estimator: CR(10), error: e_A}, column: sd_value_pct}
  criterion: {tolerance: 3}
- id: lee_dip_case2_cr_ek
  paper: Lee et al.
  where: Fig. 5 (Case 2)
  statement: "CR: mean e_K (%) over all conditions (about 9 %)"
  paper_value: 9
  ours: {table: results/lee2021/dip/tables/summary.csv, select: {case: case2, estimator: CR(10), error: e_K}, column: mean_value_pct}
  criterion: {tolerance: 3}
- id: lee_dip_case2_cr_ek_sd
  paper: Lee et al.
  where: Fig. 5 (Case 2)
  statement: "CR: SD of e_K (%) over all conditions (about 6 %)"
  paper_value: 6
  ours: {table: results/lee2021/dip/tables/summary.csv, select: {case: case2, estimator: CR(10), error: e_K}, column: sd_value_pct}
  criterion: {tolerance: 3}

# ------------------------------------------------------------ Masani et al., simulation
- id: masani_sim_count
  paper: Masani et al.
  where: Section 3.2
  statement: simulations of 150 s in total
  paper_value: 1782
  ours: {table: results/masani2014/simulation/tables/simulation_plan.csv, reduce: count}
  criterion: {tolerance: 0}
  reason: "our screen accepts 572 configurations (upper gain-margin reading) x 3 noise settings; the paper does not say how it combined the noise levels or read the gain margin"
- id: masani_range_kp
  paper: Masani et al.
  where: Appendix 2
  statement: accepted Kp range (N m/rad)
  paper_value: "0-500"
  ours: {table: results/masani2014/simulation/tables/screening_ranges.csv, select: {verdict: accepted_upper, gain: kp}, column: [min_accepted, max_accepted], reduce: range}
  criterion: {equals: "0-500"}
- id: masani_range_kd
  paper: Masani et al.
  where: Appendix 2
  statement: accepted Kd range (N m s/rad)
  paper_value: "100-300"
  ours: {table: results/masani2014/simulation/tables/screening_ranges.csv, select: {verdict: accepted_upper, gain: kd}, column: [min_accepted, max_accepted], reduce: range}
  criterion: {equals: "100-300"}
- id: masani_range_ki
  paper: Masani et al.
  where: Appendix 2
  statement: accepted Ki range (N m/(rad s))
  paper_value: "100-300"
  ours: {table: results/masani2014/simulation/tables/screening_ranges.csv, select: {verdict: accepted_upper, gain: ki}, column: [min_accepted, max_accepted], reduce: range}
  criterion: {equals: "100-300"}
  reason: "our screen accepts loops without integral action (Ki = 0) that meet both margins; so does the 'both' reading"
- id: masani_range_k
  paper: Masani et al.
  where: Appendix 2
  statement: accepted K range (N m/rad)
  paper_value: "100-1000"
  ours: {table: results/masani2014/simulation/tables/screening_ranges.csv, select: {verdict: accepted_upper, gain: k}, column: [min_accepted, max_accepted], reduce: range}
  criterion: {equals: "100-1000"}
  reason: "under the 'upper' reading a loop with K = 0 and Kp > m g h passes (its lower gain margin is not checked); the 'both' reading gives 100-1000"
- id: masani_range_k_both
  paper: Masani et al.
  where: Appendix 2
  statement: accepted K range (N m/rad) under the 'both' gain-margin reading
  paper_value: "100-1000"
  ours: {table: results/masani2014/simulation/tables/screening_ranges.csv, select: {verdict: accepted_both, gain: k}, column: [min_accepted, max_accepted], reduce: range}
  criterion: {equals: "100-1000"}
- id: masani_range_ki_both
  paper: Masani et al.
  where: Appendix 2
  statement: accepted Ki range (N m/(rad s)) under the 'both' gain-margin reading
  paper_value: "100-300"
  ours: {table: results/masani2014/simulation/tables/screening_ranges.csv, select: {verdict: accepted_both, gain: ki}, column: [min_accepted, max_accepted], reduce: range}
  criterion: {equals: "100-300"}
  reason: "loops without integral action (Ki = 0) meet both margins in our exact screen"
- id: masani_range_wn
  paper: Masani et al.
  where: Appendix 2
  statement: accepted 1/wn range (s)
  paper_value: "0.1-0.2"
  ours: {table: results/masani2014/simulation/tables/screening_ranges.csv, select: {verdict: accepted_upper, gain: inv_omega_n}, column: [min_accepted, max_accepted], reduce: range}
  criterion: {equals: "0.1-0.2"}
- id: masani_fig4_r_disp
  paper: Masani et al.
  where: Fig. 4A
  statement: r(COM displacement, COP displacement) over all simulations
  paper_value: 0.952
  ours: {table: results/masani2014/simulation/tables/fig4_correlations.csv, select: {pair: COM disp - COP disp}, column: r}
  criterion: {tolerance: 0.03}
  reason: "a few nearly marginal accepted loops sway by up to 0.3 m and dominate r; the paper gives no noise amplitudes"
- id: masani_fig4_r_vel
  paper: Masani et al.
  where: Fig. 4B
  statement: r(COP velocity, COM velocity) over all simulations
  paper_value: 0.799
  ours: {table: results/masani2014/simulation/tables/fig4_correlations.csv, select: {pair: COP vel - COM vel}, column: r}
  criterion: {tolerance: 0.03}
  reason: "r depends on the noise amplitudes, which the paper does not give (-0.05 to 0.93 across our 27 mixes, sensitivity.csv)"
- id: masani_fig4_r_acc
  paper: Masani et al.
  where: Fig. 4C
  statement: r(COP velocity, COM acceleration) over all simulations
  paper_value: 0.985
  ours: {table: results/masani2014/simulation/tables/fig4_correlations.csv, select: {pair: COP vel - COM acc}, column: r}
  criterion: {tolerance: 0.03}
- id: masani_fig4_p
  paper: Masani et al.
  where: Fig. 4
  statement: all three correlations significant (largest p)
  paper_value: "< 0.001"
  ours: {table: results/masani2014/simulation/tables/fig4_correlations.csv, column: p, reduce: max}
  criterion: {below: 0.001}
- id: masani_fig4_acc_beats_vel
  paper: Masani et al.
  where: Fig. 4B-C
  statement: COP velocity correlates more with COM acceleration than with COM velocity (configured noise)
  paper_value: true
  ours: {table: results/masani2014/simulation/tables/sensitivity.csv, select: {scale_n1: 1.0, scale_n2: 1.0, scale_n3: 1.0}, column: acc_beats_vel}
  criterion: {equals: true}
- id: masani_fig5_friedman
  paper: Masani et al.
  where: Fig. 5B
  statement: Friedman test across the five terms
  paper_value: "< 0.0001"
  ours: {table: results/masani2014/simulation/tables/fig5_friedman.csv, column: p}
  criterion: {below: 0.0001}
- id: masani_fig5_order
  paper: Masani et al.
  where: Fig. 5B
  statement: order of the terms' contributions
  paper_value: Kd > K > Ki > Kp > B
  ours: {table: results/masani2014/simulation/tables/fig5_order.csv, column: order}
  criterion: {equals: Kd > K > Ki > Kp > B}
  reason: "Kd and K, and Kp and Ki, swap or tie with the noise mix (sensitivity.csv); the paper gives no noise amplitudes"
- id: masani_fig5_all_pairs
  paper: Masani et al.
  where: Fig. 5B
  statement: every pair of terms differs (Wilcoxon, Bonferroni)
  paper_value: true
  ours: {table: results/masani2014/simulation/tables/fig5_order.csv, column: strict}
  criterion: {equals: true}
  reason: "Kd and K do not differ significantly at the configured noise (fig5_wilcoxon.csv)"
- id: masani_fig5_kd_dominant
  paper: Masani et al.
  where: Fig. 5B
  statement: the Kd term has the largest contribution
  paper_value: Kd
  ours: {table: results/masani2014/simulation/tables/fig5_order.csv, column: largest_median}
  criterion: {equals: Kd}
- id: masani_fig5c_top_two
  paper: Masani et al.
  where: Fig. 5C
  statement: the two terms most correlated with the torque derivative
  paper_value: "dTQ - B, dTQ - Kd"
  ours: {table: results/masani2014/simulation/tables/fig5_correlations.csv, column: r, reduce: top_k, k: 2, label: pair}
  criterion: {equals: "dTQ - B, dTQ - Kd"}

# ------------------------------------ Masani et al., simulation: noise mixes and sway
- id: masani_sim_map_all_hold_area
  paper: Masani et al.
  where: Figs. 4-5 (noise map)
  statement: share of the noise-mix map (sigma2/sigma1 x sigma3/sigma2, 4 x 4 decades) where all ten simulation claims hold
  paper_value: "> 0"
  ours: {table: results/masani2014/simulation/tables/noise_map.csv, column: holds_all, reduce: mean}
  criterion: {above: 0}
  reason: "no mix reproduces the paper's full term order Kd > K > Ki > Kp > B: the Ki term's median passes the Kp term's only where the K term's passes the Kd term's (noise_map.csv); and the three r values are within 0.03 of the paper's in no common region (figures/noise_map.png)"
- id: masani_sim_map_configured_inside
  paper: Masani et al.
  where: Figs. 4-5 (noise map)
  statement: our configured noise mix lies where all ten simulation claims hold
  paper_value: true
  ours: {table: results/masani2014/simulation/tables/noise_map_marks.csv, select: {mark: configured}, column: holds_all}
  criterion: {equals: true}
  reason: "the all-hold region is empty (the claim above); at our mix four claims fail: Fig. 4A r, Fig. 4B r, the term order and every-pair-differs (noise_map_marks.csv)"
- id: masani_sim_map_conclusions_area
  paper: Masani et al.
  where: Figs. 4-5 (noise map)
  statement: share of the noise-mix map where the paper's qualitative conclusions hold (COP velocity follows COM acceleration more than COM velocity; every pair of terms differs and Kd's is the largest; dTQ/dt follows the B and Kd terms most; p values)
  paper_value: "> 0"
  ours: {table: results/masani2014/simulation/tables/noise_map.csv, column: holds_conclusions, reduce: mean}
  criterion: {above: 0}
- id: masani_sim_map_configured_in_conclusions
  paper: Masani et al.
  where: Figs. 4-5 (noise map)
  statement: our configured noise mix lies where the paper's qualitative conclusions hold
  paper_value: true
  ours: {table: results/masani2014/simulation/tables/noise_map_marks.csv, select: {mark: configured}, column: holds_conclusions}
  criterion: {equals: true}
  reason: "our mix sits on the edge of the every-pair-differs region: the Kd and K terms do not differ significantly there (fig5_wilcoxon.csv)"
- id: masani_sim_implausible_count
  paper: Masani et al.
  where: Section 2.2 (quiet standing)
  statement: accepted simulations whose COP would leave the feet (COP RMS or expected largest excursion beyond masani2014.simulation.plausibility.max_excursion_m, 0.125 m by default) at our noise
  paper_value: 0
  ours: {table: results/masani2014/simulation/tables/plausibility.csv, select: {pendulum: all}, column: n_implausible}
  criterion: {tolerance: 0}
  reason: "nearly marginal accepted loops sway by tens of centimetres (plausibility.csv); the paper kept every loop its Nyquist screen accepted"
- id: masani_fig4_r_disp_plausible
  paper: Masani et al.
  where: Fig. 4A (plausible sway only)
  statement: "r(COM displacement, COP displacement) over the simulations whose COP stays on the feet"
  paper_value: 0.952
  ours: {table: results/masani2014/simulation/tables/sway_settings.csv, select: {setting: plausible only}, column: r_disp}
  criterion: {tolerance: 0.03}
  reason: "leaving out the 105 loops that could not be stood on removes the largest sways but r stays near 0.99: at our noise mix the COM and COP RMS are nearly proportional (the noise map: r falls to 0.95 only where neuro-mechanical noise dominates)"
- id: masani_fig4_r_vel_plausible
  paper: Masani et al.
  where: Fig. 4B (plausible sway only)
  statement: "r(COP velocity, COM velocity) over the simulations whose COP stays on the feet"
  paper_value: 0.799
  ours: {table: results/masani2014/simulation/tables/sway_settings.csv, select: {setting: plausible only}, column: r_vel}
  criterion: {tolerance: 0.03}
  reason: "r depends on the noise mix, which the paper does not give (figures/noise_map.png)"
- id: masani_fig4_r_acc_plausible
  paper: Masani et al.
  where: Fig. 4C (plausible sway only)
  statement: "r(COP velocity, COM acceleration) over the simulations whose COP stays on the feet"
  paper_value: 0.985
  ours: {table: results/masani2014/simulation/tables/sway_settings.csv, select: {setting: plausible only}, column: r_acc}
  criterion: {tolerance: 0.03}
- id: masani_fig4_p_plausible
  paper: Masani et al.
  where: Fig. 4 (plausible sway only)
  statement: "all three correlations significant (largest p), over the simulations whose COP stays on the feet"
  paper_value: "< 0.001"
  ours: {table: results/masani2014/simulation/tables/sway_settings.csv, select: {setting: plausible only}, column: p_max}
  criterion: {below: 0.001}
- id: masani_fig4_acc_beats_vel_plausible
  paper: Masani et al.
  where: Fig. 4B-C (plausible sway only)
  statement: "COP velocity correlates more with COM acceleration than with COM velocity (configured noise), over the simulations whose COP stays on the feet"
  paper_value: true
  ours: {table: results/masani2014/simulation/tables/sway_settings.csv, select: {setting: plausible only}, column: acc_beats_vel}
  criterion: {equals: true}
- id: masani_fig5_friedman_plausible
  paper: Masani et al.
  where: Fig. 5B (plausible sway only)
  statement: "Friedman test across the five terms, over the simulations whose COP stays on the feet"
  paper_value: "< 0.0001"
  ours: {table: results/masani2014/simulation/tables/sway_settings.csv, select: {setting: plausible only}, column: friedman_p}
  criterion: {below: 0.0001}
- id: masani_fig5_order_plausible
  paper: Masani et al.
  where: Fig. 5B (plausible sway only)
  statement: "order of the terms' contributions, over the simulations whose COP stays on the feet"
  paper_value: "Kd > K > Ki > Kp > B"
  ours: {table: results/masani2014/simulation/tables/sway_settings.csv, select: {setting: plausible only}, column: order}
  criterion: {equals: "Kd > K > Ki > Kp > B"}
  reason: "Kp and Ki swap only where K and Kd swap too (noise_map.csv); removing the large sways does not change the order"
- id: masani_fig5_all_pairs_plausible
  paper: Masani et al.
  where: Fig. 5B (plausible sway only)
  statement: "every pair of terms differs (Wilcoxon, Bonferroni), over the simulations whose COP stays on the feet"
  paper_value: true
  ours: {table: results/masani2014/simulation/tables/sway_settings.csv, select: {setting: plausible only}, column: strict}
  criterion: {equals: true}
  reason: "the Kd and K terms still do not differ significantly at our noise mix"
- id: masani_fig5_kd_dominant_plausible
  paper: Masani et al.
  where: Fig. 5B (plausible sway only)
  statement: "the Kd term has the largest contribution, over the simulations whose COP stays on the feet"
  paper_value: Kd
  ours: {table: results/masani2014/simulation/tables/sway_settings.csv, select: {setting: plausible only}, column: largest_median}
  criterion: {equals: Kd}
- id: masani_fig5c_top_two_plausible
  paper: Masani et al.
  where: Fig. 5C (plausible sway only)
  statement: "the two terms most correlated with the torque derivative, over the simulations whose COP stays on the feet"
  paper_value: "dTQ - B, dTQ - Kd"
  ours: {table: results/masani2014/simulation/tables/sway_settings.csv, select: {setting: plausible only}, column: top_two}
  criterion: {equals: "dTQ - B, dTQ - Kd"}

# ------------------------------------------------------------ not built yet
- id: masani_exp_ttest_cop_disp
  paper: Masani et al.
  where: Fig. 2A
  statement: "young vs elderly t-test on the RMS of COP displacement (Student)"
  paper_value: "0.079 (n.s.)"
  ours: {table: results/masani2014/experiment/tables/fig2_ttests.csv, select: {measure: cop_disp_rms_mm}, column: p_student}
  criterion: {above: 0.05}
- id: masani_exp_ttest_com_disp
  paper: Masani et al.
  where: Fig. 2A
  statement: "young vs elderly t-test on the RMS of COM displacement (Student)"
  paper_value: "0.927 (n.s.)"
  ours: {table: results/masani2014/experiment/tables/fig2_ttests.csv, select: {measure: com_disp_rms_mm}, column: p_student}
  criterion: {above: 0.05}
- id: masani_exp_ttest_com_vel
  paper: Masani et al.
  where: Fig. 2A
  statement: "young vs elderly t-test on the RMS of COM velocity (Student)"
  paper_value: "0.104 (n.s.)"
  ours: {table: results/masani2014/experiment/tables/fig2_ttests.csv, select: {measure: com_vel_rms_mm_s}, column: p_student}
  criterion: {above: 0.05}
  reason: "the cohort is synthetic: its group difference (faster torque noise in the elderly) is our input, not measured"
- id: masani_exp_ttest_cop_vel
  paper: Masani et al.
  where: Fig. 2A
  statement: "young vs elderly t-test on the RMS of COP velocity (Student)"
  paper_value: "< 0.0001"
  ours: {table: results/masani2014/experiment/tables/fig2_ttests.csv, select: {measure: cop_vel_rms_mm_s}, column: p_student}
  criterion: {below: 0.0001}
  reason: "the cohort is synthetic: its group difference (faster torque noise in the elderly) is our input, not measured"
- id: masani_exp_ttest_com_acc_f
  paper: Masani et al.
  where: Fig. 2A
  statement: "young vs elderly t-test on the RMS of COMaccf (Student)"
  paper_value: "< 0.0001"
  ours: {table: results/masani2014/experiment/tables/fig2_ttests.csv, select: {measure: com_acc_f_rms_mm_s2}, column: p_student}
  criterion: {below: 0.0001}
  reason: "the cohort is synthetic: its group difference (faster torque noise in the elderly) is our input, not measured"
- id: masani_exp_ttest_com_acc_l
  paper: Masani et al.
  where: Fig. 2A
  statement: "young vs elderly t-test on the RMS of COMaccl (Student)"
  paper_value: "0.002"
  ours: {table: results/masani2014/experiment/tables/fig2_ttests.csv, select: {measure: com_acc_l_rms_mm_s2}, column: p_student}
  criterion: {below: 0.05}
  reason: "the cohort is synthetic: its group difference (faster torque noise in the elderly) is our input, not measured"
- id: masani_exp_r_cop_disp_com_disp
  paper: Masani et al.
  where: Fig. 2B
  statement: "pooled Pearson r of the RMS, COP disp - COM disp"
  paper_value: 0.951
  ours: {table: results/masani2014/experiment/tables/fig2_correlations.csv, select: {pair: COP disp - COM disp}, column: r}
  criterion: {tolerance: 0.05}
  reason: "our COP and COM come from one simulated pendulum per subject with small sensor noise, so they agree more closely than in a lab"
- id: masani_exp_r_cop_vel_com_vel
  paper: Masani et al.
  where: Fig. 2B
  statement: "pooled Pearson r of the RMS, COP vel - COM vel"
  paper_value: 0.717
  ours: {table: results/masani2014/experiment/tables/fig2_correlations.csv, select: {pair: COP vel - COM vel}, column: r}
  criterion: {tolerance: 0.05}
  reason: "in our cohort the group difference (faster torque noise in the elderly) raises COP velocity much more than COM velocity, which weakens their pooled correlation"
- id: masani_exp_r_cop_vel_comaccf
  paper: Masani et al.
  where: Fig. 2B
  statement: "pooled Pearson r of the RMS, COP vel - COMaccf"
  paper_value: 0.9
  ours: {table: results/masani2014/experiment/tables/fig2_correlations.csv, select: {pair: COP vel - COMaccf}, column: r}
  criterion: {tolerance: 0.05}
  reason: "COP velocity and the force-plate acceleration share the fast torque noise of our model more fully than in the paper's subjects"
- id: masani_exp_r_cop_vel_comaccl
  paper: Masani et al.
  where: Fig. 2B
  statement: "pooled Pearson r of the RMS, COP vel - COMaccl"
  paper_value: 0.838
  ours: {table: results/masani2014/experiment/tables/fig2_correlations.csv, select: {pair: COP vel - COMaccl}, column: r}
  criterion: {tolerance: 0.05}
  reason: "our laser noise (10 um) spoils the second derivative less than the paper's did"
- id: masani_exp_r_cop_vel_dcomaccf
  paper: Masani et al.
  where: Fig. 2B
  statement: "pooled Pearson r of the RMS, COP vel - dCOMaccf"
  paper_value: 0.951
  ours: {table: results/masani2014/experiment/tables/fig2_correlations.csv, select: {pair: COP vel - dCOMaccf}, column: r}
  criterion: {tolerance: 0.05}
  reason: "our synthetic cohort and sensors are not the paper's (within 0.03 of it)"
- id: masani_exp_r_cop_vel_dcomaccl
  paper: Masani et al.
  where: Fig. 2B
  statement: "pooled Pearson r of the RMS, COP vel - dCOMaccl"
  paper_value: 0.606
  ours: {table: results/masani2014/experiment/tables/fig2_correlations.csv, select: {pair: COP vel - dCOMaccl}, column: r}
  criterion: {tolerance: 0.05}
  reason: "our laser noise (10 um) spoils the third derivative less than the paper's did"
- id: masani_exp_r_max_p
  paper: Masani et al.
  where: Fig. 2B
  statement: "all six correlations significant (largest p)"
  paper_value: "< 0.001"
  ours: {table: results/masani2014/experiment/tables/fig2_correlations.csv, column: p, reduce: max}
  criterion: {below: 0.001}
  reason: "the COP velocity - COM velocity correlation is weaker in our cohort (see that claim)"
- id: masani_exp_acc_beats_vel
  paper: Masani et al.
  where: Fig. 2B
  statement: "COP velocity correlates more with COM acceleration (COMaccf) than with COM velocity"
  paper_value: COP vel - COMaccf
  ours: {table: results/masani2014/experiment/tables/fig2_correlations.csv, select: {pair: {in: [COP vel - COM vel, COP vel - COMaccf]}}, column: r, reduce: top_k, k: 1, label: pair}
  criterion: {equals: COP vel - COMaccf}
- id: masani_exp_fig3a_r
  paper: Masani et al.
  where: Fig. 3A
  statement: "r of the RMS of both sides, A: Eq. 1, COMaccf"
  paper_value: "> 0.9"
  ours: {table: results/masani2014/experiment/tables/fig3_regressions.csv, select: {pair: "A: Eq. 1, COMaccf"}, column: r}
  criterion: {above: 0.9}
  reason: "the laser noise of our synthetic lab spoils the third derivative less than the paper's did"
- id: masani_exp_fig3b_r
  paper: Masani et al.
  where: Fig. 3B
  statement: "r of the RMS of both sides, B: Eq. 1, COMaccl"
  paper_value: "> 0.9"
  ours: {table: results/masani2014/experiment/tables/fig3_regressions.csv, select: {pair: "B: Eq. 1, COMaccl"}, column: r}
  criterion: {above: 0.9}
  reason: "the laser noise of our synthetic lab spoils the third derivative less than the paper's did"
- id: masani_exp_fig3c_r
  paper: Masani et al.
  where: Fig. 3C
  statement: "r of the RMS of both sides, C: Eq. 2, dCOMaccf"
  paper_value: "0.945"
  ours: {table: results/masani2014/experiment/tables/fig3_regressions.csv, select: {pair: "C: Eq. 2, dCOMaccf"}, column: r}
  criterion: {tolerance: 0.05}
  reason: "the laser noise of our synthetic lab spoils the third derivative less than the paper's did"
- id: masani_exp_fig3d_r
  paper: Masani et al.
  where: Fig. 3D
  statement: "r of the RMS of both sides, D: Eq. 2, dCOMaccl"
  paper_value: "0.501"
  ours: {table: results/masani2014/experiment/tables/fig3_regressions.csv, select: {pair: "D: Eq. 2, dCOMaccl"}, column: r}
  criterion: {tolerance: 0.1}
  reason: "the laser noise of our synthetic lab spoils the third derivative less than the paper's did"
- id: masani_exp_fig3a_identity
  paper: Masani et al.
  where: Fig. 3A
  statement: "A: Eq. 1, COMaccf: the regression line is the identity (slope 1 and intercept 0 within their 95 % CIs)"
  paper_value: true
  ours: {table: results/masani2014/experiment/tables/fig3_regressions.csv, select: {pair: "A: Eq. 1, COMaccf"}, column: identity_in_ci}
  criterion: {equals: True}
- id: masani_exp_fig3b_identity
  paper: Masani et al.
  where: Fig. 3B
  statement: "B: Eq. 1, COMaccl: the regression line is the identity (slope 1 and intercept 0 within their 95 % CIs)"
  paper_value: true
  ours: {table: results/masani2014/experiment/tables/fig3_regressions.csv, select: {pair: "B: Eq. 1, COMaccl"}, column: identity_in_ci}
  criterion: {equals: True}
- id: masani_exp_fig3c_identity
  paper: Masani et al.
  where: Fig. 3C
  statement: "C: Eq. 2, dCOMaccf: the regression line is the identity (slope 1 and intercept 0 within their 95 % CIs)"
  paper_value: false
  ours: {table: results/masani2014/experiment/tables/fig3_regressions.csv, select: {pair: "C: Eq. 2, dCOMaccf"}, column: identity_in_ci}
  criterion: {equals: False}
  reason: "without the paper's anthropometric and differentiation errors on the scale of its lab, our Eq. (2) with the force plate falls on the identity line"
- id: masani_exp_fig3d_identity
  paper: Masani et al.
  where: Fig. 3D
  statement: "D: Eq. 2, dCOMaccl: the regression line is the identity (slope 1 and intercept 0 within their 95 % CIs)"
  paper_value: false
  ours: {table: results/masani2014/experiment/tables/fig3_regressions.csv, select: {pair: "D: Eq. 2, dCOMaccl"}, column: identity_in_ci}
  criterion: {equals: False}

# ------------------------------------------- Masani et al., on real data (the HBEDB)
# Masani et al.'s statements judged on real force-plate recordings (Santos & Duarte
# 2016, the shipped sample's 15 eyes-open firm trials of 5 subjects by default), with
# the COM estimated from the plate; not the paper's subjects.
- id: real_copvel_acc_beats_vel_subjects
  paper: Masani et al. on real data (HBEDB)
  where: Fig. 2B, abstract
  statement: "real data, pooled over subjects: COP velocity correlates more with COM acceleration (f_AP / m) than with COM velocity"
  paper_value: true
  ours: {table: results/realdata/hbedb/tables/central_claim.csv, select: {level: subjects}, column: acc_beats_vel}
  criterion: {equals: true}
  reason: on this sample's few subjects the two r differ by less than their CIs
- id: real_copvel_acc_beats_vel_trials
  paper: Masani et al. on real data (HBEDB)
  where: Fig. 2B, abstract
  statement: "real data, pooled over trials: COP velocity correlates more with COM acceleration than with COM velocity"
  paper_value: true
  ours: {table: results/realdata/hbedb/tables/central_claim.csv, select: {level: trials}, column: acc_beats_vel}
  criterion: {equals: true}
  reason: the trials of one subject are not independent
- id: real_r_copvel_comacc
  paper: Masani et al. on real data (HBEDB)
  where: Fig. 2B
  statement: "real data: r(COP vel, COMaccf) over subjects"
  paper_value: 0.900
  ours: {table: results/realdata/hbedb/tables/fig2_correlations.csv, select: {pair: COP vel - COMaccf}, column: r}
  criterion: {tolerance: 0.1}
  reason: a different cohort (5 subjects of the sample), a different plate and 100 Hz data low-passed at 10 Hz
- id: real_r_copvel_comvel
  paper: Masani et al. on real data (HBEDB)
  where: Fig. 2B
  statement: "real data: r(COP vel, COM vel) over subjects (the COM estimated from the plate)"
  paper_value: 0.717
  ours: {table: results/realdata/hbedb/tables/fig2_correlations.csv, select: {pair: COP vel - COM vel}, column: r}
  criterion: {tolerance: 0.1}
  reason: a different cohort, and the COM estimated from the COP rather than measured by a laser
- id: real_r_copdisp_comdisp
  paper: Masani et al. on real data (HBEDB)
  where: Fig. 2B
  statement: "real data: r(COP disp, COM disp) over subjects"
  paper_value: 0.951
  ours: {table: results/realdata/hbedb/tables/fig2_correlations.csv, select: {pair: COP disp - COM disp}, column: r}
  criterion: {tolerance: 0.05}
  reason: the COM is the COP low-passed, so this r is high by construction
- id: real_r_copvel_dcomacc
  paper: Masani et al. on real data (HBEDB)
  where: Fig. 2B
  statement: "real data: r(COP vel, dCOMaccf) over subjects"
  paper_value: 0.951
  ours: {table: results/realdata/hbedb/tables/fig2_correlations.csv, select: {pair: COP vel - dCOMaccf}, column: r}
  criterion: {tolerance: 0.1}
  reason: "in these trials the derivative of f_AP / m has half its power above 2-6 Hz, beyond the sway band, so its RMS follows force noise and tremor rather than sway; and with 5 subjects the 95 % CI of r spans most of [-1, 1]"

# ------------------------------ Identification (ours): the maximum-likelihood fit's targets
# Issue 22's targets for the spectral maximum-likelihood (Whittle) fit of the whole loop,
# judged on the synthetic cohort (results/identification/tables/ml_summary.csv: per
# design, fit and quantity, over subjects). The issue's numbers judge; the config's
# identification.ml.targets, which ml_targets.csv reads, may differ from them.
- id: ident_ml_k_plus_kp_cohort_population
  paper: Identification (ours)
  where: issue 22, point 4
  statement: "ML's median |error| of K + Kp over the cohort, under its coloured noise with tau and 1/wn held at the population's (5 x 300 s, anthropometric body; OLS and IV were at 28-31 %)"
  paper_value: "<= 5 %"
  ours: {table: results/identification/tables/ml_summary.csv, select: {design: cohort, fit: 5x300_population, quantity: k_plus_kp}, column: ml_median_abs_error_pct}
  criterion: {below: 5.0}
- id: ident_ml_spread_within_bound
  paper: Identification (ours)
  where: issue 22, point 4
  statement: "the largest ratio of ML's error spread over subjects to its Cramer-Rao bound, SD(estimate - true) / RMS(bound), over every design, fit and quantity whose bound is below 30 %"
  paper_value: "<= 1.5"
  ours: {table: results/identification/tables/ml_summary.csv, select: {identifiable: true}, column: spread_to_crlb, reduce: max}
  criterion: {below: 1.5}
  reason: "met in every calibration cell (next claim) and every population and HBEDB-like cell but one: Ki under the coloured noise with 1/wn held at the population's, whose spread is two subjects' (errors of 5 and 3 bounds, their own SEs 3 and 10 times their bounds, so their intervals cover). Those fits' bound includes what their inputs miss by (identification.ml.inputs: 1/wn's population spread, the anthropometric body's errors); taken as exact (the earlier reading) the white design's torque-noise level spread 11 bounds"
- id: ident_ml_spread_within_bound_calibration
  paper: Identification (ours)
  where: issue 22, point 4
  statement: "the same largest spread-to-bound ratio over the calibration fits only (5 x 300 s, tau and 1/wn held at each subject's own, the true body)"
  paper_value: "<= 1.5"
  ours: {table: results/identification/tables/ml_summary.csv, select: {identifiable: true, hold: truth}, column: spread_to_crlb, reduce: max}
  criterion: {below: 1.5}
- id: ident_ml_coverage_low
  paper: Identification (ours)
  where: issue 22, point 4
  statement: "the lowest coverage of ML's 95 % intervals over subjects, over every design, fit and quantity whose bound is below 30 %"
  paper_value: ">= 0.90"
  ours: {table: results/identification/tables/ml_summary.csv, select: {identifiable: true}, column: coverage, reduce: min}
  criterion: {above: 0.90}
  reason: "Ki (white noise, its lowest periodogram ordinate biases it by -0.5 SE: 0.90 over 400 draws, bench/whittle_calibration.py) and the sensor noise's SD cover 0.88 of 50 (exact 95 % interval [0.76, 0.95]); with the population's inputs taken as exact (identification.ml.inputs: exact) the torque-noise level covered 0.14 and K + Kp 0.52, now 0.98 and 1.00 (0.94-0.95 over 400 people, bench/whittle_input_calibration.py)"
- id: ident_ml_coverage_high
  paper: Identification (ours)
  where: issue 22, point 4
  statement: "the highest coverage of ML's 95 % intervals over subjects, over every design, fit and quantity whose bound is below 30 %"
  paper_value: "<= 0.98"
  ours: {table: results/identification/tables/ml_summary.csv, select: {identifiable: true}, column: coverage, reduce: max}
  criterion: {below: 0.98}
  reason: "over-coverage (1.00 of 50, exact interval [0.93, 1.00]) where B >= 0 binds: a Wald interval then loses its miss on one side, covering about 0.975 (K, Kd, B + Kd 0.97-0.98 +- 0.01 over 400 draws under white noise, bench/whittle_calibration.py); under the coloured noise Kd covers 1.00 over 300 draws, B being unidentified and held at 0 in most fits. The population fits, their intervals widened by their inputs' uncertainty, cover 1.00 over the cohort's 50 bodies, which miss the regression by less than the population's SDs (m g h 1.87 % for 2.24 %), and 0.94-0.95 over 400 people"

# --------------------------------- COP measures (ours): the two published references
# Issue 23's references, judged on the shipped HBEDB sample's 60 trials
# (results/realdata/hbedb/tables/measure_references.csv: per reference, family and
# measure, the largest relative deviation over the trials). The HBEDB authors' own
# per-trial results (BDSinfoCOP.txt) and the output of Quijoux et al. 2021's code
# (quijoux2021_features.csv) judge; no code reads them to make a measure.
- id: posture_hbedb_copvelo
  paper: COP measures (ours)
  where: issue 23, point 2; Santos & Duarte 2016 (BDSinfoCOP.txt)
  statement: "hbedb convention: the largest relative deviation of the mean COP speed from the HBEDB authors' COPvelo over the sample's trials"
  paper_value: "<= 1e-9"
  ours: {table: results/realdata/hbedb/tables/measure_references.csv, select: {reference_column: COPvelo}, column: max_relative_deviation, reduce: max}
  criterion: {below: 1.0e-9}
- id: posture_hbedb_coparea
  paper: COP measures (ours)
  where: issue 23, point 2; Santos & Duarte 2016 (BDSinfoCOP.txt)
  statement: "hbedb convention: the largest relative deviation of the 95 % prediction-ellipse area from the HBEDB authors' COParea"
  paper_value: "<= 1e-9"
  ours: {table: results/realdata/hbedb/tables/measure_references.csv, select: {reference_column: COParea}, column: max_relative_deviation, reduce: max}
  criterion: {below: 1.0e-9}
- id: posture_hbedb_copmfreq
  paper: COP measures (ours)
  where: issue 23, point 2; Santos & Duarte 2016 (BDSinfoCOP.txt)
  statement: "hbedb convention: the largest relative deviation of the mean frequency from the HBEDB authors' COPmfreq"
  paper_value: "<= 1e-9"
  ours: {table: results/realdata/hbedb/tables/measure_references.csv, select: {reference_column: COPmfreq}, column: max_relative_deviation, reduce: max}
  criterion: {below: 1.0e-9}
- id: posture_quijoux_positional
  paper: COP measures (ours)
  where: issue 23, point 2; Quijoux et al. 2021's code (quijoux2021_features.csv)
  statement: "quijoux2021 convention: the largest relative deviation of any positional measure from Quijoux et al.'s code's output, over the sample's trials"
  paper_value: "<= 1e-6"
  ours: {table: results/realdata/hbedb/tables/measure_references.csv, select: {reference: quijoux2021_features.csv, family: positional}, column: max_relative_deviation, reduce: max}
  criterion: {below: 1.0e-6}
- id: posture_quijoux_dynamic
  paper: COP measures (ours)
  where: issue 23, point 2; Quijoux et al. 2021's code (quijoux2021_features.csv)
  statement: "quijoux2021 convention: the largest relative deviation of any dynamic measure from Quijoux et al.'s code's output, over the sample's trials"
  paper_value: "<= 1e-6"
  ours: {table: results/realdata/hbedb/tables/measure_references.csv, select: {reference: quijoux2021_features.csv, family: dynamic}, column: max_relative_deviation, reduce: max}
  criterion: {below: 1.0e-6}
- id: posture_quijoux_spectral
  paper: COP measures (ours)
  where: issue 23, point 2; Quijoux et al. 2021's code (quijoux2021_features.csv)
  statement: "quijoux2021 convention: the largest relative deviation of any spectral measure from Quijoux et al.'s code's output, over the sample's trials"
  paper_value: "<= 1e-6"
  ours: {table: results/realdata/hbedb/tables/measure_references.csv, select: {reference: quijoux2021_features.csv, family: spectral}, column: max_relative_deviation, reduce: max}
  criterion: {below: 1.0e-6}
- id: posture_quijoux_stochastic
  paper: COP measures (ours)
  where: issue 23, point 2; Quijoux et al. 2021's code (quijoux2021_features.csv)
  statement: "quijoux2021 convention: the largest relative deviation of any stochastic measure from Quijoux et al.'s code's output, over the sample's trials"
  paper_value: "<= 1e-6"
  ours: {table: results/realdata/hbedb/tables/measure_references.csv, select: {reference: quijoux2021_features.csv, family: stochastic}, column: max_relative_deviation, reduce: max}
  criterion: {below: 1.0e-6}
