# quietstance: the full reproduction. Every key is described, with its unit and the
# paper's section, in workflow/schemas/config.schema.yaml; config/README.md explains
# each block. Edit a value and rerun `snakemake -j2`: only the rules it feeds rerun.

loop:
  # The delayed-PID inverted-pendulum loop (Masani et al. 2014, Fig. 1, Appendix 2),
  # shared by the Masani simulation and experiment, the real-data COM validation and
  # the identification study.
  g: 9.81  # gravity (m/s^2)
  b: 5.0  # passive ankle damping B (N m s/rad), Appendix 2
  tau: 0.08  # neural delay tau (s), Appendix 2; a whole number of simulation steps and samples
  derivative:
    form: ideal  # the PID's D term: ideal Kd s (Fig. 1) or filtered Kd N s/(s + N)
    filter_n: 100.0  # N (rad/s) of the filtered form (Simulink's default)
  screening:
    # Nyquist screen: phase margin at every gain crossover (deg), Section 2.2.2
    phase_margin_deg: 5.0
    gain_margin_db: 2.0  # and gain margin (dB), Section 2.2.2
    # upper (MATLAB's margin) or both (lower margins too): the paper does not say
    gain_margin_reading: upper
    omega_min: 0.001  # the screen's frequency grid (rad/s)
    omega_max: 300.0
    points_per_decade: 500

plot:
  # Figure style of every study; a study's own plot block may override dpi.
  dpi: 200  # PNG resolution of every figure

lee2021:
  scalar:
    # Lee, Zhang & Hogan, "Numerical Simulation: Scalar Dynamic System", Eq. (14).
    seed: 20210614  # root seed of the Monte Carlo
    # the true coefficient a of x[t+1] = a x[t] + g w[t], each |a| < 1
    a_values: [-0.9, -0.8, -0.7, -0.6, -0.5, -0.4, -0.3, -0.2, -0.1, 0.0,
               0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9]
    g: 1.0  # process-noise gain g of Eq. (14)
    h: 1.0  # measurement gain h of Eq. (14)
    n_samples: 3000  # N samples per trial (30 s at 100 Hz)
    chunk_iterations: 5  # iterations held in memory at once (memory only)
    fig1:
      sigma_w: 1.0  # process-noise SD; the measurement noise is sigma_r sigma_w
      sigma_r: [0.0, 0.5, 1.0, 2.0]  # sigma_v / sigma_w, one panel each
      n_trials: 5  # trials per estimate
      iterations: 100  # Monte Carlo iterations
      m_values: [1, 10]  # the CR(m) estimators compared with OLS
    fig2:
      sigma_w: 1.0  # process- and measurement-noise SDs
      sigma_v: 1.0
      iterations: 100
      m_values: [1, 2, 3, 5, 10, 15, 20]  # panel A: m varied at n_trials_fixed trials
      n_trials_fixed: 5
      n_trials_values: [1, 2, 3, 5, 10, 20]  # panel B: trials varied at m_fixed
      m_fixed: 5
    plot:
      fig1_clip_quantile: 0.95  # Fig. 1's y-range covers this quantile of the error bars
  dip:
    # Lee, Zhang & Hogan, "Numerical Simulation: Balance Model", Tables 1-2, Figs. 4-5.
    seed: 20210701  # root seed
    # the two-link body of Table 1 (kg, m, kg m^2)
    body: {m1: 25.89, l1: 0.857, c1: 0.582, j1: 1.350, m2: 42.20, l2: 0.841, c2: 0.328, j2: 2.547, g: 9.81}
    cases:  # the LQR weights of Table 2 (state Q, torque R)
      case1: {q_diag: [1.0, 1.0, 1.0, 1.0], r_diag: [5.0, 0.2]}
      case2: {q_diag: [1.0, 1.0, 1.0, 1.0], r_diag: [300000.0, 3333333.3333333335]}
    sigma_e: [0.01, 0.015, 0.02, 0.025, 0.03]  # process-noise SDs (N m), one level each
    sigma_eta: 0.01  # motor-noise SD (N m)
    sigma_v: [0.001, 0.002, 0.003, 0.004, 0.005]  # measurement-noise SDs (rad), one level each
    n_trials: 5  # trials per estimate
    duration: 90.0  # trial length (s)
    dt: 0.01  # sampling step (s)
    iterations: 10  # Monte Carlo iterations per cell
    m: 10  # the CR(m) lag
    yw_max_order: 10  # highest Yule-Walker order tried (AIC picks)
    figures: {fig4: case1, fig5: case2}  # which case each figure draws

posturography:
  # The one differentiator of every derivative in both Masani studies.
  differentiator:
    cutoff_hz: 10.0  # low-pass of every velocity, acceleration and jerk (Hz)
    order: 4  # its Butterworth order

masani2014:
  simulation:
    # Masani et al. 2014, Section 2.2 and Appendix 2; Fig. 1 is the model.
    seed: 20140101  # root seed of the simulations
    # Appendix 2's bodies: COM height h (m), mass m (kg), inertia about the ankle (kg m^2)
    pendulums:
      - {name: average, h: 0.846, m: 59.2, inertia: 55.2}
      - {name: largest, h: 0.896, m: 68.8, inertia: 69.0}
      - {name: smallest, h: 0.797, m: 49.6, inertia: 41.3}
    grid:
      kp: [0, 100, 200, 300, 400, 500]  # neural proportional gain Kp (N m/rad)
      ki: [0, 100, 200, 300]  # neural integral gain Ki (N m/(rad s))
      kd: [0, 100, 200, 300]  # neural derivative gain Kd (N m s/rad)
      # passive ankle stiffness K (N m/rad)
      k: [0, 100, 200, 300, 400, 500, 600, 700, 800, 900, 1000]
      inv_omega_n: [0.1, 0.15, 0.2]  # neuromuscular (NMS) filter time constant 1/wn (s)
    noise:
      time_constants:
        n1: [5.0, 100.0, 200.0]  # n1, sensory noise (on the sensed lean): OU time constants (s)
        n2: [5.0, 100.0, 200.0]  # n2, motor noise (on the neural command): OU time constants (s)
        # n3, neuro-mechanical noise (on the ankle torque): OU time constants (s)
        n3: [0.025, 0.25, 0.5]
      design: levels  # levels (level i of every noise together) or factorial (every combination)
      sd:
        n1: 0.005  # sensory noise SD (rad); not in the paper
        n2: 4.5  # motor noise SD (N m); not in the paper
        n3: 0.2  # neuro-mechanical noise SD (N m); not in the paper
    run:
      dt: 0.001  # integration step (s)
      duration: 150.0  # analysed length (s)
      transient: 20.0  # discarded start (s)
      chunks: 2  # jobs the grid is split into (results do not depend on it)
    examples:
      configurations:  # the loops drawn as example sway
        - {pendulum: average, kp: 100, ki: 100, kd: 200, k: 600, inv_omega_n: 0.1, noise_setting: 1}
        - {pendulum: largest, kp: 0, ki: 0, kd: 300, k: 900, inv_omega_n: 0.1, noise_setting: 1}
        - {pendulum: smallest, kp: 100, ki: 300, kd: 200, k: 400, inv_omega_n: 0.1, noise_setting: 1}
      window: 20.0  # seconds shown
      stride: 5  # plot every n-th sample
    stats:
      alpha: 0.05  # significance level of every test
    sensitivity:
      scales: [0.25, 1.0, 4.0]  # each noise SD scaled by these factors
    noise_map:
      rho21: {min: 10.0, max: 1.0e+5, n: 48}  # the map's axes: n2/n1 and n3/n2 SD ratios
      rho32: {min: 1.0e-3, max: 10.0, n: 48}
    plausibility:
      max_excursion_m: 0.125  # sway beyond this (m) no person could stand
      exclude: false  # leave such loops out of Figs. 4-5 (default: keep, count)
  experiment:
    # Masani et al. 2014, Section 2.1: rebuilt on a synthetic cohort measured by
    # simulated sensors (source: synthetic), or run on real recordings (source: a folder).
    source: synthetic  # synthetic, or a folder of your own recordings
    seed: 20140201  # root seed of the cohort and its recordings
    groups:
      young:
        n: 27  # subjects (Section 2.1)
        n_female: 14
        age: [27.2, 4.5]  # [mean, SD] (years), Section 2.1
        height_cm: [168.0, 9.0]
        weight_kg: [62.3, 10.9]
        gains:  # [mean, SD] of each gain (units as the grid's)
          kp: [100.0, 40.0]
          ki: [100.0, 40.0]
          kd: [200.0, 40.0]
          k: [600.0, 100.0]
          inv_omega_n: [0.1, 0.01]
        noise_sd:  # [median, log-SD] of n1 (rad), n2 and n3 (N m)
          n1: [0.005, 0.3]
          n2: [4.5, 0.3]
          n3: [0.2, 0.3]
      elderly:
        n: 23
        n_female: 12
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
    bounds:  # a drawn subject outside these is redrawn
      age: [18.0, 100.0]
      height_cm: [120.0, 220.0]
      weight_kg: [30.0, 200.0]
    body:
      laser_height_fraction: 0.59  # laser height / body height
      deviation_sd: {m: 0.01, h: 0.02, k: 0.05}
    noise_time_constants: [100.0, 100.0, 0.25]  # n1, n2, n3 time constants (s) of every subject
    protocol:
      n_trials: 5  # trials per subject
      duration: 90.0  # recorded length (s)
      transient: 20.0
      fs: 1000.0  # sampling rate (Hz)
      format: parquet  # csv or parquet trial files
    sensors:
      cop_ap: 5.0e-5  # white sensor-noise SDs: COP (m), force (N), laser (m)
      f_ap: 0.02
      laser_d: 1.0e-5
    analysis:
      discard_s: 0.5  # seconds cut at each end of a trial
      min_duration_s: 10.0  # shortest trial analysed (s)
      min_group_size: 3  # fewest subjects per group for the tests
    plausibility:
      age_years: [3.0, 110.0]  # bounds every recording must respect (a unit slip is refused)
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
    # the HBEDB folder (relative paths resolve against the working directory)
    source: data/hbedb_sample
    vision: [Open]  # conditions analysed: Open and/or Closed
    surface: [Firm]  # Firm and/or Foam
    group_column: AgeGroup  # the metadata column of the groups
    groups: [Young, Old]  # the two groups compared, in order
    com_estimator: lowpass  # COM from the plate: lowpass (Winter) or integration (of f/m)
    analysis:
      discard_s: 0.5  # seconds cut at each end of a trial
      min_duration_s: 10.0  # shortest trial analysed (s)
      min_group_size: 3  # fewest subjects per group for the tests
    plausibility:
      age_years: [3.0, 110.0]  # bounds every trial must respect
      height_m: [1.0, 2.3]
      mass_kg: [20.0, 250.0]
      cop_range_m: [1.0e-5, 0.2]
      f_ap_per_weight_max: 0.1
      f_z_per_weight: [0.5, 1.5]
    chunks: 2  # jobs the trials are split into
  measures:
    # The field's standard COP measures (issue 23; not from either paper): every measure
    # of every trial of realdata.hbedb's folder (its plausibility bounds apply), under
    # each convention; the groups the HBEDB design allows compared; one trial drawn.
    vision: [Open, Closed]  # conditions measured
    surface: [Firm, Foam]
    conventions: [hbedb, quijoux2021]  # raw, hbedb (Santos & Duarte 2016), quijoux2021
    com_estimator: lowpass  # the COM of the COP-COM measures: lowpass or integration
    factors: [age_group, vision, surface]  # the comparisons (AgeGroup between subjects)
    correction: holm  # over the measures of each factor and convention: holm or fdr
    min_group_size: 2  # fewest subjects per group (1 in a group: a single-case test)
    stabilogram:
      trial: BDS00001  # the trial drawn
      convention: quijoux2021  # the COP preparation of its curves
      sway_density_radius_mm: 3.0
      max_lag_s: 10.0  # the diffusion plot's longest lag
    chunks: 2  # jobs the trials are split into
  com_validation:
    subjects_per_group: 5  # synthetic subjects the COM estimators are checked on
    n_trials: 2
    duration: 60.0
    rates: [1000.0, 100.0]  # sampling rates compared (Hz)
    seed: 20160101

identification:
  # The bridge between the papers (in neither): each synthetic subject's controller
  # identified from unperturbed sway and checked against the truth; then the HBEDB.
  seed: 20210301  # root seed of the recordings and sensor noise
  fs: 100.0  # sampling rate (Hz); tau fs must be a whole number
  recording:
    # how the synthetic subjects are recorded: lab (a body that moves between samples,
    # simulated at dt and seen through the lab's low-pass at fs) or sampled (the loop
    # simulated at 1/fs, its controller held between samples: the earlier design)
    design: lab
    dt: 0.001  # the lab design's simulation step (s): the Masani simulation's
    # the HBEDB's filter (Santos & Duarte 2016): 10 Hz, 4th-order zero-lag Butterworth
    lowpass: {cutoff_hz: 10.0, order: 4, zero_phase: true}
  n_trials: 5  # trials per subject
  durations: [60.0, 300.0]  # trial lengths compared (s)
  transient: 20.0  # discarded start (s)
  # process noise: white (the estimators' assumption) and/or cohort (Masani's n1-n3)
  designs: [white, cohort]
  white_sd_n3: 15.0  # the white design's torque noise (N m per sample)
  sensors:
    laser_d: [0.0, 1.0e-5, 1.0e-4]  # sensor-noise grid: laser SD (m)
    cop_ap: [0.0, 5.0e-5, 5.0e-4]  # and COP SD (m)
  default_sensors: {laser_d: 1.0e-5, cop_ap: 5.0e-5}  # the grid cell of the headline numbers
  model1: {m: 10, first_lag: 2}  # model 1 (Lee's delay-free fit): CR(m) and its first lag
  model2:
    # model 2 (Masani's delayed PID): 1/wn candidates (s)
    inv_omega_n_grid: {min: 0.06, max: 0.14, n: 9}
    # the regressors' NMS discretisation: foh (a body that moves between samples) or
    # zoh (exact for the sampled design only)
    hold: foh
    torque_lags: [1, 2, 3, 5, 8, 13]  # torque lags used as instruments (samples)
    discard_s: 1.0  # start left out of each trial (s)
  identifiable_se: 0.1  # Cramer-Rao relative SE below which a gain counts as identifiable
  ml:
    # the whole loop by spectral maximum likelihood (Whittle) from the default laser
    # noise's lean, each fit beside its Cramer-Rao bound at the subject's truth
    fits:  # hold tau and 1/wn at: truth, population or free; body: truth or anthropometric
      - {name: 5x300_truth, n_trials: 5, duration: 300.0, hold: truth, body: truth}
      - {name: 5x300_population, n_trials: 5, duration: 300.0, hold: population, body: anthropometric}
      - {name: 5x300_free, n_trials: 5, duration: 300.0, hold: free, body: truth}
      - {name: hbedb_3x60, n_trials: 3, duration: 60.0, hold: population, body: anthropometric}
    # held 1/wn and anthropometric body: uncertain (their spread in the intervals and
    # the bound) or exact (taken as known)
    inputs: uncertain
    n_starts: 4  # starts of each fit (the default loop, then random within the bounds)
    max_relative_se: 0.3  # bound's relative SE above which a quantity is not identifiable
    bin_width: 0.02  # relative width of the periodogram's pooling bins
    taper: 0.2  # Tukey taper's tapered fraction of each trial
    targets:  # issue 22's, judged (never tuned for)
      max_k_plus_kp_error_pct: 5.0  # ML's median |error| of K + Kp, cohort noise, population hold
      max_spread_to_crlb: 1.5  # SD(error) / RMS(bound), where the bound is below max_relative_se
      coverage: [0.90, 0.98]  # of the 95 % intervals, there too
  variant:  # a cohort with a true group difference: gains [mean, SD]
    elderly: {k: [750.0, 100.0], b: [55.0, 10.0]}
  min_group_size: 3  # fewest subjects per group for the group tests
  references:  # published stiffness and damping (/ m g h) drawn beside the HBEDB's
    - {kind: stiffness, value: 1.0, source: "m g h: the least total stiffness that stands (Winter et al. 2001)"}
    - {kind: stiffness, value: 0.91, source: "intrinsic 0.91 (Loram & Lakie 2002)"}
    - {kind: stiffness, value: 1.47, source: "K + Kp, perturbed (Pasma et al. 2017)"}
    - {kind: damping, value: 0.885, source: "B + Kd, perturbed (Pasma et al. 2017)"}
  chunks: 2  # jobs the subjects are split into
  # --- (ours) the HBEDB by spectral maximum likelihood: the whole loop fitted by Whittle
  # to each subject and condition (realdata.hbedb's folder, groups, COM estimator, bounds
  # and trial cut); tau held at loop.tau, 1/wn at the cohort's groups' mean
  realdata_ml:
    vision: [Open, Closed]  # the conditions fitted
    surface: [Firm, Foam]
    subjects: []  # the subjects fitted (their ids); every one if empty
    # the plate's readings: torque (m g COP) and lean (the COM estimate over h)
    signals: [torque, lean]
    # population (tau and 1/wn held, Masani's noise amplitudes and the gains free) and
    # free (everything free: what a force plate cannot tell)
    readings: [population, free]
    trial_readings: [population]  # readings also fitted to each trial (test-retest)
    # the HBEDB's filter (Santos & Duarte 2016), applied by its authors to the sampled
    # data (the spectrum's filter runs at the trials' rate)
    lowpass: {cutoff_hz: 10.0, order: 4, zero_phase: true}
    starts: {population: 4, free: 2, trial: 1}  # optimiser starts per fit (trial: from the pooled)
    inputs: uncertain  # the population's 1/wn and the anthropometric body known to within their SDs, or exact
    max_relative_se: 0.3  # Cramer-Rao relative SE above which a quantity is not identifiable
    icc_kind: ICC(1,1)  # repeated trials of one person: one-way random, absolute agreement
    alpha: 0.05  # 1 - the intervals' level (ICC)
    seed: 20160103  # root seed of the random starts
    chunks: 2  # jobs the subject x condition units are split into (results do not depend on it)
