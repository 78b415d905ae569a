"""The bridge between the papers: each subject's balance controller identified from sway.

Studies layer. Masani et al.'s loop and synthetic cohort give people whose controllers
are known, measured by realistic sensors; Lee, Zhang & Hogan's question is whether
postural control can be identified from unperturbed sway by an estimator that is
unbiased under measurement noise. Neither paper checks one against the other.

- :mod:`.synthetic` -- simulate each subject's trials, add sensor noise over a grid,
  identify the controller by both models and both estimators
  (:mod:`quietstance.identification.controller`), and score it against the truth;
- :mod:`.fits` -- both models by both estimators from one set of trials, or over a
  sensor-noise grid;
- :mod:`.truth` -- each subject's true values and the Cramer-Rao identifiability of
  each gain;
- :mod:`.tables` -- the error summaries, the delay-free model's bias, the Cramer-Rao
  identifiability of each gain, and the group comparisons;
- :mod:`.ml` -- the whole loop by spectral maximum likelihood (Whittle) from the same
  recordings, each fit beside its Cramer-Rao bound at the truth; :mod:`.ml_tables` its
  summaries beside the regressions and the targets, :mod:`.ml_plots` its figures;
- :mod:`.realdata` -- the same identification on the HBEDB, where no truth exists;
- :mod:`.plots` -- the figures.
"""
