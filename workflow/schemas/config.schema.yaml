$schema: "https://json-schema.org/draft/2020-12/schema"
title: quietstance configuration
description: >
  The configuration of the quietstance reproduction. Every key is required (the
  `default` of each key is the value in config/config.yaml, the full reproduction) and
  unknown keys are rejected, so that a typo fails before any job runs instead of being
  silently ignored.
type: object
additionalProperties: false
required: [loop, plot, lee2021, posturography, masani2014, realdata, identification]

$defs:
  gain_list:
    type: array
    minItems: 1
    uniqueItems: true
    items: {type: number, minimum: 0}
  positive_number:
    type: number
    exclusiveMinimum: 0
  positive_int:
    type: integer
    minimum: 1
  probability_quantile:
    type: number
    exclusiveMinimum: 0
    maximum: 1
  mean_sd:
    type: array
    minItems: 2
    maxItems: 2
    items: {type: number, minimum: 0}
  log_axis:
    type: object
    additionalProperties: false
    required: [min, max, n]
    properties:
      min: {type: number, exclusiveMinimum: 0}
      max: {type: number, exclusiveMinimum: 0}
      n: {type: integer, minimum: 2, maximum: 400}

properties:
  lee2021:
    description: Lee, Zhang & Hogan, "Identifying Human Postural Dynamics and Control from Unperturbed Balance".
    type: object
    additionalProperties: false
    required: [scalar, dip]
    properties:
      dip:
        description: >
          The double inverted pendulum under LQR control ("Numerical Simulation: Balance
          Model"): the nonlinear model simulated by semi-implicit Euler from rest at
          upright, tau = -K_x (x + e) + eta, measurements z = x + v; A_cl and K_x identified
          by OLS, CR(m) and Yule-Walker, scored by Eqs. (19)-(20).
        type: object
        additionalProperties: false
        required: [seed, body, cases, sigma_e, sigma_eta, sigma_v, n_trials, duration, dt, iterations, m, yw_max_order, figures]
        properties:
          seed: {description: "Root seed (not from the paper); each case draws from SeedSequence(seed, spawn_key=(case)).", type: integer, minimum: 0, default: 20210701}
          body:
            description: "Table 1: link masses m (kg), lengths l and COM distances c from the proximal joint (m), inertias j about the COM (kg m^2), g (m/s^2)."
            type: object
            additionalProperties: false
            required: [m1, l1, c1, j1, m2, l2, c2, j2, g]
            properties:
              m1: {description: "Mass of link 1 (kg), Table 1.", $ref: "#/$defs/positive_number", default: 25.89}
              l1: {description: "Length of link 1 (m), Table 1.", $ref: "#/$defs/positive_number", default: 0.857}
              c1: {description: "COM of link 1 from the ankle (m), Table 1.", $ref: "#/$defs/positive_number", default: 0.582}
              j1: {description: "Inertia of link 1 about its COM (kg m^2), Table 1.", $ref: "#/$defs/positive_number", default: 1.35}
              m2: {description: "Mass of link 2 (kg), Table 1.", $ref: "#/$defs/positive_number", default: 42.2}
              l2: {description: "Length of link 2 (m), Table 1.", $ref: "#/$defs/positive_number", default: 0.841}
              c2: {description: "COM of link 2 from the hip (m), Table 1.", $ref: "#/$defs/positive_number", default: 0.328}
              j2: {description: "Inertia of link 2 about its COM (kg m^2), Table 1.", $ref: "#/$defs/positive_number", default: 2.547}
              g: {description: "Gravitational acceleration (m/s^2), Table 1.", $ref: "#/$defs/positive_number", default: 9.81}
            default: {m1: 25.89, l1: 0.857, c1: 0.582, j1: 1.350, m2: 42.20, l2: 0.841, c2: 0.328, j2: 2.547, g: 9.81}
          cases:
            description: "The LQR weights of the two cases (\"Stabilizing Controller\"): diagonals of Q (4) and R (2). Case 1: Q = I4, R = diag(5, 1/5); Case 2: Q = I4, R = 1e6 diag(0.3, 10/3)."
            type: object
            minProperties: 1
            additionalProperties:
              type: object
              additionalProperties: false
              required: [q_diag, r_diag]
              properties:
                q_diag: {type: array, minItems: 4, maxItems: 4, items: {$ref: "#/$defs/positive_number"}}
                r_diag: {type: array, minItems: 2, maxItems: 2, items: {$ref: "#/$defs/positive_number"}}
            default:
              case1: {q_diag: [1.0, 1.0, 1.0, 1.0], r_diag: [5.0, 0.2]}
              case2: {q_diag: [1.0, 1.0, 1.0, 1.0], r_diag: [300000.0, 3333333.3333333335]}
          sigma_e: {description: "Sensory noise SDs sigma_e (rad, rad/s), Table 2: [0.01, 0.03]; the default grid has 5 values, each once. At most 1 (a radian of sensory noise, 30 times Table 2's largest and more than any standing lean: a slip of 10^3, mrad given as rad).", type: array, minItems: 1, uniqueItems: true, items: {type: number, minimum: 0, maximum: 1.0}, default: [0.01, 0.015, 0.02, 0.025, 0.03]}
          sigma_eta: {description: "Motor noise SD sigma_eta (N m), Table 2. At most 100 N m (the ankle torque of quiet standing varies by a few N m, and 100 N m is 10^4 times Table 2's 0.01: a slip of units).", type: number, minimum: 0, maximum: 100.0, default: 0.01}
          sigma_v: {description: "Measurement noise SDs sigma_v (rad, rad/s), Table 2: [0.001, 0.005]; the default grid has 5 values, each once. At most 0.1 (a goniometer or camera reading 6 degrees of noise measures no sway of quiet standing, whose lean is under 0.05 rad: a slip of 10^3).", type: array, minItems: 1, uniqueItems: true, items: {type: number, minimum: 0, maximum: 0.1}, default: [0.001, 0.002, 0.003, 0.004, 0.005]}
          n_trials: {description: "Trials per estimate n_T (\"Simulation Setup\": 5).", $ref: "#/$defs/positive_int", default: 5}
          duration: {description: "Trial length (s) (\"Simulation Setup\": 90 s).", $ref: "#/$defs/positive_number", default: 90.0}
          dt: {description: "Semi-implicit Euler step and sampling interval (s) (\"Simulation Setup\": 0.01 s).", $ref: "#/$defs/positive_number", default: 0.01}
          iterations: {description: "Iterations per noise combination (\"Simulation Setup\": 10).", $ref: "#/$defs/positive_int", default: 10}
          m: {description: "The m of CR(m); not from the paper, which does not say; 10 as its scalar study recommends (Fig. 2).", $ref: "#/$defs/positive_int", default: 10}
          yw_max_order: {description: "Largest VAR order tried by the Yule-Walker AIC selection (appendix); not from the paper.", $ref: "#/$defs/positive_int", default: 10}
          figures:
            description: "Which LQR case each of the paper's figures draws: Fig. 4 is Case 1 and Fig. 5 Case 2 (the captions of Figs. 4-5); each must be a key of `cases`. Named, never taken from the order of the cases."
            type: object
            additionalProperties: false
            required: [fig4, fig5]
            properties:
              fig4: {description: "The LQR case drawn as Fig. 4 (Case 1 in the paper's caption).", type: string, minLength: 1, default: case1}
              fig5: {description: "The LQR case drawn as Fig. 5 (Case 2 in the paper's caption).", type: string, minLength: 1, default: case2}
            default: {fig4: case1, fig5: case2}
          plot:
            description: This study's figure style, overriding the top-level plot block (optional; not from the paper).
            type: object
            additionalProperties: false
            properties:
              dpi: {description: "This study's PNG resolution (dots per inch), overriding the top-level plot.dpi; optional; not from the paper.", type: integer, minimum: 50, maximum: 1200}
      scalar:
        description: >
          The scalar system of Eq. (14), x[t+1] = a x[t] + g w[t], z[t] = h x[t] + v[t],
          w ~ N(0, sigma_w^2), v ~ N(0, sigma_v^2) ("Numerical Simulation: Scalar
          Dynamic System", Figs. 1 and 2). Every trial starts from the stationary
          distribution of x, so that no transient biases the autocorrelations.
        type: object
        additionalProperties: false
        required: [seed, a_values, g, h, n_samples, chunk_iterations, fig1, fig2, plot]
        properties:
          seed:
            description: >
              Root seed of every random draw of the scalar study (not from the paper).
              Each trial draws from SeedSequence(seed, spawn_key=(experiment, condition
              values, iteration, trial)), so results do not depend on -j or on
              chunk_iterations, and adding a grid value leaves the other draws unchanged.
            type: integer
            minimum: 0
            default: 20210614
          a_values:
            description: >
              The true system coefficients a (dimensionless, per sample; at 100 Hz, a = 0.9 is a time constant of 95 ms). The paper ("Simulation Setup") uses
              a in (-1, 1) at a resolution of 0.1, i.e. -0.9 to 0.9 ("Simulation Setup").
              Each must satisfy |a| < 1 (a stable, stationary system).
            type: array
            minItems: 1
            uniqueItems: true
            items:
              type: number
              exclusiveMinimum: -1
              exclusiveMaximum: 1
            default: [-0.9, -0.8, -0.7, -0.6, -0.5, -0.4, -0.3, -0.2, -0.1, 0.0,
                      0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9]
          g:
            description: Process-noise gain g of Eq. (14) (dimensionless); the paper sets g = 1 ("Simulation Setup").
            type: number
            exclusiveMinimum: 0
            default: 1.0
          h:
            description: Measurement gain h of Eq. (14) (dimensionless); the paper sets h = 1 ("Simulation Setup").
            type: number
            exclusiveMinimum: 0
            default: 1.0
          n_samples:
            description: >
              Samples per trial, N. The paper uses N = 3000 ("Simulation Setup"), "30 s of simulation with a
              sampling rate of 100 Hz". Must exceed the largest lag used, max(m) + 1.
            $ref: "#/$defs/positive_int"
            default: 3000
          chunk_iterations:
            description: >
              Monte Carlo iterations held in memory at once (about 20 MB per iteration at
              the default Fig. 1 grid). A workflow knob, not from the paper: it bounds
              memory only, results do not depend on it, and it reaches the rules as a
              resource, so editing it reruns nothing.
            $ref: "#/$defs/positive_int"
            default: 5
          fig1:
            description: Fig. 1 and "Simulation Result", OLS against CR(m) for sigma_r = sigma_v / sigma_w in a list.
            type: object
            additionalProperties: false
            required: [sigma_w, sigma_r, n_trials, iterations, m_values]
            properties:
              sigma_w:
                description: >
                  Process-noise standard deviation sigma_w (unit of x; "Simulation Setup").
                  sigma_v = sigma_r * sigma_w; both estimators are invariant to the scale of
                  z, so with sigma_r fixed this value changes no estimate (kept for clarity).
                type: number
                exclusiveMinimum: 0
                default: 1.0
              sigma_r:
                description: >
                  Relative measurement-noise strength sigma_r = sigma_v / sigma_w
                  (dimensionless); the panels of Fig. 1 are 0, 1/2, 1 and 2. The paper's
                  text once says errors fall as sigma_r rises; that contradicts Eq. (17)
                  and its own definition, which this follows (see README).
                type: array
                minItems: 1
                uniqueItems: true
                items: {type: number, minimum: 0}
                default: [0.0, 0.5, 1.0, 2.0]
              n_trials:
                description: Trials per estimate, n_T; autocorrelations are averaged over them (the paper uses 5, "Simulation Setup").
                $ref: "#/$defs/positive_int"
                default: 5
              iterations:
                description: Monte Carlo iterations per condition (the paper uses 100, "Simulation Setup" and Fig. 1 caption).
                $ref: "#/$defs/positive_int"
                default: 100
              m_values:
                description: The m (lag pairs of Eq. 9) of each CR(m) compared with OLS (the paper uses CR(1) and CR(10), "Simulation Setup").
                type: array
                minItems: 1
                uniqueItems: true
                items: {$ref: "#/$defs/positive_int"}
                default: [1, 10]
          fig2:
            description: >
              Fig. 2, the hyper-parameters of CR(m): A varies m at n_T = n_trials_fixed,
              B varies n_T at m = m_fixed. The paper fixes sigma_w = sigma_v = 1 and does
              not list the m and n_T values it plotted: the defaults span the range its
              text discusses (a plateau by m = 10; n_T from 1 upwards).
            type: object
            additionalProperties: false
            required: [sigma_w, sigma_v, iterations, m_values, n_trials_fixed, n_trials_values, m_fixed]
            properties:
              sigma_w:
                description: Process-noise standard deviation sigma_w (unit of x); the paper uses 1 (Fig. 2 caption).
                type: number
                exclusiveMinimum: 0
                default: 1.0
              sigma_v:
                description: Measurement-noise standard deviation sigma_v (unit of x); the paper uses 1 (Fig. 2 caption).
                type: number
                minimum: 0
                default: 1.0
              iterations:
                description: Monte Carlo iterations per condition (the paper uses 100, "Simulation Result").
                $ref: "#/$defs/positive_int"
                default: 100
              m_values:
                description: Fig. 2A, the values of m (lag pairs of Eq. 9), each >= 1; not listed by the paper.
                type: array
                minItems: 1
                uniqueItems: true
                items: {$ref: "#/$defs/positive_int"}
                default: [1, 2, 3, 5, 10, 15, 20]
              n_trials_fixed:
                description: Fig. 2A, the fixed number of trials n_T (the paper uses 5, Fig. 2 caption).
                $ref: "#/$defs/positive_int"
                default: 5
              n_trials_values:
                description: >
                  Fig. 2B, the values of n_T (not listed by the paper). Per iteration max(n_trials_values) trials are
                  simulated and the estimate for n_T uses the first n_T (nested, paired).
                type: array
                minItems: 1
                uniqueItems: true
                items: {$ref: "#/$defs/positive_int"}
                default: [1, 2, 3, 5, 10, 20]
              m_fixed:
                description: Fig. 2B, the fixed m (the paper uses 5, Fig. 2 caption).
                $ref: "#/$defs/positive_int"
                default: 5
          plot:
            description: Figure style only (not from the paper); editing it reruns only the figure rules.
            type: object
            additionalProperties: false
            required: [fig1_clip_quantile]
            properties:
              dpi:
                description: This study's PNG resolution (dots per inch), overriding the top-level plot.dpi; optional; a style choice, not from the paper.
                type: integer
                minimum: 50
                maximum: 1200
              fig1_clip_quantile:
                description: >
                  Fig. 1's y-range (a style choice, not from the paper) covers this quantile of the error bars (|mean| + SD);
                  bars beyond it (CR(1) near a = 0) are clipped and listed in the panel.
                $ref: "#/$defs/probability_quantile"
                default: 0.95

  loop:
    description: >
      The constants of the delayed-PID inverted-pendulum loop (Masani et al. 2014, Fig. 1
      and Appendix 2) shared by every study that uses the loop: the Masani simulation
      and its screen, the experiment's synthetic cohort, the real-data COM validation's
      synthetic lab and the identification study. (Until 2026-12 these keys lived under
      masani2014.simulation; an old config is refused with a message naming the move.)
    type: object
    additionalProperties: false
    required: [g, b, tau, derivative, screening]
    properties:
      g:
        description: Gravitational acceleration (m/s^2); standard gravity, as in Appendix 1's m g h.
        $ref: "#/$defs/positive_number"
        default: 9.81
      b:
        description: Mechanical viscosity B (N m s/rad), Appendix 2.
        type: number
        minimum: 0
        default: 5.0
      tau:
        description: Total neural time delay tau (s), Appendix 2. masani2014.simulation.run.dt must divide it.
        $ref: "#/$defs/positive_number"
        default: 0.08
      derivative:
        description: >
          The D term of the neural PID. Fig. 1 shows no derivative filter, so the
          default is the ideal derivative Kd s (the sensory noise's derivative enters
          as its increment over each step); "filtered" is Simulink's PID block,
          Kd N s / (s + N). Screening and simulation always use the same form.
        type: object
        additionalProperties: false
        required: [form, filter_n]
        properties:
          form:
            description: "ideal (Fig. 1 as drawn) or filtered (not from the paper: Simulink's default PID block)."
            enum: [ideal, filtered]
            default: ideal
          filter_n:
            description: Filter coefficient N (rad/s) of the filtered form; not from the paper (Simulink's default is 100).
            $ref: "#/$defs/positive_number"
            default: 100.0
      screening:
        description: >
          The Nyquist screen (Section 2.2.2): exact frequency response, encirclement
          count, gain margin 2 dB and phase margin 5 degrees. "Gain margin 2 dB" can be
          read two ways for this open-loop-unstable loop; both verdicts are always
          computed and reported, and gain_margin_reading picks the one that selects
          the simulated configurations.
        type: object
        additionalProperties: false
        required: [phase_margin_deg, gain_margin_db, gain_margin_reading, omega_min, omega_max, points_per_decade]
        properties:
          phase_margin_deg: {description: "Required phase margin (degrees), Section 2.2.2: at every gain crossover of the whole loop L (neural and mechanical paths, K and B included), |angle(L) + 180| >= this, so that no rotation of the curve by less can reach -1.", type: number, minimum: 0, default: 5.0}
          gain_margin_db: {description: "Required gain margin (dB), Section 2.2.2.", type: number, minimum: 0, default: 2.0}
          gain_margin_reading:
            description: >
              upper = every upper gain margin >= 2 dB (MATLAB's margin); both = every
              -180 degree crossing at least 2 dB from 0 dB, lower margins and the
              omega = 0 crossing (Ki = 0) included. Section 2.2.2 does not say which.
            enum: [upper, both]
            default: upper
          omega_min: {description: "Lowest frequency of the screening grid (rad/s); not from the paper.", $ref: "#/$defs/positive_number", default: 0.001}
          omega_max: {description: "Highest frequency (rad/s); not from the paper. Beyond it |L| must be provably below 0.5.", $ref: "#/$defs/positive_number", default: 300.0}
          points_per_decade: {description: "Logarithmic grid density; not from the paper. Crossings are refined by bisection.", type: integer, minimum: 50, default: 500}
  plot:
    description: >
      The figures' style, shared by every study (not from the papers). A study's own
      `plot` block may override `dpi`; editing it reruns only the figure rules.
    type: object
    additionalProperties: false
    required: [dpi]
    properties:
      dpi: {description: "Resolution of every PNG figure (dots per inch) unless a study's plot.dpi overrides it; not from the paper.", type: integer, minimum: 50, maximum: 1200, default: 200}
  posturography:
    description: Signal processing shared by the Masani simulation and experiment studies.
    type: object
    additionalProperties: false
    required: [differentiator]
    properties:
      differentiator:
        description: >
          The one differentiator of every derivative (COP and COM velocity, laser COM
          acceleration, jerk, torque and channel derivatives): a Butterworth low-pass
          then a backward difference. Not from the paper, which names no filter; the
          field low-passes sway at 5-10 Hz before differentiating, and a steep
          (4th-order) filter makes derivative RMS values independent of the sampling
          rate (1 ms and 0.5 ms agree). The filter is causal; its delay (26 ms) changes
          no RMS value.
        type: object
        additionalProperties: false
        required: [cutoff_hz, order]
        properties:
          cutoff_hz:
            description: Low-pass cut-off (Hz, -3 dB); not from the paper (see above).
            $ref: "#/$defs/positive_number"
            default: 10.0
          order:
            description: Butterworth order; not from the paper (see above). At least 3, so that derivative RMS values converge as dt -> 0.
            type: integer
            minimum: 3
            maximum: 8
            default: 4
  masani2014:
    description: Masani, Vette, Abe & Nakazawa 2014, "Center of pressure velocity reflects body acceleration rather than body velocity during quiet standing".
    type: object
    additionalProperties: false
    required: [simulation, experiment]
    properties:
      experiment:
        description: >
          The experimental study (Section 2.1, Figs. 2-3), rebuilt on a synthetic cohort
          (27 young, 23 elderly) measured by simulated sensors, or run on real recordings.
        type: object
        additionalProperties: false
        required: [source, seed, groups, bounds, body, noise_time_constants, protocol, sensors, analysis, plausibility]
        properties:
          source:
            description: >
              "synthetic" (the default: simulate the cohort) or the path of a folder of real
              recordings in the format of quietstance.recordings (subjects.csv and
              <id>_trial<k>.csv/.parquet); not from the paper. The folder is only read: it
              must not be, contain or lie inside an output folder (results/, logs/,
              benchmarks/, .snakemake/), and the analysis reruns when a file is added,
              removed or changed in it. A relative path resolves against the working
              directory: the checkout for `snakemake -j2` (the README's command and CI's
              reproduction), the folder given by `-d` otherwise.
            type: string
            minLength: 1
            default: synthetic
          seed: {description: "Root seed of the synthetic cohort (not from the paper).", type: integer, minimum: 0, default: 20140201}
          groups:
            description: >
              The groups of Section 2.1.1 (size, women, age, height and weight means and
              SDs) and, not from the paper, each group's controller and noise
              distributions: gains as [mean, SD] (Kp, Ki N m/rad and N m/(rad s), Kd N m s/rad,
              K N m/rad, 1/wn s), noise SDs as [median, log-SD] (n1 rad, n2 and n3 N m). The
              group difference is an input with a physiological rationale: older adults'
              torque is less steady (larger force fluctuations at the same effort, as in
              force-steadiness studies), so the fast neuro-mechanical noise n3 is 2.5 times
              larger in the elderly; gains and slow noises are the same. The analysis never
              sees these values. Each gain draw is screened (and redrawn if rejected),
              with the simulation's loop (g, b, tau, derivative) and screening settings.
              Exactly two groups: Fig. 2A's t-tests compare the first with the second, so
              the order of the groups is meaningful (reordering them reruns the cohort).
            type: object
            minProperties: 2
            maxProperties: 2
            additionalProperties:
              type: object
              additionalProperties: false
              required: [n, n_female, age, height_cm, weight_kg, gains, noise_sd]
              properties:
                n: {type: integer, minimum: 1}
                n_female: {type: integer, minimum: 0}
                age: {description: "[mean, SD] (years); each at most 130, as bounds.age (a slip of units above).", type: array, minItems: 2, maxItems: 2, items: {type: number, minimum: 0, maximum: 130.0}}
                height_cm: {description: "[mean, SD] (cm); each at most 280, as bounds.height_cm (mm given as cm above).", type: array, minItems: 2, maxItems: 2, items: {type: number, minimum: 0, maximum: 280.0}}
                weight_kg: {description: "[mean, SD] (kg); each at most 700, as bounds.weight_kg (g given as kg above).", type: array, minItems: 2, maxItems: 2, items: {type: number, minimum: 0, maximum: 700.0}}
                gains:
                  type: object
                  additionalProperties: false
                  required: [kp, ki, kd, k, inv_omega_n]
                  properties:
                    kp: {type: array, minItems: 2, maxItems: 2, items: {type: number}}
                    ki: {type: array, minItems: 2, maxItems: 2, items: {type: number}}
                    kd: {type: array, minItems: 2, maxItems: 2, items: {type: number}}
                    k: {type: array, minItems: 2, maxItems: 2, items: {type: number}}
                    inv_omega_n: {type: array, minItems: 2, maxItems: 2, items: {type: number}}
                noise_sd:
                  type: object
                  additionalProperties: false
                  required: [n1, n2, n3]
                  properties:
                    n1: {description: "[median (rad), log-SD] of the subjects' sensory noise SD; the median at most 0.1 rad (as masani2014.simulation.noise.sd.n1), the log-SD at most 2 (a factor e^2 = 7 per SD).", type: array, minItems: 2, maxItems: 2, prefixItems: [{type: number, minimum: 0, maximum: 0.1}, {type: number, minimum: 0, maximum: 2.0}]}
                    n2: {description: "[median (N m), log-SD] of the subjects' motor noise SD; the median at most 100 N m (as masani2014.simulation.noise.sd.n2), the log-SD at most 2.", type: array, minItems: 2, maxItems: 2, prefixItems: [{type: number, minimum: 0, maximum: 100.0}, {type: number, minimum: 0, maximum: 2.0}]}
                    n3: {description: "[median (N m), log-SD] of the subjects' neuro-mechanical noise SD; the median at most 100 N m (as masani2014.simulation.noise.sd.n3), the log-SD at most 2.", type: array, minItems: 2, maxItems: 2, prefixItems: [{type: number, minimum: 0, maximum: 100.0}, {type: number, minimum: 0, maximum: 2.0}]}
          bounds:
            description: >
              The range within which the synthetic cohort's age (years), height (cm) and
              weight (kg) are drawn: a draw outside is drawn again (at most 1000 times,
              then the run stops naming the group). Not from the paper: the adults of
              Section 2.1.1 (18-85 years in comparable cohorts), and heights and weights
              well beyond any adult's, so that they only catch a unit slip (metres in a
              cm key) or a typo; a group whose distribution puts under 5 % of its mass
              inside is refused before any job runs.
            type: object
            additionalProperties: false
            required: [age, height_cm, weight_kg]
            properties:
              age: {description: "Age bounds (years); not from the paper (adults). At most 130 years (the oldest person on record lived 122): a larger bound is a slip of units.", type: array, minItems: 2, maxItems: 2, items: {type: number, minimum: 0, maximum: 130.0}, default: [18.0, 100.0]}
              height_cm: {description: "Height bounds (cm); not from the paper (no adult is outside). At most 280 cm (the tallest person on record, 272 cm): larger is millimetres given as cm.", type: array, minItems: 2, maxItems: 2, items: {type: number, minimum: 0, maximum: 280.0}, default: [120.0, 220.0]}
              weight_kg: {description: "Weight bounds (kg); not from the paper (no adult is outside). At most 700 kg (the heaviest person on record, about 635 kg): larger is grams given as kg.", type: array, minItems: 2, maxItems: 2, items: {type: number, minimum: 0, maximum: 700.0}, default: [30.0, 200.0]}
            default: {age: [18.0, 100.0], height_cm: [120.0, 220.0], weight_kg: [30.0, 200.0]}
          body:
            description: The synthetic subjects' true bodies (not from the paper).
            type: object
            additionalProperties: false
            required: [laser_height_fraction, deviation_sd]
            properties:
              laser_height_fraction:
                description: >
                  Height of the laser beam (at the third lumbar vertebra) above the ankle
                  joint, as a fraction of body height; not from the paper. L3 lies about
                  0.59 H above the ankle (0.63 H above the floor in standard segment
                  tables, just above the body COM); heights are measured from the ankle,
                  the pendulum's pivot, as h = 0.520 H is.
                type: number
                exclusiveMinimum: 0
                exclusiveMaximum: 1
                default: 0.59
              deviation_sd:
                description: >
                  Relative SDs of each subject's true m, h and shape factor k from the
                  regressions of Section 2.1.3 (m = 0.971 M, h = 0.520 H, I = 0.347 M H^2, i.e. k = I/(m h^2) = 1.32); not from
                  the paper: 1 %, 2 % and 5 %, the scatter of such regressions in the
                  anthropometric literature. Set to 0 for exact anthropometry.
                type: object
                additionalProperties: false
                required: [m, h, k]
                properties:
                  m: {description: "SD of the true/estimated moving mass ratio; not from the paper. At most 0.5 (a 50 % deviation: larger is a percentage given as a fraction).", type: number, minimum: 0, maximum: 0.5, default: 0.01}
                  h: {description: "SD of the true/estimated COM height ratio; not from the paper. At most 0.5 (a 50 % deviation: larger is a percentage given as a fraction).", type: number, minimum: 0, maximum: 0.5, default: 0.02}
                  k: {description: "SD of the true/estimated shape factor ratio; not from the paper. At most 0.5 (a 50 % deviation: larger is a percentage given as a fraction).", type: number, minimum: 0, maximum: 0.5, default: 0.05}
          noise_time_constants:
            description: The time constants (s) of n1, n2, n3 for the cohort, the middle level of Appendix 2; not from the paper's experiment.
            type: array
            minItems: 3
            maxItems: 3
            items: {$ref: "#/$defs/positive_number"}
            default: [100.0, 100.0, 0.25]
          protocol:
            description: Section 2.1.2 - five 90 s trials sampled at 1 kHz.
            type: object
            additionalProperties: false
            required: [n_trials, duration, transient, fs, format]
            properties:
              n_trials: {description: "Trials per subject (Section 2.1.2: 5).", $ref: "#/$defs/positive_int", default: 5}
              duration: {description: "Trial length (s) (Section 2.1.2: 90 s).", $ref: "#/$defs/positive_number", default: 90.0}
              transient: {description: "Simulated before each recorded trial (s) and discarded; not from the paper.", type: number, minimum: 0, default: 20.0}
              fs: {description: "Sampling rate (Hz) (Section 2.1.2: 1 kHz); the real recordings must use it too.", $ref: "#/$defs/positive_number", default: 1000.0}
              format: {description: "File format of the synthetic recordings; not from the paper.", enum: [parquet, csv], default: parquet}
          sensors:
            description: >
              White sensor noise SDs (not from the paper): COP 0.05 mm and horizontal force
              0.02 N, the noise floor of a Kistler 9281B piezoelectric plate with a body on
              it; laser 10 um, the resolution class of a Keyence LK-500.
            type: object
            additionalProperties: false
            required: [cop_ap, f_ap, laser_d]
            properties:
              cop_ap: {description: "COP noise SD (m); not from the paper (see above); at most 0.01 m (above, a unit slip: um or mm given as m).", type: number, minimum: 0, maximum: 0.01, default: 5.0e-5}
              f_ap: {description: "Horizontal force noise SD (N); not from the paper (see above). At most 10 N: a lab force plate resolves well under 1 N, so larger is mN given as N.", type: number, minimum: 0, maximum: 10.0, default: 0.02}
              laser_d: {description: "Laser displacement noise SD (m); not from the paper (see above); at most 0.01 m (above, a unit slip).", type: number, minimum: 0, maximum: 0.01, default: 1.0e-5}
          analysis:
            description: The analysis of Section 2.1.3.
            type: object
            additionalProperties: false
            required: [discard_s, min_duration_s, min_group_size]
            properties:
              discard_s: {description: "Seconds left out at each end of every derived series (the differentiator's edges); not from the paper. Twice it must be shorter than min_duration_s.", type: number, minimum: 0, default: 0.5}
              min_duration_s: {description: "Shortest trial the analysis accepts (s); not from the paper.", $ref: "#/$defs/positive_number", default: 10.0}
              min_group_size: {description: "Fewest subjects per group for the t-tests of Fig. 2A; with fewer the table says 'too few subjects' instead of a p value. Not from the paper: 3, the smallest group whose SD has two degrees of freedom.", type: integer, minimum: 2, default: 3}
          plausibility:
            description: >
              Bounds every recording must respect (synthetic or real); a value outside
              stops the analysis naming the file, the column and the row. They catch
              unit slips (positions in mm for m, heights in cm, a mass in grams, forces
              in kN), a laser above the head, or a dead channel. Not from the paper:
              generous for quiet standing, where the COP cannot leave the base of support
              (a foot is about 0.25 m long), sway ranges are a few cm and the horizontal
              ground force is about 1 % of body weight. Widen a bound in config if your
              data are real and outside it; it is never widened silently.
            type: object
            additionalProperties: false
            required: [age_years, height_m, mass_kg, laser_height_fraction, cop_range_m, laser_range_m, f_ap_per_weight_max]
            properties:
              age_years: {description: "Subjects' age (years); not from the paper. At most 130 years (the oldest person on record lived 122): a larger bound is a slip of units.", type: array, minItems: 2, maxItems: 2, items: {type: number, minimum: 0, maximum: 130.0}, default: [3.0, 110.0]}
              height_m: {description: "Subjects' height (m): a height in cm is refused; not from the paper. At most 3 m (the tallest person on record, 2.72 m): larger is a height in cm or mm.", type: array, minItems: 2, maxItems: 2, items: {type: number, minimum: 0, maximum: 3.0}, default: [1.0, 2.3]}
              mass_kg: {description: "Subjects' mass (kg): a mass in grams is refused; not from the paper. At most 700 kg (the heaviest person on record, about 635 kg): larger is grams given as kg.", type: array, minItems: 2, maxItems: 2, items: {type: number, minimum: 0, maximum: 700.0}, default: [20.0, 250.0]}
              laser_height_fraction: {description: "Laser height above the ankle as a fraction of body height: the beam must hit the body, below the head; not from the paper (L3 is about 0.59). At most 1 (a fraction of body height).", type: array, minItems: 2, maxItems: 2, items: {type: number, minimum: 0, maximum: 1.0}, default: [0.2, 0.9]}
              cop_range_m: {description: "Range (max - min) of a trial's COP (m): above the maximum the positions are not in metres or the subject stepped; below the minimum the channel is dead; not from the paper (the base of support). At most 1 m: no base of support is a metre long, so larger is mm given as m.", type: array, minItems: 2, maxItems: 2, items: {type: number, minimum: 0, maximum: 1.0}, default: [1.0e-5, 0.2]}
              laser_range_m: {description: "Range (max - min) of a trial's laser displacement (m), as cop_range_m; not from the paper. At most 1 m (as cop_range_m).", type: array, minItems: 2, maxItems: 2, items: {type: number, minimum: 0, maximum: 1.0}, default: [1.0e-6, 0.2]}
              f_ap_per_weight_max: {description: "Largest |f_ap| / (M g) in a trial; not from the paper (quiet standing stays near 0.01). At most 1: a horizontal force above body weight is no quiet standing (a force in N given per weight, or a slip).", type: number, exclusiveMinimum: 0, maximum: 1.0, default: 0.1}
          plot:
            description: This study's figure style, overriding the top-level plot block (optional; not from the paper).
            type: object
            additionalProperties: false
            properties:
              dpi: {description: "This study's PNG resolution (dots per inch), overriding the top-level plot.dpi; optional; not from the paper.", type: integer, minimum: 50, maximum: 1200}
      simulation:
        description: The simulation study (Section 2.2, Fig. 1, Appendix 2).
        type: object
        additionalProperties: false
        required: [seed, pendulums, grid, noise, run, examples, stats, sensitivity, noise_map, plausibility]
        properties:
          seed:
            description: >
              Root seed (not from the paper). Each simulation draws from
              SeedSequence(seed, spawn_key=(its body, gains and noise time constants)),
              so results depend neither on -j nor on the number of chunks.
            type: integer
            minimum: 0
            default: 20140101
          pendulums:
            description: >
              The three inverted pendulums of Appendix 2 (the average, largest and
              smallest subjects): h = COM height above the ankle (m), m = mass (kg),
              inertia = moment of inertia about the ankle (kg m^2).
            type: array
            minItems: 1
            uniqueItems: true
            items:
              type: object
              additionalProperties: false
              required: [name, h, m, inertia]
              properties:
                name: {type: string, pattern: "^[A-Za-z0-9_-]+$"}
                h: {$ref: "#/$defs/positive_number"}
                m: {$ref: "#/$defs/positive_number"}
                inertia: {$ref: "#/$defs/positive_number"}
            default:
              - {name: average, h: 0.846, m: 59.2, inertia: 55.2}
              - {name: largest, h: 0.896, m: 68.8, inertia: 69.0}
              - {name: smallest, h: 0.797, m: 49.6, inertia: 41.3}
          grid:
            description: >
              The gain grid of Appendix 2: Kp (N m/rad), Ki (N m/(rad s)), Kd (N m s/rad),
              K (N m/rad) and 1/wn (s) of the NMS filter.
            type: object
            additionalProperties: false
            required: [kp, ki, kd, k, inv_omega_n]
            properties:
              kp: {description: "Neural proportional gains Kp (N m/rad), Appendix 2: 0-500 by 100.", $ref: "#/$defs/gain_list", default: [0, 100, 200, 300, 400, 500]}
              ki: {description: "Neural integral gains Ki (N m/(rad s)), Appendix 2: 0-300 by 100.", $ref: "#/$defs/gain_list", default: [0, 100, 200, 300]}
              kd: {description: "Neural derivative gains Kd (N m s/rad), Appendix 2: 0-300 by 100.", $ref: "#/$defs/gain_list", default: [0, 100, 200, 300]}
              k: {description: "Mechanical stiffness K (N m/rad), Appendix 2: 0-1000 by 100.", $ref: "#/$defs/gain_list", default: [0, 100, 200, 300, 400, 500, 600, 700, 800, 900, 1000]}
              inv_omega_n:
                description: "NMS time constants 1/wn (s), Appendix 2: 0.1-0.2 by 0.05."
                type: array
                minItems: 1
                uniqueItems: true
                items: {$ref: "#/$defs/positive_number"}
                default: [0.1, 0.15, 0.2]
          noise:
            description: >
              The three noises of Fig. 1, each first-order low-pass filtered Gaussian
              white noise (an Ornstein-Uhlenbeck process) with a time constant from
              Appendix 2 and a stationary SD.
            type: object
            additionalProperties: false
            required: [time_constants, design, sd]
            properties:
              time_constants:
                description: The time constants (s) of Appendix 2.
                type: object
                additionalProperties: false
                required: [n1, n2, n3]
                properties:
                  n1: {description: "Sensory noise n1 (s), Appendix 2.", type: array, minItems: 1, items: {$ref: "#/$defs/positive_number"}, default: [5.0, 100.0, 200.0]}
                  n2: {description: "Motor noise n2 (s), Appendix 2.", type: array, minItems: 1, items: {$ref: "#/$defs/positive_number"}, default: [5.0, 100.0, 200.0]}
                  n3: {description: "Neuro-mechanical noise n3 (s), Appendix 2.", type: array, minItems: 1, items: {$ref: "#/$defs/positive_number"}, default: [0.025, 0.25, 0.5]}
              design:
                description: >
                  levels = level i of every noise at once (3 settings); factorial = every
                  combination (27). Appendix 2 lists the levels without saying how they
                  were combined (not from the paper either way).
                enum: [levels, factorial]
                default: levels
              sd:
                description: >
                  Stationary SDs (not from the paper, which gives none): n1 in rad, n2 and n3
                  in N m. Chosen for physiological sway at the median accepted
                  configuration (Kp 100, Ki 100, Kd 200, K 600, 1/wn 0.1 s, average
                  pendulum) under the middle noise setting: the slow sensory and motor
                  noises share the COM sway equally (about 2.8 mm RMS each, 4 mm in all)
                  and the fast neuro-mechanical noise brings the COP velocity RMS to about
                  10 mm/s. They were not tuned to any correlation of the paper; the
                  sensitivity block shows how the conclusions depend on them.
                type: object
                additionalProperties: false
                required: [n1, n2, n3]
                properties:
                  n1: {description: "Sensory noise SD (rad); not from the paper (see above). At most 0.1 rad: the lean of quiet standing stays under about 0.05 rad (3 degrees), so a sensory noise of 0.1 rad or more is no sense of standing but a slip of units (5 mrad written as 5).", type: number, minimum: 0, maximum: 0.1, default: 0.005}
                  n2: {description: "Motor noise SD (N m); not from the paper (see above). At most 100 N m: the ankle torque of quiet standing varies by a few N m about its mean (m g h times a lean of a few hundredths of a radian), and 100 N m is most of the plantarflexors' whole range (a slip of 10^3, mN m given as N m).", type: number, minimum: 0, maximum: 100.0, default: 4.5}
                  n3: {description: "Neuro-mechanical noise SD (N m); not from the paper (see above). At most 100 N m (as n2: the torque of quiet standing varies by a few N m).", type: number, minimum: 0, maximum: 100.0, default: 0.2}
          run:
            description: Simulation length and step (Section 2.2.2).
            type: object
            additionalProperties: false
            required: [dt, duration, transient, chunks]
            properties:
              dt: {description: "Time step (s); not from the paper. Must divide tau; RMS values agree at 1 ms and 0.5 ms.", $ref: "#/$defs/positive_number", default: 0.001}
              duration: {description: "Analysed length of each simulation (s): 150 s, Section 2.2.2.", $ref: "#/$defs/positive_number", default: 150.0}
              transient: {description: "Initial transient simulated and discarded (s); not from the paper. Noises start stationary; 20 s lets the loop settle.", type: number, minimum: 0, default: 20.0}
              chunks: {description: "Number of scatter jobs the simulations are split into (a workflow knob, not from the paper; the default of the masani2014_grid scatter, which --set-scatter masani2014_grid=N overrides from the command line); results do not depend on it.", type: integer, minimum: 1, maximum: 1000, default: 2}
          examples:
            description: >
              The configurations whose full time series are kept (not from the paper, which
              does not say which it plotted): the first is drawn in Fig. 5A and the sway
              figure. Each must be in the grid and accepted by the screen.
            type: object
            additionalProperties: false
            required: [configurations, window, stride]
            properties:
              configurations:
                description: "Example configurations: pendulum name, gains (Kp N m/rad, Ki N m/(rad s), Kd N m s/rad, K N m/rad), 1/wn (s) and the 0-based noise setting, each once; not from the paper."
                type: array
                minItems: 1
                uniqueItems: true
                items:
                  type: object
                  additionalProperties: false
                  required: [pendulum, kp, ki, kd, k, inv_omega_n, noise_setting]
                  properties:
                    pendulum: {type: string}
                    kp: {type: number}
                    ki: {type: number}
                    kd: {type: number}
                    k: {type: number}
                    inv_omega_n: {type: number}
                    noise_setting: {type: integer, minimum: 0}
                default:
                  - {pendulum: average, kp: 100, ki: 100, kd: 200, k: 600, inv_omega_n: 0.1, noise_setting: 1}
                  - {pendulum: largest, kp: 0, ki: 0, kd: 300, k: 900, inv_omega_n: 0.1, noise_setting: 1}
                  - {pendulum: smallest, kp: 100, ki: 300, kd: 200, k: 400, inv_omega_n: 0.1, noise_setting: 1}
              window: {description: "Seconds of series kept from the start of the analysed window; not from the paper.", $ref: "#/$defs/positive_number", default: 20.0}
              stride: {description: "Keep every stride-th sample of the example series; not from the paper.", type: integer, minimum: 1, default: 5}
          stats:
            description: The tests of Fig. 5B (Section 2.2.2).
            type: object
            additionalProperties: false
            required: [alpha]
            properties:
              alpha:
                description: Significance level of the Wilcoxon signed-rank tests after Bonferroni correction (Section 2.2.2, p < 0.05).
                type: number
                exclusiveMinimum: 0
                exclusiveMaximum: 1
                default: 0.05
          sensitivity:
            description: >
              Noise-amplitude mixes for the sensitivity analysis (not from the paper): every
              combination of these factors on the three SDs (3^3 = 27 mixes by default),
              computed exactly from the same simulations.
            type: object
            additionalProperties: false
            required: [scales]
            properties:
              scales: {description: "Factors on each noise SD, each once; not from the paper.", type: array, minItems: 1, uniqueItems: true, items: {$ref: "#/$defs/positive_number"}, default: [0.25, 1.0, 4.0]}
          noise_map:
            description: >
              The map of the noise mixes under which each simulation claim holds (not
              from the paper, which gives no noise amplitudes). Correlations across
              simulations and the term ratios of Fig. 5 do not change when the three SDs
              are scaled together, so the map spans two ratios: sigma2/sigma1 (motor over
              sensory noise, N m/rad) and sigma3/sigma2 (neuro-mechanical over motor
              noise), log-spaced. Each mix keeps the geometric mean of the three SDs
              relative to the configured ones (masani2014.simulation.noise.sd, all > 0)
              at 1, so the RMS values are at the configured overall scale. Computed from
              the stored covariances: no new simulation. The defaults span four decades
              around the configured ratios (900 N m/rad and 0.044) and the synthetic
              cohort's.
            type: object
            additionalProperties: false
            required: [rho21, rho32]
            properties:
              rho21:
                description: "sigma2/sigma1 (N m/rad): log-spaced from min to max in n steps; not from the paper."
                $ref: "#/$defs/log_axis"
                default: {min: 10.0, max: 1.0e+5, n: 48}
              rho32:
                description: "sigma3/sigma2 (dimensionless): log-spaced from min to max in n steps; not from the paper."
                $ref: "#/$defs/log_axis"
                default: {min: 1.0e-3, max: 10.0, n: 48}
          plausibility:
            description: >
              Physically possible sway (not from the paper, which did not check it). The
              COP cannot leave the base of support: a simulation whose COP RMS, or whose
              expected largest COP excursion over the analysed window (Rice's crossing
              rate from the COP and COP-velocity RMS, with the Cartwright and
              Longuet-Higgins peak factor), exceeds max_excursion_m at the configured
              noise is counted as implausible (tables/plausibility.csv).
            type: object
            additionalProperties: false
            required: [max_excursion_m, exclude]
            properties:
              max_excursion_m:
                description: >
                  Largest possible COP excursion about its mean (m). Default 0.125 m,
                  half the length of a 0.25-m foot (foot length is 0.152 of body height,
                  Drillis, Contini and Bluestein 1964, Artificial Limbs 8:44-66; 0.25 m
                  for the 1.65-m adult of the pendulums): the most lenient case, with the
                  mean COP at mid-foot; not from the paper. At most 1 m: no foot is a
                  metre long, so a larger value is millimetres or centimetres given as
                  metres (125 for 0.125 m).
                type: number
                exclusiveMinimum: 0
                maximum: 1.0
                default: 0.125
              exclude:
                description: >
                  Leave the implausible simulations out of Figs. 4-5 and their tables
                  (and, in the noise map, those implausible at each mix); not from the
                  paper, which kept every accepted loop: default false. The claims report
                  gives the conclusions under both settings (tables/sway_settings.csv).
                type: boolean
                default: false
          plot:
            description: This study's figure style, overriding the top-level plot block (optional; not from the paper).
            type: object
            additionalProperties: false
            properties:
              dpi: {description: "This study's PNG resolution (dots per inch), overriding the top-level plot.dpi; optional; not from the paper.", type: integer, minimum: 50, maximum: 1200}
  realdata:
    description: >
      Real recordings (not from either paper): Masani et al.'s analysis of Section
      2.1.3 run unchanged on force-plate-only data, with the COM estimated from the
      plate, and the COM estimators checked on the synthetic lab where the truth is
      known.
    type: object
    additionalProperties: false
    required: [hbedb, measures, com_validation]
    properties:
      hbedb:
        description: >
          The Human Balance Evaluation Database (Santos & Duarte 2016, PeerJ 4:e2648;
          CC BY 4.0): BDSinfo.txt and the BDSnnnnn.txt trial files of a folder. Not from
          the paper; Masani et al.'s condition (eyes open, firm surface) by default.
        type: object
        additionalProperties: false
        required: [source, vision, surface, group_column, groups, com_estimator, analysis, plausibility, chunks]
        properties:
          source:
            description: >
              The HBEDB folder (BDSinfo.txt, and the trial files there or in data/,
              .txt or .txt.gz); not from the paper. By default the sample shipped in
              data/hbedb_sample (all 60 trials of subjects 1-5: the four conditions,
              three trials each, with their metadata); the full download (1,930 trials) works
              too. The folder is only read: it must not be, contain or lie inside an
              output folder. A relative path resolves against the working directory:
              the checkout for `snakemake -j2` (the README's command and CI's
              reproduction, where data/hbedb_sample is the shipped sample), the folder
              given by `-d` otherwise (link or copy data/ there, or give an absolute
              path).
            type: string
            minLength: 1
            default: data/hbedb_sample
          vision:
            description: "The vision conditions analysed (the database's Open/Closed); not from the paper: Masani et al.'s subjects stood with eyes open (Section 2.1.2)."
            type: array
            minItems: 1
            uniqueItems: true
            items: {enum: [Open, Closed]}
            default: [Open]
          surface:
            description: "The surfaces analysed (Firm/Foam); not from the paper: Masani et al.'s subjects stood on the force plate itself (Section 2.1.2)."
            type: array
            minItems: 1
            uniqueItems: true
            items: {enum: [Firm, Foam]}
            default: [Firm]
          group_column: {description: "The metadata column of a subject's group; not from the paper (the database's AgeGroup: Young < 60 y, Old >= 60 y).", type: string, minLength: 1, default: AgeGroup}
          groups:
            description: "The two groups compared (Fig. 2A's analogue: the first against the second), values of group_column; not from the paper."
            type: array
            minItems: 2
            maxItems: 2
            uniqueItems: true
            items: {type: string, minLength: 1}
            default: [Young, Old]
          com_estimator:
            description: >
              How the COM is estimated from the force plate; not from the paper, which
              had a laser. "lowpass": the gravity-line filter of the COP (Caron et al.
              1997), the default because it is the more accurate on the synthetic lab
              (realdata.com_validation: median RMS error 0.6 % of the COM's RMS
              against 2.8 % at 100 Hz and 3.9 % at 1 kHz; a single pendulum, the filter's own model,
              so this favours it); "integration": the zero-point-to-zero-point double
              integration of f_AP / m (Zatsiorsky & King 1998), with which Eqs. (1)-(2)
              are also checked (with the low-pass COM they hold by construction).
            enum: [lowpass, integration]
            default: lowpass
          analysis:
            description: The analysis of Section 2.1.3 on the database's trials.
            type: object
            additionalProperties: false
            required: [discard_s, min_duration_s, min_group_size]
            properties:
              discard_s: {description: "Seconds left out at each end of Masani's series (the filters' edges); not from the paper. The COP speed and ellipse use the whole trial, as the database's authors do.", type: number, minimum: 0, default: 0.5}
              min_duration_s: {description: "Shortest trial accepted (s); not from the paper.", $ref: "#/$defs/positive_number", default: 10.0}
              min_group_size: {description: "Fewest subjects per group for a t-test (else 'too few subjects'); not from the paper.", type: integer, minimum: 2, default: 3}
          plausibility:
            description: >
              Bounds every HBEDB trial must respect (as masani2014.experiment.plausibility,
              for a force plate alone); a value outside stops the run naming the file,
              the column and the row. Not from the paper: the database's adults, a
              COP that stays within the base of support, a horizontal force near 1 %
              and a vertical force near 100 % of body weight (below half of it the
              subject stepped off the plate). Widen a bound here if your data are real
              and outside it.
            type: object
            additionalProperties: false
            required: [age_years, height_m, mass_kg, cop_range_m, f_ap_per_weight_max, f_z_per_weight]
            properties:
              age_years: {description: "Subjects' age (years); not from the paper. At most 130 years (the oldest person on record lived 122): a larger bound is a slip of units.", type: array, minItems: 2, maxItems: 2, items: {type: number, minimum: 0, maximum: 130.0}, default: [3.0, 110.0]}
              height_m: {description: "Subjects' height (m); not from the paper. At most 3 m (the tallest person on record, 2.72 m): larger is a height in cm or mm.", type: array, minItems: 2, maxItems: 2, items: {type: number, minimum: 0, maximum: 3.0}, default: [1.0, 2.3]}
              mass_kg: {description: "Subjects' mass (kg); not from the paper. At most 700 kg (the heaviest person on record, about 635 kg): larger is grams given as kg.", type: array, minItems: 2, maxItems: 2, items: {type: number, minimum: 0, maximum: 700.0}, default: [20.0, 250.0]}
              cop_range_m: {description: "Range of a trial's AP COP (m); not from the paper (the base of support). At most 1 m: no base of support is a metre long, so larger is mm given as m.", type: array, minItems: 2, maxItems: 2, items: {type: number, minimum: 0, maximum: 1.0}, default: [1.0e-5, 0.2]}
              f_ap_per_weight_max: {description: "Largest |f_ap| / (M g); not from the paper (quiet standing: about 0.01; the plate's offset included). At most 1: a horizontal force above body weight is no quiet standing.", type: number, exclusiveMinimum: 0, maximum: 1.0, default: 0.1}
              f_z_per_weight: {description: "Range of f_z / (M g) (the vertical force per body weight); not from the paper: below 0.5 the subject stepped off, and a foam pad weighs a few kg. At most 10: ten body weights on the plate is no standing subject (a mass in g, or a force in N given per weight).", type: array, minItems: 2, maxItems: 2, items: {type: number, minimum: 0, maximum: 10.0}, default: [0.5, 1.5]}
          chunks: {description: "Jobs the trials are measured in (a workflow knob, not from the paper; results do not depend on it).", type: integer, minimum: 1, maximum: 100, default: 2}
          plot:
            description: This study's figure style, overriding the top-level plot block (optional; not from the paper).
            type: object
            additionalProperties: false
            properties:
              dpi: {description: "This study's PNG resolution (dots per inch), overriding the top-level plot.dpi; optional; not from the paper.", type: integer, minimum: 50, maximum: 1200}
      measures:
        description: >
          The field's standard COP measures (issue 23; not from the paper): every
          measure of quietstance.posturography.measures (the HBEDB authors' three,
          Quijoux et al. 2021's 72, sample entropy, DFA, rambling-trembling and Masani's
          COP-COM measures) of every selected trial of realdata.hbedb's folder, under each
          convention, into results/realdata/hbedb/tables/measures.csv; the group
          comparisons the HBEDB design allows; a stabilogram of one trial; the measures
          checked against the HBEDB authors' BDSinfoCOP.txt and Quijoux's code's output.
        type: object
        additionalProperties: false
        required: [vision, surface, conventions, com_estimator, factors, correction, min_group_size, stabilogram, chunks]
        properties:
          vision:
            description: "Vision conditions measured (the HBEDB's Open/Closed); not from the paper: all of them, so that vision can be compared."
            type: array
            items: {enum: [Open, Closed]}
            minItems: 1
            uniqueItems: true
            default: [Open, Closed]
          surface:
            description: "Surfaces measured (the HBEDB's Firm/Foam); not from the paper: all of them, so that surface can be compared."
            type: array
            items: {enum: [Firm, Foam]}
            minItems: 1
            uniqueItems: true
            default: [Firm, Foam]
          conventions:
            description: >
              The conventions every measure is computed under (quietstance.posturography.
              conventions); not from the paper. "hbedb": the HBEDB authors' (the COP as
              published, already low-passed at 10 Hz by them, centred; their COPvelo,
              COParea, COPmfreq reproduced); "quijoux2021": Quijoux et al. 2021's code at
              its defaults (centred, its artefact purge, SWARII resampling to 25 Hz, a
              4th-order zero-phase 10 Hz Butterworth); "raw": no resampling, no filtering,
              not centred.
            type: array
            items: {enum: [raw, hbedb, quijoux2021]}
            minItems: 1
            uniqueItems: true
            default: [hbedb, quijoux2021]
          com_estimator:
            description: "The force-plate COM of the COP-COM measures (as realdata.hbedb.com_estimator): lowpass (the gravity-line filter, Caron et al. 1997) or integration (of f_AP / m, Zatsiorsky & King 1998); not from the paper."
            enum: [lowpass, integration]
            default: lowpass
          factors:
            description: >
              The comparisons, on subject means; not from the paper. age_group: the
              metadata's AgeGroup (Young < 60 y, Old >= 60 y), between subjects (Welch's
              t and Hedges' g; a single-case t, Crawford & Howell 1998, when a group has one
              subject, as the shipped sample's Old group does); vision (Open vs Closed)
              and surface (Firm vs Foam), within subjects (paired t and Cohen's d_z).
            type: array
            items: {enum: [age_group, vision, surface]}
            minItems: 1
            uniqueItems: true
            default: [age_group, vision, surface]
          correction:
            description: "The multiple-comparison correction over the measures of each factor and convention: holm (Holm 1979, family-wise) or fdr (Benjamini & Hochberg 1995); not from the paper."
            enum: [holm, fdr]
            default: holm
          min_group_size:
            description: "Fewest subjects per group (between) or with both levels (within) for a test; below it the row says why instead of a p-value; not from the paper."
            type: integer
            minimum: 1
            default: 2
          stabilogram:
            description: "The one trial drawn as a stabilogram (statokinesigram with both 95 % ellipses, sway density, diffusion plot, spectrum); not from the paper."
            type: object
            additionalProperties: false
            required: [trial, convention, sway_density_radius_mm, max_lag_s]
            properties:
              trial: {description: "The trial drawn (BDSinfo.txt's Trial, e.g. BDS00001); it must be among the measured ones; not from the paper.", type: string, minLength: 1, default: BDS00001}
              convention: {description: "The COP preparation of the drawn curves; not from the paper.", enum: [raw, hbedb, quijoux2021], default: quijoux2021}
              sway_density_radius_mm: {description: "The sway-density radius (mm); not from the paper: Quijoux et al.'s default 0.3 cm (Baratto et al. 2002 use 2.5 mm).", type: number, exclusiveMinimum: 0, maximum: 50, default: 3.0}
              max_lag_s: {description: "The diffusion plot's longest lag (s); not from the paper: Collins & De Luca 1993 use 10 s.", type: number, exclusiveMinimum: 0, maximum: 30, default: 10.0}
          chunks:
            description: "Jobs the measured trials are split into (a scatter); not from the paper: a workflow knob, results do not depend on it; at most the number of trials."
            type: integer
            minimum: 1
            maximum: 100
            default: 2
          plot:
            description: This study's figure style, overriding the top-level plot block (optional; not from the paper).
            type: object
            additionalProperties: false
            properties:
              dpi: {description: "This study's PNG resolution (dots per inch), overriding the top-level plot.dpi; optional; not from the paper.", type: integer, minimum: 50, maximum: 1200}
      com_validation:
        description: >
          The force-plate COM estimators checked where the truth is known: subjects of
          the synthetic cohort (masani2014.experiment), recorded anew as in the lab with
          their true COM kept. Not from the paper.
        type: object
        additionalProperties: false
        required: [subjects_per_group, n_trials, duration, rates, seed]
        properties:
          subjects_per_group: {description: "The first subjects of each synthetic group used; not from the paper.", $ref: "#/$defs/positive_int", default: 5}
          n_trials: {description: "Trials per subject; not from the paper.", $ref: "#/$defs/positive_int", default: 2}
          duration: {description: "Trial length (s); not from the paper (the HBEDB's 60 s).", $ref: "#/$defs/positive_number", default: 60.0}
          rates:
            description: "Sampling rates at which the estimators are checked (Hz): the lab's, and the HBEDB's 100 Hz after a 10 Hz low-pass; not from the paper. Each must divide masani2014.experiment.protocol.fs."
            type: array
            minItems: 1
            uniqueItems: true
            items: {$ref: "#/$defs/positive_number"}
            default: [1000.0, 100.0]
          seed: {description: "Root seed of the validation's recordings (not from the paper).", type: integer, minimum: 0, default: 20160101}
          plot:
            description: This study's figure style, overriding the top-level plot block (optional; not from the paper).
            type: object
            additionalProperties: false
            properties:
              dpi: {description: "This study's PNG resolution (dots per inch), overriding the top-level plot.dpi; optional; not from the paper.", type: integer, minimum: 50, maximum: 1200}
  identification:
    description: >
      The bridge between the papers (not from the paper: neither does it). Each subject
      of the synthetic cohort (the Masani experiment's groups, body, screen and seed) is
      simulated without sensor noise, measured at every cell of a sensor-noise grid, and
      identified from unperturbed sway by Lee et al.'s delay-free model (model 1: x =
      (theta, theta'), CR(m) and OLS, K = B^+(A_passive - A)) and by Masani et al.'s
      delayed PID with the neuromuscular filter (model 2: OLS and a lagged-instrument
      correlation estimator; tau known, 1/wn chosen by fit), with the body from
      anthropometry only; then the HBEDB sample. True values: model 2's are the gains;
      model 1's delay-free "effective" stiffness and damping are defined as K_eff = K +
      Kp and B_eff = B + Kd (the proportional and velocity gains without the delay and
      the filter), so that the delay-free model's bias is its error without sensor
      noise.
    type: object
    additionalProperties: false
    required: [seed, fs, recording, n_trials, durations, transient, designs, white_sd_n3, sensors, default_sensors, model1, model2, identifiable_se, ml, variant, min_group_size, references, chunks, realdata_ml]
    properties:
      seed: {description: "Root seed of the simulations and the sensor noise; not from the paper.", type: integer, minimum: 0, default: 20210301}
      fs:
        description: >
          Recording and identification rate (Hz); not from the paper. 100 Hz is the
          HBEDB's rate and the usual force-plate rate; tau (loop.tau)
          must be a whole number of samples. The Cramer-Rao bound of model 2 does not
          depend on it (the information is in the sway band).
        $ref: "#/$defs/positive_number"
        default: 100.0
      recording:
        description: >
          How the synthetic subjects are recorded; not from the paper. "lab" (the
          default): a body moves between samples, so the loop is simulated at a fine
          step (dt) and recorded as a lab records it, through its low-pass and then at
          fs (quietstance.simulation.lab_record); the sensor noise of the grid is added
          to the recorded samples. "sampled": the loop simulated at 1/fs without a
          filter, its controller constant between samples, the design of earlier
          versions, kept for the record: the zero-order-hold regressors of model 2 are
          exact for it and for no body (on a continuous one they split K from Kp and B
          from Kd by tens of %: tests/test_continuous_identification.py).
        type: object
        additionalProperties: false
        required: [design, dt, lowpass]
        properties:
          design: {description: "lab or sampled (above); not from the paper (neither paper simulates a recording).", enum: [lab, sampled], default: lab}
          dt:
            description: >
              The lab design's simulation step (s); not from the paper: the Masani
              simulation's
              (masani2014.simulation.run.dt, 1 ms); tau and 1/fs must be whole numbers
              of it. Unused by the sampled design. Its white-design torque noise keeps
              the density of white_sd_n3 at fs (per step white_sd_n3 / sqrt(fs dt)).
            type: number
            exclusiveMinimum: 0
            maximum: 0.1
            default: 0.001
          lowpass:
            description: >
              The lab's filter before sampling, on every channel: a Butterworth low-pass;
              not from the paper (Masani et al. or Lee et al.). The default is the
              HBEDB's acquisition (Santos & Duarte 2016, PeerJ
              4:e2648, and the database's PhysioNet description,
              doi:10.13026/C2WW2W: sampled at 100 Hz and low-pass filtered at 10 Hz, a
              4th-order zero-lag Butterworth; data/hbedb_sample/README.md). "Zero-lag"
              is read as scipy.signal.sosfiltfilt of a 4th-order design (forward and
              backward, squared magnitude), as the COM validation's downsampling does;
              the paper does not say whether its order counts both passes. Applied at
              the simulation step, so it is also the anti-alias filter.
            type: object
            additionalProperties: false
            required: [cutoff_hz, order, zero_phase]
            properties:
              cutoff_hz: {description: "Cutoff (Hz), below fs / 2; not from the paper: the HBEDB's 10 Hz (Santos & Duarte 2016).", type: number, exclusiveMinimum: 0, default: 10.0}
              order: {description: "Butterworth order (of each pass when zero-phase); not from the paper: the HBEDB's 4 (Santos & Duarte 2016).", type: integer, minimum: 1, maximum: 12, default: 4}
              zero_phase: {description: "Forward and backward (no lag, the HBEDB's offline zero-lag filter, Santos & Duarte 2016) or once forward (an analog anti-alias filter's lag); not from the paper.", type: boolean, default: true}
            default: {cutoff_hz: 10.0, order: 4, zero_phase: true}
        default: {design: lab, dt: 0.001, lowpass: {cutoff_hz: 10.0, order: 4, zero_phase: true}}
      n_trials: {description: "Trials per subject, pooled; not from the paper (Masani et al. recorded five).", type: integer, minimum: 1, maximum: 100, default: 5}
      durations:
        description: >
          Trial lengths (s), at least two; not from the paper. 60 s is a common clinical
          trial and the HBEDB's; 300 s a long laboratory one. The trials are simulated
          at the longest and cut.
        type: array
        minItems: 2
        uniqueItems: true
        items: {$ref: "#/$defs/positive_number"}
        default: [60.0, 300.0]
      transient: {description: "Simulated start discarded (s); not from the paper.", type: number, minimum: 0, default: 20.0}
      designs:
        description: >
          Process-noise designs, each reported; not from the paper. "white": white
          neuro-mechanical torque noise only (n3 at each sample), the assumption under
          which OLS of model 2 and both of Lee's estimators are consistent; "cohort":
          the subject's own noises of the Masani experiment (slow sensory and motor
          noise, 0.25-s neuro-mechanical noise), under which no estimator here is.
        type: array
        minItems: 1
        uniqueItems: true
        items: {enum: [white, cohort]}
        default: [white, cohort]
      white_sd_n3:
        description: >
          SD of the white design's torque noise per sample (N m); not from the paper.
          15 N m at 100 Hz gives a COM sway of about 5 mm RMS, as the cohort's (so that
          the laser noise is as large relative to the sway); white torque noise makes
          the COP a white noise of several centimetres per second, which no person
          sways with: the design is the estimators' best case, not a model of sway.
          At most 1000 N m per sample: above, a single sample's torque noise exceeds
          the ankle's whole range (about 150 N m) many times over, a slip of units.
        type: number
        exclusiveMinimum: 0
        maximum: 1000.0
        default: 15.0
      sensors:
        description: >
          The sensor-noise grid (white noise SD, m); not from the paper. Laser: 0, the
          experiment's 10 um and 100 um; COP: 0, the experiment's 50 um and 500 um
          (masani2014.experiment.sensors gives the defaults' reasons).
        type: object
        additionalProperties: false
        required: [laser_d, cop_ap]
        properties:
          laser_d: {description: "Laser displacement noise SDs (m); not from the paper. At most 0.01 m: a sway of millimetres under centimetres of noise is a unit slip (um or mm given as m).", type: array, minItems: 1, uniqueItems: true, items: {type: number, minimum: 0, maximum: 0.01}, default: [0.0, 1.0e-5, 1.0e-4]}
          cop_ap: {description: "COP noise SDs (m); not from the paper. At most 0.01 m (a unit slip above).", type: array, minItems: 1, uniqueItems: true, items: {type: number, minimum: 0, maximum: 0.01}, default: [0.0, 5.0e-5, 5.0e-4]}
      default_sensors:
        description: "The grid cell of the headline numbers, the scatter and the group tests, where 1/wn is chosen; each a value of its grid; not from the paper."
        type: object
        additionalProperties: false
        required: [laser_d, cop_ap]
        properties:
          laser_d: {description: "Laser noise SD (m); not from the paper; at most 0.01 m.", type: number, minimum: 0, maximum: 0.01, default: 1.0e-5}
          cop_ap: {description: "COP noise SD (m); not from the paper; at most 0.01 m.", type: number, minimum: 0, maximum: 0.01, default: 5.0e-5}
        default: {laser_d: 1.0e-5, cop_ap: 5.0e-5}
      model1:
        description: "Model 1, Lee et al.'s delay-free fit (quietstance.identification.delay_free): its CR(m) estimator (Lee et al., Eq. 9); formerly identification.method1."
        type: object
        additionalProperties: false
        required: [m, first_lag]
        properties:
          m: {description: "CR's lag pairs (Lee et al. use 10 on their DIP, Fig. 4).", type: integer, minimum: 1, maximum: 100, default: 10}
          first_lag:
            description: >
              CR's first lag; not from the paper (Lee et al. start at 1, where the
              measured velocity is a state). Our velocity is the backward difference of
              the noisy lean, whose noise is correlated over one sample: R(1) is biased,
              R(2) on are not.
            type: integer
            minimum: 1
            maximum: 10
            default: 2
      model2:
        description: "Model 2, Masani et al.'s delayed PID with the NMS filter (quietstance.identification.controller): its OLS and IV estimation; not from the paper; formerly identification.method2."
        type: object
        additionalProperties: false
        required: [inv_omega_n_grid, hold, torque_lags, discard_s]
        properties:
          inv_omega_n_grid:
            description: "Candidate 1/wn (s), linearly spaced from min to max in n steps; the cohort's 1/wn are N(0.1 s, 0.01 s); not from the paper."
            type: object
            additionalProperties: false
            required: [min, max, n]
            properties:
              min: {description: "Smallest candidate 1/wn (s); not from the paper.", type: number, exclusiveMinimum: 0, default: 0.06}
              max: {description: "Largest candidate 1/wn (s); not from the paper.", type: number, exclusiveMinimum: 0, default: 0.14}
              n: {description: "Number of candidates; not from the paper.", type: integer, minimum: 1, maximum: 200, default: 9}
            default: {min: 0.06, max: 0.14, n: 9}
          hold:
            description: >
              The NMS filter's discretisation in the delayed regressors
              (quietstance.identification.regressors.HOLDS); not from the paper.
              "foh", the first-order (triangle) hold: exact for a lean linear between
              samples, as a body low-passed well below fs / 2 nearly is (on Masani's
              loop integrated in continuous time, recorded at 100 Hz through the
              HBEDB's filter, with a noise-free torque, every gain within 0.3 % by
              OLS); the lean instruments then stop at tau fs - 1. "zoh": exact for the
              sampled design only (on the same continuous recordings K +9 %, Kp -52 %,
              B -47 %). Also used on the HBEDB.
            enum: [foh, zoh]
            default: foh
          torque_lags:
            description: "Instrument lags of the torque (samples, >= 1); the lean's are 3..tau fs - 1 with the first-order hold, 3..tau fs with the ZOH (shorter and longer ones share sensor noise with the regressors: the rate's second-order difference spans samples k-2..k, the delayed terms k-tau fs and before, k-tau fs-1 with the ZOH); not from the paper."
            type: array
            minItems: 1
            uniqueItems: true
            items: {type: integer, minimum: 1, maximum: 1000}
            default: [1, 2, 3, 5, 8, 13]
          discard_s: {description: "Start of each trial left out (s), beyond the delay; not from the paper.", type: number, minimum: 0, default: 1.0}
      identifiable_se:
        description: >
          A gain counts as distinguishable when its Cramer-Rao relative SE at the
          record length is at most this fraction; not from the paper.
        type: number
        exclusiveMinimum: 0
        maximum: 1
        default: 0.1
      ml:
        description: >
          The spectral maximum-likelihood (Whittle) fit of each subject's whole loop
          (quietstance.identification.whittle.fit_whittle; issue 22, point 4), not from
          the paper: the default cohort's recorded lean at the default laser noise
          (default_sensors.laser_d; the regressions' own data at that cell, over the
          laser height) is fitted under each fit below, beside the Cramer-Rao bound of
          the same design at the subject's truth (whittle_bound.whittle_crlb, the true
          body, the same free parameters). The noise model follows the design: "white"
          holds n1 and n2 at 0 (known absent) and fits the white torque noise's SD;
          "cohort" fits the three amplitudes with the time constants
          masani2014.experiment.noise_time_constants. The five gains and the white
          sensor noise's SD are always free (the sensor's held at 0 if the laser is
          noise-free). The lab's filter given to the fit is recording.lowpass at the
          simulation step (filter_rate = 1 / recording.dt), none for the sampled
          recording. The variant cohort is not fitted. Run in the identify jobs, so the
          simulated trials are reused.
        type: object
        additionalProperties: false
        required: [fits, n_starts, max_relative_se, bin_width, taper, targets]
        properties:
          fits:
            description: >
              The fits, each reported; not from the paper. A fit takes the first
              n_trials trials (at most identification.n_trials) cut to duration s (at
              most the longest of identification.durations). hold: "truth" holds tau and
              1/wn at the subject's own values (the calibration reading: what the
              reviewer's bound with "tau and 1/wn known" assumes); "population" at the
              population's (the loop's tau, loop.tau, and the cohort groups' mean 1/wn,
              weighted by their sizes: what a lab knows); "free" estimates both. body:
              "truth" gives the fit the subject's own m, h and I; "anthropometric" the
              regression from mass and height (Masani et al. 2014, Section 2.1.3), as
              the regressions use. The defaults: the calibration case, the lab's case,
              everything free (each at the issue's 5 x 300 s), and the HBEDB-like
              design (3 x 60 s, what the HBEDB records per condition, with the lab's
              knowledge).
            type: array
            minItems: 1
            items:
              type: object
              additionalProperties: false
              required: [name, n_trials, duration, hold, body]
              properties:
                name: {description: "The fit's name in the tables and figures (distinct); not from the paper.", type: string, pattern: "^[A-Za-z0-9_.+-]+$", default: 5x300_truth}
                n_trials: {description: "Trials pooled (the first ones); not from the paper.", type: integer, minimum: 1, maximum: 100, default: 5}
                duration: {description: "Length of each trial (s), from its start; at least 5 s (the Whittle fit's shortest trial, which must resolve the sway below 1 Hz); not from the paper.", type: number, minimum: 5.0, default: 300.0}
                hold: {description: "Where tau and 1/wn are held (above); not from the paper.", enum: [truth, population, free], default: truth}
                body: {description: "The pendulum given to the fit (above); not from the paper. The subject's own is named 'truth', not 'true', which YAML would read as a boolean.", enum: [truth, anthropometric], default: truth}
            default:
              - {name: 5x300_truth, n_trials: 5, duration: 300.0, hold: truth, body: truth}
              - {name: 5x300_population, n_trials: 5, duration: 300.0, hold: population, body: anthropometric}
              - {name: 5x300_free, n_trials: 5, duration: 300.0, hold: free, body: truth}
              - {name: hbedb_3x60, n_trials: 3, duration: 60.0, hold: population, body: anthropometric}
          inputs:
            description: >
              How the fits read what they are given rather than estimate; not from the
              paper. "uncertain" (default): a population fit's held 1/wn is the
              population's (its SD the cohort groups' spread of 1/wn about their pooled
              mean, masani2014.experiment.groups) and an anthropometric body misses the
              subject's by the cohort's own errors (masani2014.experiment.body.
              deviation_sd: m, h and the shape I / (m h^2)); those fits' SEs and
              intervals include that uncertainty (the plug-in covariance, the delta
              method: identification.whittle_inputs.input_uncertainty), and their bound
              is the design's with those inputs so known (a van Trees bound). The
              torque-noise level and K + Kp scale with m g h: a 2 % error in it is two
              of K + Kp's SEs from 5 x 300 s, so intervals that take the body as exact
              cover the truth in about half the subjects. "exact": the inputs taken as
              known (the earlier reading, for the record).
            enum: [uncertain, exact]
            default: uncertain
          n_starts:
            description: >
              Starts of each fit, the best likelihood kept (all reported: the winning
              start's index is a column); not from the paper. The first is Masani et
              al.'s average loop (whittle.DEFAULT_START), the others uniform within the
              fit's bounds (whittle.DEFAULT_BOUNDS, the config's gain grid widened),
              seeded by the study's seed, the subject, the design and the fit. 4, as
              the tool's default: the K - Kp and B - Kd ridges are flat, and one start
              can stop on them.
            type: integer
            minimum: 1
            maximum: 50
            default: 4
          max_relative_se:
            description: >
              A quantity whose Cramer-Rao relative SE exceeds this is "not identifiable"
              (the fit's own reading of its SE, and the summary's verdict from the
              bound at the truth), and the tables say so beside its number; not from
              the paper: 0.3, issue 22's line ("for every quantity whose bound is below
              30 %"). Its 95 % interval then spans more than +-60 % of the value.
            type: number
            exclusiveMinimum: 0
            maximum: 10
            default: 0.3
          bin_width:
            description: >
              Relative width of the log-spaced bins the periodogram's ordinates are
              pooled in (fit_whittle's bin_width; 0 fits every ordinate); not from the
              paper: 0.02, the tool's default, an error of order bin_width^2 in the
              log-spectrum's curvature for a tenfold faster fit.
            type: number
            minimum: 0
            maximum: 0.5
            default: 0.02
          taper:
            description: >
              The Tukey taper's tapered fraction of each trial (fit_whittle's taper; 0
              none, 1 Hann); not from the paper: 0.2, the tool's default: the
              untapered periodogram's leakage from the sway's peak swamps the spectrum's
              weak ends (the integral action's dip, the sensor floor) and biases the
              fit there by many SEs. The fit's SEs are inflated by the taper's variance
              factor (1.12 at 0.2); the bound it is compared with is not.
            type: number
            minimum: 0
            maximum: 1
            default: 0.2
          targets:
            description: >
              Issue 22's targets for the ML fit, judged in ml_targets.csv (pass or
              fail; nothing is tuned to pass) and again, at the issue's own numbers, in
              the claims; not from the paper.
            type: object
            additionalProperties: false
            required: [max_k_plus_kp_error_pct, max_spread_to_crlb, coverage]
            properties:
              max_k_plus_kp_error_pct: {description: "Under the cohort's coloured noise with tau and 1/wn held at the population's (every 'population' fit), ML's median |error| of K + Kp over subjects is at most this (%); issue 22: 5 (OLS and IV were at 28-31 % there); not from the paper (a target of this project).", type: number, exclusiveMinimum: 0, default: 5.0}
              max_spread_to_crlb: {description: "Where the bound's median relative SE is at most max_relative_se, ML's error spread over subjects, SD(estimate - true) / RMS(bound's SE), is at most this; issue 22: 1.5; not from the paper (a target of this project).", type: number, exclusiveMinimum: 0, default: 1.5}
              coverage:
                description: "There too, the share of subjects whose 95 % interval holds the truth lies in [low, high]; issue 22: 0.90-0.98; not from the paper (a target of this project)."
                type: array
                minItems: 2
                maxItems: 2
                items: {type: number, minimum: 0, maximum: 1}
                default: [0.90, 0.98]
            default: {max_k_plus_kp_error_pct: 5.0, max_spread_to_crlb: 1.5, coverage: [0.90, 0.98]}
      variant:
        description: >
          The cohort variant with a true group difference: per group, gain
          distributions ([mean, SD]) replacing the experiment's; not from the paper.
          Default: the elderly stiffer and more damped, the direction of Cenciarini et
          al. 2010 (IEEE Trans Biomed Eng 57:267-275: older adults had larger stiffness
          and damping, also after normalising for body size); the sizes are ours. The
          passive stiffness K is 25 % higher (750 instead of 600 N m/rad) and the
          group draws its own passive damping B, 55 +- 10 instead of everyone's 5 N m
          s/rad (B + Kd about 25 % higher; an intrinsic damping of this size is usual in
          identification models, e.g. 68.8 N m s/rad in Pasma et al. 2017's default
          values). The neural Kd cannot be the one raised: with the 80-ms delay a larger
          Kd lowers the gain margin, and even 5 % more leaves no stable gains for the
          smallest elderly subject within the screen's draws. A group's mean b must lie in
          0..500 N m s/rad (a config check: a unit slip would otherwise be blamed on the
          screen's frequency grid).
        type: object
        additionalProperties:
          type: object
          additionalProperties: false
          properties:
            kp: {$ref: "#/$defs/mean_sd"}
            ki: {$ref: "#/$defs/mean_sd"}
            kd: {$ref: "#/$defs/mean_sd"}
            k: {$ref: "#/$defs/mean_sd"}
            inv_omega_n: {$ref: "#/$defs/mean_sd"}
            b: {$ref: "#/$defs/mean_sd"}
        default: {elderly: {k: [750.0, 100.0], b: [55.0, 10.0]}}
      min_group_size: {description: "Fewer subjects in a group: no t-test (a note); not from the paper.", type: integer, minimum: 2, default: 3}
      references:
        description: >
          Published values drawn beside the HBEDB's identified stiffness and damping
          over m g h; not from the paper: m g h itself, the least total stiffness that
          stands (Winter et al. 2001, J Neurophysiol 85:2630); the intrinsic stiffness
          measured directly, 91 % of m g h (Loram and Lakie 2002, J Physiol 545:1041);
          and the total stiffness and damping identified with perturbations, 1.47 and
          0.885 s (Pasma et al. 2017, J NeuroEng Rehabil 14:97, Table 3: K + Kp = 1003
          N m/rad and D + Kd = 603 N m s/rad for m g h = 681 N m/rad).
        type: array
        items:
          type: object
          additionalProperties: false
          required: [kind, value, source]
          properties:
            kind: {description: "What the value is of; not from the paper.", enum: [stiffness, damping], default: stiffness}
            value: {description: "The published value over m g h (dimensionless, or s); not from the paper.", type: number, default: 1.0}
            source: {description: "Its citation, shown in the figure; not from the paper.", type: string, default: ""}
        default:
          - {kind: stiffness, value: 1.0, source: "m g h: the least total stiffness that stands (Winter et al. 2001)"}
          - {kind: stiffness, value: 0.91, source: "intrinsic 0.91 (Loram & Lakie 2002)"}
          - {kind: stiffness, value: 1.47, source: "K + Kp, perturbed (Pasma et al. 2017)"}
          - {kind: damping, value: 0.885, source: "B + Kd, perturbed (Pasma et al. 2017)"}
      chunks: {description: "Scatter jobs of the subjects (a workflow knob, not from the paper); results do not depend on it.", type: integer, minimum: 1, maximum: 1000, default: 2}
      # --- (ours) the HBEDB by spectral maximum likelihood
      realdata_ml:
        description: >
          The HBEDB by spectral maximum likelihood (not from the paper: ours, issue 22's
          real data). Masani et al.'s whole loop (the five gains, tau, 1/wn, the
          amplitudes of the three coloured noises with the time constants of
          masani2014.experiment.noise_time_constants, white sensor noise) fitted by
          Whittle (quietstance.identification.whittle.fit_whittle) to each subject and
          condition of realdata.hbedb's folder, its trials pooled and each trial alone
          (test-retest), with the body from the metadata's anthropometry (Weight kg,
          Height cm); realdata.hbedb's groups, COM estimator, plausibility bounds and
          trial cut (analysis.discard_s, min_duration_s) apply. tau is held at
          loop.tau and 1/wn at the mean of the cohort's groups (masani2014.experiment.
          groups.*.gains.inv_omega_n, weighted by n) in the population reading.
        type: object
        additionalProperties: false
        required: [vision, surface, subjects, signals, readings, trial_readings, lowpass, starts, inputs, max_relative_se, icc_kind, alpha, seed, chunks]
        properties:
          vision:
            description: "Vision conditions fitted, Open and/or Closed (the HBEDB's, Santos & Duarte 2016); not from the paper (Masani et al. recorded eyes open only)."
            type: array
            items: {enum: [Open, Closed]}
            minItems: 1
            uniqueItems: true
            default: [Open, Closed]
          surface:
            description: "Surfaces fitted, Firm and/or Foam (the HBEDB's); not from the paper (Masani et al.'s subjects stood on a firm plate)."
            type: array
            items: {enum: [Firm, Foam]}
            minItems: 1
            uniqueItems: true
            default: [Firm, Foam]
          subjects:
            description: >
              The subjects fitted, by their metadata ids (BDSinfo.txt's Subject, as text:
              "1", "2", ...); every subject of the selection if empty; not from the
              paper: a workflow knob for a full download (163 subjects, 652 subject x
              condition units of about a minute each); an id with no selected trial is
              refused before any job.
            type: array
            items: {type: string, minLength: 1}
            uniqueItems: true
            default: []
          signals:
            description: >
              The force plate's readings fitted; not from the paper. "torque": the ankle
              torque M g COP (N m; M the metadata's Weight, COP the file's COPx in cm /
              100), fitted as fit_whittle's torque channel (|m g h + I w^2|^2 times the
              lean's spectrum, white sensor noise on the COP's torque). "lean": the
              lean from the COM estimate (realdata.hbedb.com_estimator) over h (rad),
              white sensor noise on the lean. The low-pass COM estimate is the torque
              over m g h + I w^2, so the two carry one spectrum and differ in where the
              model puts the sensor noise: the torque's is the plate's own.
            type: array
            items: {enum: [torque, lean]}
            minItems: 1
            uniqueItems: true
            default: [torque, lean]
          readings:
            description: >
              Which parameters the pooled fits estimate; not from the paper.
              "population": tau and 1/wn held at the population's values (above), the
              five gains, the three noise amplitudes and the sensor noise free (issue
              22's design "Masani's coloured noise, tau and 1/wn known, noise amplitudes
              free"). "free": everything estimated, to show what the plate cannot tell.
            type: array
            items: {enum: [population, free]}
            minItems: 1
            uniqueItems: true
            default: [population, free]
          trial_readings:
            description: "Readings also fitted to each trial alone, for the test-retest ICCs; each must be in readings (may be empty); not from the paper."
            type: array
            items: {enum: [population, free]}
            uniqueItems: true
            default: [population]
          lowpass:
            description: >
              The HBEDB's filter, which its authors applied to the sampled signals
              before publishing (Santos & Duarte 2016, PeerJ 4:e2648, and the database's
              PhysioNet description, doi:10.13026/C2WW2W: 100 Hz, low-pass filtered at
              10 Hz, a 4th-order zero-lag Butterworth; data/hbedb_sample/README.md); not
              from the paper. The model's spectrum applies it at the trials' own rate
              (fit_whittle's filter_rate = fs: a digital filter of the sampled data,
              after the aliasing); "zero-lag" is read as forward and backward (squared
              magnitude), as identification.recording.lowpass.
            type: object
            additionalProperties: false
            required: [cutoff_hz, order, zero_phase]
            properties:
              cutoff_hz: {description: "Cutoff (Hz), below the trials' fs / 2; not from the paper: the HBEDB's 10 Hz (Santos & Duarte 2016).", type: number, exclusiveMinimum: 0, default: 10.0}
              order: {description: "Butterworth order (of each pass when zero-phase); not from the paper: the HBEDB's 4 (Santos & Duarte 2016).", type: integer, minimum: 1, maximum: 12, default: 4}
              zero_phase: {description: "Forward and backward (the HBEDB's zero-lag filter, Santos & Duarte 2016) or once forward; not from the paper.", type: boolean, default: true}
            default: {cutoff_hz: 10.0, order: 4, zero_phase: true}
          starts:
            description: >
              Optimiser starts of each fit (fit_whittle's n_starts: the first at
              Masani's average loop, the others drawn within the bounds, seeded); not
              from the paper. population and free: the pooled fits of each reading;
              trial: each trial's fit, whose first start is its unit's pooled estimate
              (1: the trials are read around the pooled optimum).
            type: object
            additionalProperties: false
            required: [population, free, trial]
            properties:
              population: {description: "Starts of a pooled population-reading fit; not from the paper.", type: integer, minimum: 1, maximum: 100, default: 4}
              free: {description: "Starts of a pooled free-reading fit (eleven parameters: the slowest); not from the paper.", type: integer, minimum: 1, maximum: 100, default: 2}
              trial: {description: "Starts of a trial's fit, the first its pooled estimate; not from the paper.", type: integer, minimum: 1, maximum: 100, default: 1}
            default: {population: 4, free: 2, trial: 1}
          inputs:
            description: >
              How the fits read what they are given rather than estimate; not from the
              paper. "uncertain" (default): the population reading's held 1/wn is the
              population's, known to within the cohort groups' spread of 1/wn about
              their pooled mean (masani2014.experiment.groups, as identification.ml's
              population fits), and every fit's body, from the metadata's mass and
              height by anthropometric regression, misses the person's by the synthetic
              cohort's own errors (masani2014.experiment.body.deviation_sd: m, h and
              the shape I / (m h^2)). The SEs and intervals include that uncertainty
              (the plug-in covariance, identification.whittle_inputs.input_uncertainty;
              the plate's low-pass lean is computed with the same body and moves with
              it), the rows give each input's effect per SD, and an eyes closed - open
              difference of one person takes their difference (a person's inputs err
              alike in both conditions). tau stays exact: Masani et al.'s model, and
              the synthetic cohort, give everyone one delay; a person's own delay
              differs, which these intervals do not include (the free reading shows
              that the plate cannot tell it). "exact": the inputs taken as known (the
              earlier reading, for the record).
            enum: [uncertain, exact]
            default: uncertain
          max_relative_se:
            description: >
              Cramer-Rao relative SE (from the Whittle information at the estimate)
              above which a quantity is "not identifiable": the tables then give no
              estimate or interval; not from the paper (issue 22's 30 %).
            type: number
            exclusiveMinimum: 0
            default: 0.3
          icc_kind:
            description: >
              The test-retest ICC (quietstance.stats_icc.icc); not from the paper. The
              default ICC(1,1) (McGraw & Wong's ICC(1): one-way random effects,
              absolute agreement, one trial; Shrout & Fleiss 1979): a subject's three
              trials of a condition are repeated measurements in random order (Santos &
              Duarte 2016), not raters, so no trial effect is modelled. Shrout &
              Fleiss's or McGraw & Wong's names of the six forms are accepted.
            enum: ["ICC(1,1)", "ICC(2,1)", "ICC(3,1)", "ICC(1,k)", "ICC(2,k)", "ICC(3,k)", "ICC(1)", "ICC(A,1)", "ICC(C,1)", "ICC(k)", "ICC(A,k)", "ICC(C,k)"]
            default: "ICC(1,1)"
          alpha: {description: "1 - the level of the ICCs' F intervals (0.05: 95 %); not from the paper.", type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, default: 0.05}
          seed: {description: "Root seed of the fits' random starts (each fit's from its subject, condition, signal, reading and trial, not from the chunking); not from the paper.", type: integer, minimum: 0, default: 20160103}
          chunks: {description: "Scatter jobs of the subject x condition units (a workflow knob, not from the paper); results do not depend on it.", type: integer, minimum: 1, maximum: 1000, default: 2}
        default: {vision: [Open, Closed], surface: [Firm, Foam], subjects: [], signals: [torque, lean], readings: [population, free], trial_readings: [population], lowpass: {cutoff_hz: 10.0, order: 4, zero_phase: true}, starts: {population: 4, free: 2, trial: 1}, max_relative_se: 0.3, icc_kind: "ICC(1,1)", alpha: 0.05, seed: 20160103, chunks: 2}
      plot:
        description: Figure style only (not from the paper).
        type: object
        additionalProperties: false
        required: [dpi]
        properties:
          dpi: {description: "Resolution of the PNG figures (dots per inch); not from the paper.", type: integer, minimum: 50, maximum: 1200, default: 200}
