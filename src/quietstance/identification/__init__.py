"""Identification of closed-loop dynamics from unperturbed sway.

Tools layer: knows no study.

- :mod:`.linear` -- autocorrelations, the correlation estimator CR(m) (Lee et al.
  Eq. 9, unbiased under measurement noise), OLS (Eq. 21, biased) and the relative
  error of Eqs. (19)-(20);
- :mod:`.yule_walker` -- the multivariate Yule-Walker VAR(p) with AIC order selection;
- :mod:`.scalar` -- fast scalar forms of the estimators and the OLS bias of Eq. (17);
- :mod:`.delay_free` -- Lee et al.'s delay-free closed loop of a single inverted
  pendulum, its gains by Eq. (13);
- :mod:`.controller` -- Masani et al.'s delayed PID with the neuromuscular filter,
  identified from lean and torque by OLS and lagged instruments;
- :mod:`.regressors` -- that model's regressors, in one compiled pass;
- :mod:`.gram` -- the Gram-matrix engine its fits solve from;
- :mod:`.information` -- the Cramer-Rao information of that loop: how far sway can
  tell its gains apart;
- :mod:`.grid_fits` -- both models' fits over a grid of sensor noise by
  superposition, and model 2's over candidate 1/wn, each from one pass over the data.
"""

from .linear import (
    autocorrelation,
    cr_estimate,
    cr_estimate_from_data,
    ols_estimate,
    ols_from_autocorrelation,
    relative_error,
)
from .scalar import (
    scalar_autocorrelation,
    scalar_cr_estimate,
    scalar_ols_estimate,
    scalar_ols_expected,
)
from .yule_walker import yule_walker_order, yule_walker_var

__all__ = [
    "autocorrelation",
    "cr_estimate",
    "cr_estimate_from_data",
    "ols_estimate",
    "ols_from_autocorrelation",
    "relative_error",
    "scalar_autocorrelation",
    "scalar_cr_estimate",
    "scalar_ols_estimate",
    "scalar_ols_expected",
    "yule_walker_order",
    "yule_walker_var",
]
