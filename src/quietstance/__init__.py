"""quietstance: quiet-standing balance, from sway to control.

The science of the quietstance pipeline as pure functions on arrays and tables: no
configuration files, no paths. Two layers, visible in the folders:

* **tools** (``quietstance.<tool>``) know no paper: what a researcher reuses on their
  own data;
* **studies** (``quietstance.studies.<study>``) hold each paper's designs, the tables of
  its figures and its plots. Studies import tools; tools never import studies.

Importing ``quietstance`` imports nothing else: import the module you need. Every name
below is relative to ``quietstance``.

Tools
=====

Models (:mod:`quietstance.models`)
----------------------------------

.. autosummary::

   models.body.STANDARD_GRAVITY                          -- g = 9.81 m/s^2, as both papers
   models.body.Anthropometry                             -- m, h and I of the standing pendulum
   models.body.anthropometry                             -- m, h and I from body mass and height
   models.pendulum_loop.LoopGains                        -- gains of the delayed-PID loop
   models.pendulum_loop.loop_gain                        -- open-loop gain L(s), exact delay
   models.pendulum_loop.closed_loop_noise_responses      -- theta and T per unit of each noise
   models.pendulum_loop.neural_pid                       -- PID(s) = Kp + Ki/s + Kd D(s)
   models.pendulum_loop.nms                              -- neuromuscular filter wn^2 / (s + wn)^2
   models.neuromuscular.nms_response                     -- NMS(s) for any 1/wn
   models.neuromuscular.nms_state_space                  -- its realisation (y, y')
   models.neuromuscular.nms_discrete                     -- its ZOH or FOH lfilter coefficients
   models.pendulum_loop.derivative                       -- D(s) = s or N s / (s + N)
   models.pendulum_loop.derivative_coefficient           -- N of a derivative form
   models.double_pendulum.DoublePendulum                 -- the two-link body, M(q), C, G
   models.double_pendulum.energy                         -- kinetic plus potential energy
   models.double_pendulum.linearise                      -- A_c, B_c at upright
   models.double_pendulum.lqr_gain                       -- infinite-horizon LQR gain
   models.double_pendulum.closed_loop                    -- A_cl = A_c - B_c K
   models.double_pendulum.simulate_dip                   -- semi-implicit Euler under noisy LQR
   models.double_pendulum.semi_implicit_from_continuous  -- the one-step map
   models.double_pendulum.continuous_from_semi_implicit  -- its inverse
   models.double_pendulum.gains_from_discrete            -- A_cl and K from a discrete estimate
   models.scalar.ScalarNoise                             -- the draws of a scalar batch
   models.scalar.ScalarSimulation                        -- x and z of a scalar batch
   models.scalar.simulate_scalar                         -- Lee et al. Eq. (14) for a batch
   models.scalar.scalar_response                         -- Eq. (14) from given draws
   models.scalar.draw_scalar_noise                       -- the draws, in a fixed order
   models.scalar.ar1_filter                              -- x[t] = a x[t-1] + u[t-1] by lfilter
   models.scalar.scalar_stationary_variance              -- P = g^2 sigma_w^2 / (1 - a^2)

Stability screening (:mod:`quietstance.screening`)
--------------------------------------------------

.. autosummary::

   screening.screen          -- Nyquist criterion with gain and phase margins
   screening.frequency_grid  -- the screen's logarithmic grid
   screening.GAIN_READINGS   -- the two readings of a gain margin

Simulation (:mod:`quietstance.simulation`)
------------------------------------------

.. autosummary::

   simulation.kernel.QUANTITIES           -- simulated quantities and SI units
   simulation.kernel_inputs.SystemCoefficients  -- one system's discrete coefficients
   simulation.kernel_inputs.NoiseInputs         -- one system's unit noises
   simulation.kernel_inputs.RunSettings         -- what a batch's runs share
   simulation.kernel_inputs.Accumulators        -- the sums the kernel accumulates
   simulation.kernel.discretised_loop     -- the loop's exact ZOH matrices
   simulation.kernel.run_system           -- the compiled loop of one system
   simulation.noise.SOURCES               -- the three noise sources
   simulation.noise.ou_innovations        -- draws of the unit OU noises
   simulation.noise.ou_from_innovations   -- the OU noises (NumPy reference)
   simulation.systems.BatchSystems        -- a batch of systems
   simulation.batch.SimulationResult      -- per-source covariances and examples
   simulation.batch.simulate_batch        -- simulate a batch, three sources each
   simulation.recording.record_batch      -- a batch's lean and torque, sources summed
   simulation.plan.PLAN_COLUMNS           -- the columns of a plan
   simulation.plan.KEY_COLUMNS            -- what seeds a simulation
   simulation.plan.REPORT_UNITS           -- RMS columns and their units
   simulation.plan.noise_settings         -- noise time-constant designs
   simulation.plan.simulation_plan        -- configurations x noise settings
   simulation.plan.simulation_key         -- a simulation's seed identity
   simulation.plan.find_simulations       -- sim_ids of configurations
   simulation.plan.run_plan               -- simulate a plan: covariance table
   simulation.mix.mix_rms                 -- RMS for any noise SDs, exactly
   simulation.mix.mix_rms_batch           -- RMS for thousands of mixes at once
   simulation.mix.covariance_array        -- the covariance table as an array
   simulation.lab.lab_record              -- a lab's low-pass, then its rate
   simulation.lab.sampling_stride         -- simulation steps per recorded sample

Posturography (:mod:`quietstance.posturography`)
------------------------------------------------

.. autosummary::

   posturography.differentiator.Differentiator       -- the one differentiator
   posturography.differentiator.DifferentiatorState  -- its streaming form
   posturography.differentiator.rms                  -- RMS after mean removal
   posturography.cop.mean_speed                      -- mean COP speed (HBEDB COPvelo)
   posturography.cop.ellipse_area                    -- 95 % prediction ellipse (COParea)
   posturography.cop.mean_frequency                  -- mean power frequency (COPmfreq)
   posturography.complexity.sample_entropy           -- SampEn(m, r) (Richman & Moorman)
   posturography.complexity.dfa_box_sizes            -- DFA's log-spaced box sizes
   posturography.complexity.dfa_fluctuation          -- DFA fluctuation function F(n)
   posturography.complexity.dfa_alpha                -- DFA scaling exponent alpha
   posturography.rambling.instant_equilibrium_points -- IEPs: horizontal force = 0
   posturography.rambling.rambling_trembling         -- rambling and trembling of a COP axis
   posturography.rambling.Decomposition              -- the decomposition's result
   posturography.cop_com.cop_com_relation            -- RMS COP - COM, r of COP' with COM''
   posturography.com.com_by_double_integration       -- COM: zero-point double integration
   posturography.com.com_by_lowpass                  -- COM: the gravity-line filter
   posturography.com.zero_force_points               -- where f_AP = 0
   posturography.com.natural_frequency               -- w0 = sqrt(m g h / I)
   posturography.com.com_from_force_plate            -- COM from the plate and m, h, I
   posturography.measure_types.Sway                  -- one trial's COP for the measures
   posturography.measure_types.MeasureColumn         -- one measure's column
   posturography.measure_types.MeasureGroup          -- measures computed together
   posturography.measure_types.note_undefined        -- why a group gives NaN
   posturography.measures.cop_measures               -- every measure of one trial
   posturography.measures.recording_measures         -- of a recording, per convention
   posturography.measures.measure_catalogue          -- every measure's column and unit
   posturography.measures.measure_groups             -- the families' measure groups
   posturography.measures.check_conventions          -- a checked list of conventions
   posturography.classic.classic_measures            -- COPvelo, COParea, COPmfreq
   posturography.spectral.cop_power_spectrum         -- Welch COP PSD (Quijoux 2021)
   posturography.spectral.spectral_measures          -- F50, F95, mode, centroid, powers
   posturography.spectral.SpectralMeasures           -- their named result
   posturography.stochastic.diffusion_curve          -- MSD by lag (stabilogram diffusion)
   posturography.stochastic.stabilogram_diffusion    -- Collins-De Luca SDA (Quijoux 2021)
   posturography.stochastic.DiffusionMeasures        -- its named result
   posturography.conventions.prepare_sway            -- a trial's COP as a Sway, by convention
   posturography.conventions.swarii_resample         -- SWARII resampling (Audiffren 2016)
   posturography.conventions.purge_artefacts         -- Quijoux 2021's artefact purge
   posturography.positional.mean_distance            -- mean |x| (MDIST)
   posturography.positional.maximal_distance         -- max |x|
   posturography.positional.rms_distance             -- sqrt(mean x^2) about the origin
   posturography.positional.sway_range               -- range of one axis
   posturography.positional.planar_range             -- the trajectory's diameter
   posturography.positional.range_ratio              -- ML range / AP range
   posturography.positional.planar_deviation         -- sqrt(rms_ML^2 + rms_AP^2)
   posturography.positional.coefficient_sway_direction -- ML-AP correlation about 0
   posturography.positional.confidence_ellipse_area  -- 95 % ellipse (Quijoux 2021)
   posturography.positional.principal_sway_direction -- principal axis from AP (deg)
   posturography.dynamic.mean_velocity               -- one axis's path / (N / fs)
   posturography.dynamic.planar_mean_velocity        -- path length / (N / fs)
   posturography.dynamic.sway_area_per_second        -- area swept per second
   posturography.dynamic.phase_plane_parameter       -- sqrt(rms^2 + var(v))
   posturography.dynamic.length_over_area            -- LFS: path / 95 % ellipse
   posturography.dynamic.fractal_dimension           -- fractal dimension (ellipse)
   posturography.dynamic.mean_frequency              -- Prieto's MFREQ of one axis
   posturography.dynamic.planar_mean_frequency       -- Prieto's planar MFREQ
   posturography.dynamic_peaks.velocity_peaks        -- velocity zero crossings and peaks
   posturography.dynamic_peaks.VelocityPeaks         -- their record
   posturography.dynamic_peaks.sway_density_curve    -- sway density curve (Baratto 2002)
   posturography.dynamic_peaks.sway_density_peaks    -- its mean peak and peak distance
   posturography.dynamic_peaks.SwayDensityPeaks      -- their record

Recordings (:mod:`quietstance.recordings`)
------------------------------------------

.. autosummary::

   recordings.format.SUBJECT_COLUMNS    -- columns of subjects.csv
   recordings.checks.TRIAL_COLUMNS      -- columns of a trial file
   recordings.checks.RecordingError     -- bad data, naming file and column
   recordings.format.load_subjects      -- read and check subjects.csv
   recordings.format.list_trials        -- each subject's trial files
   recordings.format.read_trial         -- read and check one trial
   recordings.format.trial_files        -- a folder's data files
   recordings.checks.Plausibility       -- bounds against unit slips
   recordings.checks.check_trial        -- the checks of any reader
   recordings.writers.write_subjects    -- write subjects.csv
   recordings.writers.write_trials      -- write a subject's trials
   recordings.writers.write_recordings  -- write a whole cohort
   recordings.hbedb.open_hbedb          -- an HBEDB folder, its conditions
   recordings.hbedb.read_hbedb_trial    -- one HBEDB trial, in our format
   recordings.hbedb.hbedb_subjects      -- its subjects, in our format
   recordings.hbedb.convert_hbedb       -- write it in our format
   recordings.hbedb.HBEDBFolder         -- metadata and selected trials
   recordings.hbedb.hbedb_recordings    -- its subjects and trial files
   recordings.hbedb.is_hbedb_folder     -- an HBEDB download, or ours

Identification (:mod:`quietstance.identification`)
--------------------------------------------------

.. autosummary::

   identification.linear.autocorrelation             -- trial-averaged R_zz(k)
   identification.linear.cr_estimate                 -- CR(m), Lee et al. Eq. (9)
   identification.linear.cr_estimate_from_data       -- CR(m) from measurements
   identification.linear.ols_estimate                -- OLS, Eq. (21)
   identification.linear.ols_from_autocorrelation    -- OLS from R(0), R(1)
   identification.linear.relative_error              -- Eqs. (19)-(20)
   identification.yule_walker.yule_walker_var        -- Yule-Walker VAR(p)
   identification.yule_walker.yule_walker_order      -- its AIC order
   identification.delay_free.DelayFreeFit            -- one grid fit: K_eff, B_eff, reason
   identification.delay_free.delay_free_gains        -- K_eff, B_eff by Eq. (13)
   identification.delay_free.fit_delay_free          -- model 1 from lean trials
   identification.controller.nms_filter              -- the regressors' NMS filter
   identification.controller.pid_nms_regressors      -- the delayed PID regressors
   identification.controller.fit_delayed_pid         -- model 2 by OLS or instruments
   identification.controller.ControllerFit           -- model 2 estimate
   identification.regressors.delay_steps             -- tau fs as whole samples
   identification.regressors.delayed_pid_columns     -- model 2's regressor columns
   identification.regressors.max_theta_lag           -- the longest clean lean instrument lag
   identification.gram.ControllerFit                 -- model 2 estimate (defined here)
   identification.gram.FitSetup                      -- estimators, first sample, lags
   identification.gram.fit_setup                     -- check a fit's estimators and lags
   identification.gram.gram_of_parts                 -- the Gram matrix over trials
   identification.gram.fit_from_gram                 -- OLS and IV from it, any weights
   identification.gram.solve_normal                  -- normal equations and residual
   identification.information.controller_information -- Cramer-Rao information per second
   identification.whittle_spectrum.sway_spectrum     -- the loop's recorded lean PSD, exact delay
   identification.whittle_spectrum.body_constants    -- m g h and I of a body
   identification.whittle_spectrum.PARAMETERS        -- the spectrum's parameters
   identification.whittle.fit_whittle                -- the whole loop by Whittle likelihood
   identification.whittle.WhittleFit                 -- its estimates, SEs, intervals, starts
   identification.whittle_bound.whittle_crlb         -- Cramer-Rao bound of a design, no data
   identification.whittle_bound.WhittleBound         -- SEs and identifiability flags
   identification.whittle_bound.SingularInformationError -- sway cannot tell them apart
   identification.whittle_joint.fit_whittle_joint   -- the loop from lean and torque together
   identification.whittle_joint.whittle_crlb_joint  -- bound of a lean-and-torque design
   identification.whittle_joint.JOINT_PARAMETERS    -- the joint fit's parameters
   identification.whittle_joint_data.pendulum_factor   -- a rigid pendulum's torque per lean, P(f)
   identification.whittle_inputs.input_uncertainty   -- held inputs' uncertainty: SEs, bound
   identification.whittle_inputs.InputUncertainty    -- the inputs' sensitivity, plug-in SEs, bound
   identification.whittle_inputs.BODY_INPUTS         -- the body's inputs: m, h and the shape
   identification.whittle_inputs.BODY_DIRECTIONS     -- their moves of log m g h and log I
   identification.grid_fits.fit_delayed_pid_grid     -- model 2 over a sensor-noise grid
   identification.grid_fits.fit_delay_free_grid      -- model 1 over a sensor-noise grid
   identification.grid_fits.scan_inv_omega_n         -- 1/wn by fit, one pass
   identification.choose_inv_omega_n                 -- the same, exported by its purpose
   identification.scalar.scalar_autocorrelation      -- scalar R(k)
   identification.scalar.scalar_cr_estimate          -- scalar CR(m)
   identification.scalar.scalar_ols_estimate         -- scalar OLS
   identification.scalar.scalar_ols_expected         -- the OLS bias, Eq. (17)

Statistics (:mod:`quietstance.stats`, :mod:`quietstance.stats_batch`, :mod:`quietstance.stats_icc`)
----------------------------------------------------------------------------------------------------

.. autosummary::

   stats.correlations          -- Pearson r, p and 95 % CI
   stats.group_tests           -- Student and Welch t-tests
   stats.regressions           -- OLS lines with CIs
   stats.friedman              -- Friedman test
   stats.pairwise_wilcoxon     -- Wilcoxon-Bonferroni
   stats.dominance_order       -- order by median and test it
   stats.contributions         -- RMS(term) / RMS(total)
   stats.summarise             -- mean, SD and quantiles per group
   stats_batch.pearson_batch   -- Pearson r for many samples (masks)
   stats_batch.wilcoxon_batch  -- Wilcoxon signed-rank, batched (as SciPy)
   stats_batch.friedman_batch  -- Friedman, batched (as SciPy)
   stats_batch.expected_peak   -- expected largest excursion (Rice)
   stats_icc.icc               -- Shrout & Fleiss ICC, F test and interval
   stats_icc.ICCResult         -- one ICC, its test, interval, mean squares
   stats_icc.ICC_KINDS         -- the six forms, S&F's and McGraw & Wong's names

Support
-------

.. autosummary::

   rng.make_rng             -- a generator for a draw's identity
   rng.stable_key           -- a stable integer for a name
   rng.value_key            -- a stable integer for a number
   io.atomic_path           -- write to a temporary, rename when done
   io.write_table           -- a tidy CSV, atomically
   io.save_figure           -- PNG and PDF, reproducibly
   io.setup_logging         -- a script's log
   plotting.p_text          -- p values as the papers print them
   plotting.fraction_label  -- 1/2 rather than 0.5
   plotting.number_text     -- a statistic, or its table's note
   claims.evaluate          -- the papers' numbers against ours
   claims.judge             -- one criterion applied to one value
   claims.to_markdown       -- the claims report

Studies
=======

Lee, Zhang & Hogan (:mod:`quietstance.studies.lee2021`)
-------------------------------------------------------

.. autosummary::

   studies.lee2021.scalar.scalar_method_comparison  -- Fig. 1's Monte Carlo
   studies.lee2021.scalar.fig1_tables               -- Fig. 1's table
   studies.lee2021.plots.plot_fig1                  -- Fig. 1
   studies.lee2021.scalar.cr_hyperparameter_study   -- Fig. 2's Monte Carlo
   studies.lee2021.scalar.fig2_tables               -- Fig. 2's table
   studies.lee2021.plots.plot_fig2                  -- Fig. 2
   studies.lee2021.dip.identification_study         -- Figs. 4-5: identify the DIP
   studies.lee2021.dip.summary_tables               -- Figs. 4-5's tables
   studies.lee2021.plots.plot_fig4                  -- Fig. 4 (the case of figures.fig4)
   studies.lee2021.plots.plot_fig5                  -- Fig. 5 (the case of figures.fig5)
   studies.lee2021.settings.ScalarSettings          -- the scalar study's settings
   studies.lee2021.settings.DipCaseSettings         -- one DIP case's settings

Masani et al. 2014 (:mod:`quietstance.studies.masani2014`)
----------------------------------------------------------

.. autosummary::

   studies.masani2014.simulation.grid.build_grid                     -- Appendix 2's gain grid
   studies.masani2014.simulation.grid.screen_grid                    -- the grid, screened
   studies.masani2014.simulation.grid.screening_counts               -- accepted counts
   studies.masani2014.simulation.grid.stable_ranges                  -- accepted ranges
   studies.masani2014.simulation.grid.gains_from_table               -- LoopGains of a grid
   studies.masani2014.simulation.grid.require_accepted               -- stop if none passes
   studies.masani2014.simulation.plots.plot_screening                -- the screening map
   studies.masani2014.simulation.tables.fig4_tables                  -- Fig. 4's table
   studies.masani2014.simulation.plots.plot_fig4                     -- Fig. 4
   studies.masani2014.simulation.tables.fig5_tables                  -- Fig. 5's tables
   studies.masani2014.simulation.plots.plot_fig5                     -- Fig. 5
   studies.masani2014.simulation.noise_map.sensitivity_tables        -- 27 noise mixes
   studies.masani2014.simulation.verdicts.mix_verdicts               -- Figs. 4-5 at any noise mixes
   studies.masani2014.simulation.verdicts.judge_cells                -- the claims judged per mix
   studies.masani2014.simulation.noise_map.map_mixes                 -- the map's mixes
   studies.masani2014.simulation.noise_map.noise_map                 -- the noise map
   studies.masani2014.simulation.noise_map.map_marks                 -- our mix, the cohort's
   studies.masani2014.simulation.noise_map.sway_settings             -- all vs plausible sway
   studies.masani2014.simulation.noise_map_plots.plot_noise_map      -- the noise map figure
   studies.masani2014.simulation.plausibility.plausibility_table     -- COP leaving the feet
   studies.masani2014.simulation.plausibility.figure_simulations     -- Figs. 4-5's simulations
   studies.masani2014.simulation.plots.plot_sensitivity              -- their figure
   studies.masani2014.simulation.plots.plot_sway                     -- example sway
   studies.masani2014.experiment.cohort.draw_cohort                  -- the synthetic cohort
   studies.masani2014.experiment.cohort.record_subject               -- its recordings
   studies.masani2014.experiment.cohort.passive_damping              -- a subject's passive B
   studies.masani2014.experiment.analysis.analyse_trial              -- Section 2.1.3
   studies.masani2014.experiment.analysis.analyse_recordings         -- a folder
   studies.masani2014.experiment.analysis.analyse_force_plate_trial  -- without a laser
   studies.masani2014.experiment.analysis.estimate_com               -- COM from the plate
   studies.masani2014.experiment.tables.fig2_tables                  -- Fig. 2's tables
   studies.masani2014.experiment.plots.plot_fig2                     -- Fig. 2
   studies.masani2014.experiment.tables.fig3_tables                  -- Fig. 3's table
   studies.masani2014.experiment.plots.plot_fig3                     -- Fig. 3
   studies.masani2014.settings.LoopSettings                          -- the loop's constants
   studies.masani2014.settings.RunSettings                           -- run lengths and seed
   studies.masani2014.settings.ScreenSettings                        -- margins and grid
   studies.masani2014.settings.noise_sd                              -- the noise SDs

Real recordings (:mod:`quietstance.studies.realdata`)
------------------------------------------------------

.. autosummary::

   studies.realdata.hbedb.measure_trials                    -- per-trial COP and Masani measures
   studies.realdata.hbedb.subject_means                     -- a subject's mean over trials
   studies.realdata.hbedb.hbedb_tables                      -- Fig. 2's analogue, Eqs. (1)-(2)
   studies.realdata.hbedb.central_claim                     -- the paper's central statement
   studies.realdata.hbedb.empty_selection                   -- why a selection holds no trial
   studies.realdata.plots.plot_fig2                         -- Fig. 2 on real data
   studies.realdata.com_validation.validate_com_estimators  -- COM against the truth
   studies.realdata.com_validation.validation_summary       -- per estimator and rate
   studies.realdata.com_validation.com_accuracy             -- RMS error and r
   studies.realdata.com_validation.downsample               -- to the HBEDB's 100 Hz
   studies.realdata.plots.plot_com_validation               -- the accuracy figure
   studies.realdata.measures.hbedb_measures                 -- every COP measure per trial
   studies.realdata.measures.measure_comparisons            -- age, vision, surface effects
   studies.realdata.measures.reference_agreement            -- against the published numbers
   studies.realdata.measures_plots.stabilogram_tables       -- one trial's curves
   studies.realdata.measures_plots.plot_stabilogram         -- the stabilogram figure
   studies.realdata.measures_plots.plot_measure_effects     -- the effect-size figure

Identification from sway (:mod:`quietstance.studies.identification`)
----------------------------------------------------------------------

.. autosummary::

   studies.identification.synthetic.simulate_subject      -- a subject's sway, no sensor noise
   studies.identification.synthetic.changed_subjects      -- the variant's new controllers
   studies.identification.fits.identify_trials            -- both models, both estimators
   studies.identification.fits.identify_grid              -- the same over a sensor-noise grid
   studies.identification.synthetic.identify_subject      -- over designs, lengths, sensor noise
   studies.identification.synthetic.recorded_leans        -- the lean at one laser noise
   studies.identification.ml.fit_ml                       -- the Whittle fits, beside the bound
   studies.identification.ml.ml_truth                     -- the true spectrum's parameters
   studies.identification.truth.true_values               -- what each quantity should be
   studies.identification.truth.identifiability           -- Cramer-Rao SE of each gain
   studies.identification.tables.error_summary            -- median errors per cell
   studies.identification.tables.delay_free_bias          -- model 1's own bias
   studies.identification.tables.identifiability_summary  -- over subjects
   studies.identification.tables.group_comparison         -- young vs elderly, with the truth
   studies.identification.tables.group_estimates          -- the rows it tests, both cohorts
   studies.identification.tables.per_mgh                  -- the sums over each m g h
   studies.identification.ml_tables.ml_summary            -- ML beside OLS, IV and the bound
   studies.identification.ml_tables.ml_targets            -- the study's targets, pass or fail
   studies.identification.realdata.identify_hbedb         -- the HBEDB's subjects
   studies.identification.realdata.normalised_summary     -- over m g h
   studies.identification.plots.plot_heatmaps             -- error over the sensor grid
   studies.identification.plots.plot_scatter              -- identified vs true
   studies.identification.plots.plot_groups               -- the group difference found
   studies.identification.ml_plots.plot_ml_errors         -- ML's errors beside OLS and IV
   studies.identification.ml_plots.plot_coverage          -- its intervals' coverage, spread
   studies.identification.plots.plot_realdata             -- the HBEDB figure
   studies.identification.realdata_ml.hbedb_ml_units                -- HBEDB subject x condition
   studies.identification.realdata_ml.fit_hbedb_ml                  -- Whittle ML, pooled, per trial
   studies.identification.realdata_ml_rows.SOURCES                  -- the inputs: 1/wn, m, h, shape
   studies.identification.realdata_ml_tables.retest_agreement       -- test-retest ICC
   studies.identification.realdata_ml_tables.vision_differences     -- eyes closed - open, z
   studies.identification.realdata_ml_tables.vision_paired_tests    -- paired t across subjects
   studies.identification.realdata_ml_tables.identifiability_summary -- fits that identify each
   studies.identification.realdata_ml_tables.identifiability_note   -- what a plate identifies
   studies.identification.realdata_ml_plots.plot_realdata_ml        -- the HBEDB ML figure

The workflow's configuration (:mod:`quietstance.studies.config`)
----------------------------------------------------------------

.. autosummary::

   studies.config.validate              -- schema, then cross-key checks
   studies.config.check_config          -- the cross-key checks
   studies.config.schema_errors         -- schema violations by key
   studies.config.plain                 -- params as sorted builtins
   studies.config.ConfigError           -- names the key
   studies.config.moved_keys            -- old keys of a config, and their new names
   studies.config_sources.coerce_overrides  -- --config text read back as numbers
   studies.config_sources.duplicate_keys    -- a key written twice in a config file
   studies.config_sources.yaml_syntax_error -- where a config file stops being YAML
   studies.config_checks.input_folders  -- the user's data folders
"""

__version__ = "0.1.0"
