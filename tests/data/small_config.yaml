# A small but complete configuration for the workflow tests: every key of the full
# reproduction, with grids cut down so that the whole workflow runs in seconds.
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
      dpi: 60
      fig1_clip_quantile: 0.9
