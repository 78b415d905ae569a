$schema: "https://json-schema.org/draft/2020-12/schema"
title: quietstance configuration
description: >
  The configuration of the quietstance reproduction. Every key is required (the
  `default` of each key is the value in config/config.yaml, the full reproduction) and
  unknown keys are rejected, so that a typo fails before any job runs instead of being
  silently ignored.
type: object
additionalProperties: false
required: [lee2021]

$defs:
  positive_int:
    type: integer
    minimum: 1
  probability_quantile:
    type: number
    exclusiveMinimum: 0
    maximum: 1

properties:
  lee2021:
    description: Lee, Zhang & Hogan, "Identifying Human Postural Dynamics and Control from Unperturbed Balance".
    type: object
    additionalProperties: false
    required: [scalar]
    properties:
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
            required: [dpi, fig1_clip_quantile]
            properties:
              dpi:
                description: Resolution of the PNG figures (dots per inch); a style choice, not from the paper.
                type: integer
                minimum: 50
                maximum: 1200
                default: 200
              fig1_clip_quantile:
                description: >
                  Fig. 1's y-range (a style choice, not from the paper) covers this quantile of the error bars (|mean| + SD);
                  bars beyond it (CR(1) near a = 0) are clipped and listed in the panel.
                $ref: "#/$defs/probability_quantile"
                default: 0.95
