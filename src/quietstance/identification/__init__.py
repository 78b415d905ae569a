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
- :mod:`.whittle_spectrum`, :mod:`.whittle`, :mod:`.whittle_bound` -- the whole loop's
  sway spectrum, its Whittle fit (lean or torque) and the Cramer-Rao bound of a design;
- :mod:`.whittle_joint` -- the same from lean and torque recorded together (their 2 x 2
  spectral matrix; :mod:`.whittle_joint_data` turns the torque into a lean and checks
  it), and :mod:`.whittle_search` the search the two fits share;
- :mod:`.grid_fits` -- both models' fits over a grid of sensor noise by
  superposition, and model 2's over candidate 1/wn, each from one pass over the data.

The fits a researcher points at their own lean and torque are exported here:
:func:`fit_delay_free` (model 1, Lee et al.'s delay-free closed loop),
:func:`fit_delayed_pid` (model 2, Masani et al.'s delayed PID; its result
:class:`ControllerFit`) and :func:`choose_inv_omega_n` (model 2's 1/wn chosen by fit
over a grid, :func:`.grid_fits.scan_inv_omega_n`). The two modules that compile
Numba kernels (:mod:`.controller`, :mod:`.grid_fits`) are imported on first use of
their names, so that ``import quietstance.identification`` stays as light as the
linear estimators it serves.
"""

import importlib
from typing import Any

from .delay_free import delay_free_gains, fit_delay_free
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

_LAZY = {
    "ControllerFit": ("controller", "ControllerFit"),
    "fit_delayed_pid": ("controller", "fit_delayed_pid"),
    "scan_inv_omega_n": ("grid_fits", "scan_inv_omega_n"),
    "choose_inv_omega_n": ("grid_fits", "scan_inv_omega_n"),
}
"""Exported names of the Numba modules: (module, name there)."""


def __getattr__(name: str) -> Any:
    """Import a Numba module's exported name on first use (PEP 562)."""
    if name not in _LAZY:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    module, attr = _LAZY[name]
    value = getattr(importlib.import_module(f".{module}", __name__), attr)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    """List the module's names, the lazily imported ones included."""
    return sorted({*globals(), *_LAZY})


__all__ = [
    "ControllerFit",
    "choose_inv_omega_n",
    "delay_free_gains",
    "fit_delay_free",
    "fit_delayed_pid",
    "scan_inv_omega_n",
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
