# A small but complete configuration for the workflow tests: every key of the full
# reproduction, with grids cut down so that the whole workflow runs in seconds.
loop:
  # The delayed-PID inverted-pendulum loop (Masani et al. 2014, Fig. 1, Appendix 2),
  # shared by the Masani simulation and experiment, the real-data COM validation and
  # the identification study.
  g: 9.81
  b: 5.0
  tau: 0.08
  derivative:
    form: ideal
    filter_n: 100.0
  screening:
    phase_margin_deg: 5.0
    gain_margin_db: 2.0
    gain_margin_reading: upper
    omega_min: 0.001
    omega_max: 300.0
    points_per_decade: 200

plot:
  # Figure style of every study; a study's own plot block may override dpi.
  dpi: 60

lee2021:
  scalar:
    seed: 7
    a_values: [-0.8, 0.0, 0.5, 0.8]
    g: 1.0
    h: 1.0
    n_samples: 600
    chunk_iterations: 3
    fig1:
      sigma_w: 1.0
      sigma_r: [0.0, 1.0]
      n_trials: 3
      iterations: 8
      m_values: [1, 4]
    fig2:
      sigma_w: 1.0
      sigma_v: 1.0
      iterations: 6
      m_values: [1, 3]
      n_trials_fixed: 2
      n_trials_values: [1, 3]
      m_fixed: 2
    plot:
      fig1_clip_quantile: 0.9
  dip:
    seed: 3
    body: {m1: 25.89, l1: 0.857, c1: 0.582, j1: 1.350, m2: 42.20, l2: 0.841, c2: 0.328, j2: 2.547, g: 9.81}
    cases:
      case1: {q_diag: [1.0, 1.0, 1.0, 1.0], r_diag: [5.0, 0.2]}
      case2: {q_diag: [1.0, 1.0, 1.0, 1.0], r_diag: [300000.0, 3333333.3333333335]}
    sigma_e: [0.01, 0.03]
    sigma_eta: 0.01
    sigma_v: [0.001, 0.005]
    n_trials: 2
    duration: 20.0
    dt: 0.01
    iterations: 2
    m: 5
    yw_max_order: 3
    figures: {fig4: case1, fig5: case2}
posturography:
  differentiator:
    cutoff_hz: 10.0
    order: 4
masani2014:
  simulation:
    seed: 11
    pendulums:
      - {name: average, h: 0.846, m: 59.2, inertia: 55.2}
      - {name: smallest, h: 0.797, m: 49.6, inertia: 41.3}
    grid:
      kp: [0, 100, 200]
      ki: [0, 100]
      kd: [100, 200]
      k: [500, 600, 700]
      inv_omega_n: [0.1]
    noise:
      time_constants:
        n1: [5.0, 100.0]
        n2: [5.0, 100.0]
        n3: [0.025, 0.25]
      design: levels
      sd:
        n1: 0.005
        n2: 4.5
        n3: 0.2
    run:
      dt: 0.001
      duration: 8.0
      transient: 2.0
      chunks: 2
    examples:
      configurations:
        - {pendulum: average, kp: 100, ki: 100, kd: 200, k: 600, inv_omega_n: 0.1, noise_setting: 1}
      window: 4.0
      stride: 5
    stats:
      alpha: 0.05
    sensitivity:
      scales: [0.5, 2.0]
    noise_map:
      rho21: {min: 10.0, max: 1.0e+5, n: 6}
      rho32: {min: 1.0e-3, max: 10.0, n: 5}
    plausibility:
      max_excursion_m: 0.125
      exclude: false
  experiment:
    source: synthetic
    seed: 5
    groups:
      young:
        n: 3
        n_female: 1
        age: [27.2, 4.5]
        height_cm: [168.0, 9.0]
        weight_kg: [62.3, 10.9]
        gains:
          kp: [100.0, 40.0]
          ki: [100.0, 40.0]
          kd: [200.0, 40.0]
          k: [600.0, 100.0]
          inv_omega_n: [0.1, 0.01]
        noise_sd:
          n1: [0.005, 0.3]
          n2: [4.5, 0.3]
          n3: [0.2, 0.3]
      elderly:
        n: 3
        n_female: 2
        age: [66.2, 5.0]
        height_cm: [157.0, 7.0]
        weight_kg: [59.3, 8.4]
        gains:
          kp: [100.0, 40.0]
          ki: [100.0, 40.0]
          kd: [200.0, 40.0]
          k: [600.0, 100.0]
          inv_omega_n: [0.1, 0.01]
        noise_sd:
          n1: [0.005, 0.3]
          n2: [4.5, 0.3]
          n3: [0.5, 0.3]
    bounds:
      age: [18.0, 100.0]
      height_cm: [120.0, 220.0]
      weight_kg: [30.0, 200.0]
    body:
      laser_height_fraction: 0.59
      deviation_sd: {m: 0.01, h: 0.02, k: 0.05}
    noise_time_constants: [100.0, 100.0, 0.25]
    protocol:
      n_trials: 2
      duration: 12.0
      transient: 3.0
      fs: 1000.0
      format: csv
    sensors:
      cop_ap: 5.0e-5
      f_ap: 0.02
      laser_d: 1.0e-5
    analysis:
      discard_s: 0.5
      min_duration_s: 10.0
      min_group_size: 3
    plausibility:
      age_years: [3.0, 110.0]
      height_m: [1.0, 2.3]
      mass_kg: [20.0, 250.0]
      laser_height_fraction: [0.2, 0.9]
      cop_range_m: [1.0e-5, 0.2]
      laser_range_m: [1.0e-6, 0.2]
      f_ap_per_weight_max: 0.1

realdata:
  # Real recordings: Masani et al.'s analysis on the Human Balance Evaluation Database
  # (Santos & Duarte 2016, CC BY 4.0), with the COM estimated from the force plate.
  hbedb:
    source: data/hbedb_sample
    vision: [Open]
    surface: [Firm]
    group_column: AgeGroup
    groups: [Young, Old]
    com_estimator: lowpass
    analysis:
      discard_s: 0.5
      min_duration_s: 10.0
      min_group_size: 3
    plausibility:
      age_years: [3.0, 110.0]
      height_m: [1.0, 2.3]
      mass_kg: [20.0, 250.0]
      cop_range_m: [1.0e-5, 0.2]
      f_ap_per_weight_max: 0.1
      f_z_per_weight: [0.5, 1.5]
    chunks: 2
  measures:
    vision: [Open]
    surface: [Firm, Foam]
    conventions: [hbedb, quijoux2021]
    com_estimator: lowpass
    factors: [age_group, surface]
    correction: holm
    min_group_size: 2
    stabilogram:
      trial: BDS00001
      convention: quijoux2021
      sway_density_radius_mm: 3.0
      max_lag_s: 10.0
    chunks: 1
  com_validation:
    subjects_per_group: 1
    n_trials: 2
    duration: 15.0
    rates: [1000.0, 100.0]
    seed: 20160101

identification:
  seed: 3
  fs: 100.0
  recording:
    design: lab
    dt: 0.002  # a 500 Hz body (the full config: 1 kHz): still moving between samples
    lowpass: {cutoff_hz: 10.0, order: 4, zero_phase: true}
  n_trials: 2
  durations: [20.0, 40.0]
  transient: 5.0
  designs: [white, cohort]
  white_sd_n3: 15.0
  sensors:
    laser_d: [0.0, 1.0e-5]
    cop_ap: [0.0, 5.0e-5]
  default_sensors: {laser_d: 1.0e-5, cop_ap: 5.0e-5}
  model1: {m: 5, first_lag: 2}
  model2:
    inv_omega_n_grid: {min: 0.08, max: 0.12, n: 3}
    hold: foh
    torque_lags: [1, 2, 3, 5]
    discard_s: 1.0
  identifiable_se: 0.1
  ml:
    fits:  # tiny: the shared small run stays quick
      - {name: 2x40_truth, n_trials: 2, duration: 40.0, hold: truth, body: truth}
      - {name: 1x20_population, n_trials: 1, duration: 20.0, hold: population, body: anthropometric}
    inputs: uncertain
    n_starts: 1
    max_relative_se: 0.3
    bin_width: 0.02
    taper: 0.2
    targets:
      max_k_plus_kp_error_pct: 5.0
      max_spread_to_crlb: 1.5
      coverage: [0.90, 0.98]
  variant:
    elderly: {k: [750.0, 100.0], b: [55.0, 10.0]}
  min_group_size: 3
  references:
    - {kind: stiffness, value: 1.0, source: "m g h"}
  chunks: 2
  # the HBEDB by ML: three subjects, eyes open and closed on the firm surface, the torque
  # reading, one start per fit (the full config: every subject, four conditions, both
  # readings, 4 starts)
  realdata_ml:
    vision: [Open, Closed]
    surface: [Firm]
    subjects: ["1", "2", "4"]
    signals: [torque]
    readings: [population]
    trial_readings: [population]
    lowpass: {cutoff_hz: 10.0, order: 4, zero_phase: true}
    starts: {population: 1, free: 1, trial: 1}
    inputs: uncertain
    max_relative_se: 0.3
    icc_kind: ICC(1,1)
    alpha: 0.05
    seed: 7
    chunks: 2
