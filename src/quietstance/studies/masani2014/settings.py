"""Typed settings of the Masani et al. 2014 studies, built from plain config values.

Studies layer: imports the tools (:mod:`quietstance.models.pendulum_loop`,
:mod:`quietstance.posturography`, :mod:`quietstance.screening`).

Each settings class is a frozen dataclass of plain numbers and strings. The workflow
builds one from its config block (``from_config``), hands its :meth:`params` (plain
builtins, keys sorted) to a rule's ``params:``, so that Snakemake's rerun tracking sees
exactly these values, and the rule's script rebuilds it with ``Cls(**params)``. The
dataclass checks its own values, so a script never receives an impossible setting.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..._checks import integer, real
from ...models.pendulum_loop import derivative_coefficient
from ...posturography import Differentiator
from ...screening import frequency_grid

__all__ = ["LoopSettings", "RunSettings", "ScreenSettings", "noise_sd"]


def _params(obj: Any) -> dict[str, Any]:
    """Return a dataclass's fields as a dict of builtins with sorted keys."""
    return {k: v for k, v in sorted(dataclasses.asdict(obj).items())}


@dataclass(frozen=True)
class LoopSettings:
    """The loop's constants shared by the screen, the simulations and the cohort.

    Masani et al. 2014, Fig. 1 and Section 2.2: g, the passive damping B, the neural
    delay tau and the form of the PID's derivative.

    Attributes
    ----------
    g : float
        Gravitational acceleration (m/s^2), > 0.
    b : float
        Passive damping B (N m s/rad), >= 0.
    tau : float
        Neural delay (s), > 0.
    derivative_form : {"ideal", "filtered"}
        D(s) = s, or N s / (s + N).
    derivative_filter_n : float
        N (rad/s) of the filtered form, > 0.

    Examples
    --------
    >>> loop = LoopSettings.from_config(
    ...     {"g": 9.81, "b": 5.0, "tau": 0.08, "derivative": {"form": "ideal", "filter_n": 100.0}})
    >>> loop.constants()
    {'g': 9.81, 'b': 5.0, 'tau': 0.08, 'derivative_n': inf}
    >>> LoopSettings(**loop.params()) == loop
    True
    """

    g: float
    b: float
    tau: float
    derivative_form: str
    derivative_filter_n: float

    def __post_init__(self) -> None:
        """Check every constant."""
        real("g", self.g, minimum=0, strict=True)
        real("b", self.b, minimum=0)
        real("tau", self.tau, minimum=0, strict=True)
        derivative_coefficient(self.derivative_form, self.derivative_filter_n)

    @classmethod
    def from_config(cls, loop: Mapping[str, Any]) -> LoopSettings:
        """Build from the top-level ``loop`` block (keys g, b, tau, derivative).

        Parameters
        ----------
        loop : mapping
            The config block (its ``screening`` is read by :class:`ScreenSettings`).

        Returns
        -------
        LoopSettings
        """
        return cls(
            g=float(loop["g"]),
            b=float(loop["b"]),
            tau=float(loop["tau"]),
            derivative_form=str(loop["derivative"]["form"]),
            derivative_filter_n=float(loop["derivative"]["filter_n"]),
        )

    def params(self) -> dict[str, Any]:
        """Return the settings as plain builtins (sorted keys) for a rule's ``params:``."""
        return _params(self)

    @property
    def derivative_n(self) -> float:
        """The D-term coefficient N (rad/s): ``inf`` for the ideal derivative."""
        return derivative_coefficient(self.derivative_form, self.derivative_filter_n)

    def constants(self) -> dict[str, float]:
        """Return ``g``, ``b``, ``tau`` and ``derivative_n``, as the tools take them.

        Returns
        -------
        dict of str to float
            The keyword arguments of the screen, :func:`quietstance.simulation.run_plan`
            and the cohort's functions.
        """
        return {"g": self.g, "b": self.b, "tau": self.tau, "derivative_n": self.derivative_n}


@dataclass(frozen=True)
class RunSettings:
    """Seed, lengths and differentiator of the simulations (Masani et al., Section 2.2.2).

    Attributes
    ----------
    seed : int
        Root seed, >= 0.
    dt : float
        Step (s), > 0, dividing tau.
    duration : float
        Analysed window (s), > 0.
    transient : float
        Discarded start (s), >= 0.
    cutoff_hz : float
        The differentiator's low-pass cut-off (Hz).
    order : int
        The differentiator's Butterworth order.

    Examples
    --------
    >>> run = RunSettings.from_config(
    ...     {"seed": 1, "run": {"dt": 0.001, "duration": 150.0, "transient": 20.0}},
    ...     {"cutoff_hz": 10.0, "order": 4})
    >>> run.differentiator
    Differentiator(cutoff_hz=10.0, order=4)
    """

    seed: int
    dt: float
    duration: float
    transient: float
    cutoff_hz: float
    order: int

    def __post_init__(self) -> None:
        """Check every value."""
        integer("seed", self.seed, minimum=0)
        real("dt", self.dt, minimum=0, strict=True)
        real("duration", self.duration, minimum=0, strict=True)
        real("transient", self.transient, minimum=0)
        Differentiator(self.cutoff_hz, self.order)

    @classmethod
    def from_config(
        cls, simulation: Mapping[str, Any], differentiator: Mapping[str, Any]
    ) -> RunSettings:
        """Build from ``masani2014.simulation`` and ``posturography.differentiator``.

        Parameters
        ----------
        simulation : mapping
            The simulation block (``seed`` and ``run``).
        differentiator : mapping
            ``cutoff_hz`` and ``order``.

        Returns
        -------
        RunSettings
        """
        run = simulation["run"]
        return cls(
            seed=int(simulation["seed"]),
            dt=float(run["dt"]),
            duration=float(run["duration"]),
            transient=float(run["transient"]),
            cutoff_hz=float(differentiator["cutoff_hz"]),
            order=int(differentiator["order"]),
        )

    def params(self) -> dict[str, Any]:
        """Return the settings as plain builtins (sorted keys) for a rule's ``params:``."""
        return _params(self)

    @property
    def differentiator(self) -> Differentiator:
        """The differentiator of every rate quantity."""
        return Differentiator(cutoff_hz=self.cutoff_hz, order=self.order)

    def run_plan_kwargs(self, loop: LoopSettings) -> dict[str, Any]:
        """Return the keyword arguments of :func:`quietstance.simulation.run_plan`.

        Parameters
        ----------
        loop : LoopSettings
            The loop's constants.

        Returns
        -------
        dict
            ``g``, ``b``, ``tau``, ``derivative_n``, ``seed``, ``stream``, ``dt``,
            ``duration``, ``transient`` and ``differentiator``.

        Examples
        --------
        >>> run = RunSettings(seed=1, dt=0.001, duration=5.0, transient=1.0,
        ...                   cutoff_hz=10.0, order=4)
        >>> loop = LoopSettings(9.81, 5.0, 0.08, "ideal", 100.0)
        >>> sorted(run.run_plan_kwargs(loop))[:4]
        ['b', 'derivative_n', 'differentiator', 'dt']
        """
        ratio = loop.tau / self.dt
        if abs(ratio - round(ratio)) > 1e-9 or round(ratio) < 1:
            raise ValueError(f"tau = {loop.tau} s is not a whole number of steps dt = {self.dt}")
        return {
            **loop.constants(),
            "seed": self.seed,
            "stream": "masani2014_sim",
            "dt": self.dt,
            "duration": self.duration,
            "transient": self.transient,
            "differentiator": self.differentiator,
        }


@dataclass(frozen=True)
class ScreenSettings:
    """The Nyquist screen's margins and frequency grid (Masani et al., Section 2.2.2).

    Attributes
    ----------
    phase_margin_deg : float
        Required phase margin (deg), >= 0.
    gain_margin_db : float
        Required gain margin (dB), >= 0.
    omega_min, omega_max : float
        The frequency grid's ends (rad/s).
    points_per_decade : int
        The grid's resolution.

    Examples
    --------
    >>> scr = ScreenSettings(5.0, 2.0, 1e-3, 300.0, 500)
    >>> scr.omega().size
    2740
    """

    phase_margin_deg: float
    gain_margin_db: float
    omega_min: float
    omega_max: float
    points_per_decade: int

    def __post_init__(self) -> None:
        """Check the margins and the grid."""
        real("phase_margin_deg", self.phase_margin_deg, minimum=0)
        real("gain_margin_db", self.gain_margin_db, minimum=0)
        self.omega()

    @classmethod
    def from_config(cls, screening: Mapping[str, Any]) -> ScreenSettings:
        """Build from the ``loop.screening`` block.

        Parameters
        ----------
        screening : mapping
            The config block (the reading is not part of it: it selects, it does not
            change the screen).

        Returns
        -------
        ScreenSettings
        """
        return cls(
            phase_margin_deg=float(screening["phase_margin_deg"]),
            gain_margin_db=float(screening["gain_margin_db"]),
            omega_min=float(screening["omega_min"]),
            omega_max=float(screening["omega_max"]),
            points_per_decade=int(screening["points_per_decade"]),
        )

    def params(self) -> dict[str, Any]:
        """Return the settings as plain builtins (sorted keys) for a rule's ``params:``."""
        return _params(self)

    def omega(self) -> np.ndarray:
        """Return the frequency grid (rad/s), :func:`quietstance.screening.frequency_grid`."""
        return frequency_grid(self.omega_min, self.omega_max, self.points_per_decade)

    def margins(self) -> dict[str, float]:
        """Return the margins as the screen's keyword arguments."""
        return {"phase_margin_deg": self.phase_margin_deg, "gain_margin_db": self.gain_margin_db}


def noise_sd(noise: Mapping[str, Any]) -> list[float]:
    """Return the noise SDs (n1 rad, n2 N m, n3 N m) of a ``noise`` block as a plain list.

    Parameters
    ----------
    noise : mapping
        The ``masani2014.simulation.noise`` block (its ``sd``).

    Returns
    -------
    list of float
        [sd_n1, sd_n2, sd_n3], each finite and >= 0.

    Examples
    --------
    >>> noise_sd({"sd": {"n1": 0.005, "n2": 4.5, "n3": 0.2}})
    [0.005, 4.5, 0.2]
    """
    sd = noise["sd"]
    out = [real(f"noise.sd.{k}", sd[k], minimum=0) for k in ("n1", "n2", "n3")]
    if not all(math.isfinite(v) for v in out):
        raise ValueError(f"noise SDs must be finite; got {out}")
    return out
