"""quietstance: quiet-standing balance, from sway to control.

The science of the quietstance pipeline as pure functions on arrays and tables:
no configuration, no paths. Modules are organised by domain:

- :mod:`quietstance.estimators` -- CR(m) and OLS identification of linear systems;
- :mod:`quietstance.stochastic` -- batched simulation of stochastic linear systems;
- :mod:`quietstance.montecarlo` -- Monte Carlo comparisons of the estimators;
- :mod:`quietstance.figures` -- paper-style figures from result tables;
- :mod:`quietstance.rng` -- seeding by the identity of each draw;
- :mod:`quietstance.io` -- atomic file writing and logging for the workflow scripts.
"""

__version__ = "0.1.0"
