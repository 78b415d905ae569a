"""A batch of delayed-PID pendulum loops: the systems :func:`.batch.simulate_batch` runs.

Tools layer: imports NumPy and :mod:`quietstance.models.body`; knows no study.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from .._checks import array, real
from ..models.body import STANDARD_GRAVITY

__all__ = ["BatchSystems"]

_FIELDS = ("h", "m", "inertia", "kp", "ki", "kd", "k", "b", "tau", "inv_omega_n", "derivative_n")


@dataclass(frozen=True)
class BatchSystems:
    """A batch of B systems: pendulum and gains, each a float array of shape (B,).

    Attributes
    ----------
    h : ndarray, shape (B,)
        COM height above the ankle (m), > 0.
    m : ndarray, shape (B,)
        Moving mass (kg), > 0.
    inertia : ndarray, shape (B,)
        Moment of inertia about the ankle (kg m^2), > 0.
    kp, ki, kd : ndarray, shape (B,)
        Neural gains (N m/rad, N m/(rad s), N m s/rad), >= 0.
    k, b : ndarray, shape (B,)
        Passive stiffness (N m/rad) and damping (N m s/rad), >= 0.
    tau : ndarray, shape (B,)
        Neural delay (s), > 0.
    inv_omega_n : ndarray, shape (B,)
        1/wn of the neuromuscular filter (s), > 0.
    derivative_n : ndarray, shape (B,)
        Derivative filter coefficient N (rad/s), ``inf`` for the ideal derivative.
    g : float, default 9.81
        Gravitational acceleration (m/s^2).

    Raises
    ------
    ValueError
        If the arrays differ in length, or a value is NaN, infinite (but
        ``derivative_n``) or out of range.

    Examples
    --------
    >>> one = lambda v: np.full(2, v)
    >>> s = BatchSystems(h=one(0.85), m=one(60.0), inertia=one(55.0), kp=one(100.0),
    ...                  ki=one(0.0), kd=one(200.0), k=one(600.0), b=one(5.0),
    ...                  tau=one(0.08), inv_omega_n=one(0.1), derivative_n=one(np.inf))
    >>> s.size, s.take(np.array([1])).size
    (2, 1)
    """

    h: np.ndarray
    m: np.ndarray
    inertia: np.ndarray
    kp: np.ndarray
    ki: np.ndarray
    kd: np.ndarray
    k: np.ndarray
    b: np.ndarray
    tau: np.ndarray
    inv_omega_n: np.ndarray
    derivative_n: np.ndarray
    g: float = STANDARD_GRAVITY

    def __post_init__(self) -> None:
        """Check lengths and ranges of every per-system array."""
        lengths = set()
        for name in _FIELDS:
            positive = name in ("h", "m", "inertia", "tau", "inv_omega_n", "derivative_n")
            values = array(
                f"BatchSystems.{name}",
                getattr(self, name),
                ndim=1,
                minimum=0,
                strict=positive,
                allow_inf=name == "derivative_n",
                nonempty=False,
            )
            lengths.add(values.size)
        if len(lengths) > 1:
            raise ValueError(f"BatchSystems arrays have different lengths {sorted(lengths)}")
        real("BatchSystems.g", self.g, minimum=0, strict=True)

    @property
    def size(self) -> int:
        """The number of systems B."""
        return int(np.asarray(self.kp).shape[0])

    def take(self, idx: np.ndarray) -> BatchSystems:
        """Return the sub-batch at indices ``idx`` (``g`` kept).

        Parameters
        ----------
        idx : ndarray of int or bool
            Index into the batch axis.

        Returns
        -------
        BatchSystems
            The selected systems.
        """
        return dataclasses.replace(
            self,
            **{
                f.name: np.asarray(getattr(self, f.name), dtype=float)[idx]
                for f in dataclasses.fields(self)
                if f.name != "g"
            },
        )
