"""Simulation of the delayed-PID pendulum loop: compiled kernel, batch API and plans.

Tools layer: knows no study. Eight modules, one per level:

- :mod:`.noise` -- the three unit noise sources: their draws and OU recursion;
- :mod:`.kernel` -- the exact discretisation and the compiled (Numba) time loop;
- :mod:`.systems` -- :class:`BatchSystems`, the batch of loops to simulate;
- :mod:`.batch` -- :func:`simulate_batch`: a batch of systems, each with its three unit
  noise sources, reduced to per-source covariances of every quantity;
- :mod:`.plan` -- a table of simulations (:func:`simulation_plan`), run by
  :func:`run_plan`;
- :mod:`.mix` -- its covariances mixed into RMS values for any noise amplitudes
  (:func:`mix_rms`, :func:`mix_rms_batch`);
- :mod:`.recording` -- :func:`record_batch`: a batch's lean and torque under its
  noises at their amplitudes, the three sources summed in one pass (a recording's);
- :mod:`.lab` -- a simulated body recorded as a lab records it: its low-pass, then its
  rate (:func:`lab_record`).
"""

from .batch import SimulationResult, simulate_batch
from .kernel import QUANTITIES
from .lab import lab_record, sampling_stride
from .mix import covariance_array, mix_rms, mix_rms_batch
from .noise import SOURCES, ou_from_innovations, ou_innovations
from .plan import (
    KEY_COLUMNS,
    PLAN_COLUMNS,
    REPORT_UNITS,
    find_simulations,
    noise_settings,
    run_plan,
    simulation_key,
    simulation_plan,
)
from .recording import record_batch
from .systems import BatchSystems

__all__ = [
    "KEY_COLUMNS",
    "PLAN_COLUMNS",
    "QUANTITIES",
    "REPORT_UNITS",
    "SOURCES",
    "BatchSystems",
    "SimulationResult",
    "covariance_array",
    "find_simulations",
    "lab_record",
    "mix_rms",
    "mix_rms_batch",
    "noise_settings",
    "record_batch",
    "ou_from_innovations",
    "ou_innovations",
    "run_plan",
    "sampling_stride",
    "simulate_batch",
    "simulation_key",
    "simulation_plan",
]
