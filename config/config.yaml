# quietstance: the full reproduction. Every key is described, with its unit and the
# paper's section, in workflow/schemas/config.schema.yaml; config/README.md explains
# each block. Edit a value and rerun `snakemake -j2`: only the rules it feeds rerun.

lee2021:
  scalar:
    # Lee, Zhang & Hogan, "Numerical Simulation: Scalar Dynamic System", Eq. (14).
    seed: 20210614
    a_values: [-0.9, -0.8, -0.7, -0.6, -0.5, -0.4, -0.3, -0.2, -0.1, 0.0,
               0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9]
    g: 1.0
    h: 1.0
    n_samples: 3000
    chunk_iterations: 5
    fig1:
      sigma_w: 1.0
      sigma_r: [0.0, 0.5, 1.0, 2.0]
      n_trials: 5
      iterations: 100
      m_values: [1, 10]
    fig2:
      sigma_w: 1.0
      sigma_v: 1.0
      iterations: 100
      m_values: [1, 2, 3, 5, 10, 15, 20]
      n_trials_fixed: 5
      n_trials_values: [1, 2, 3, 5, 10, 20]
      m_fixed: 5
    plot:
      dpi: 200
      fig1_clip_quantile: 0.95
