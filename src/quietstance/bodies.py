"""Bodies: the single inverted pendulum of quiet standing and its anthropometry.

Masani et al. 2014, Appendix 1: I theta'' = m g h sin(theta) - TQ (Eq. A.1), linearised
about upright as I theta'' = m g h theta - TQ.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["STANDARD_GRAVITY", "InvertedPendulum"]

STANDARD_GRAVITY = 9.81  # m/s^2, as in both papers


@dataclass(frozen=True)
class InvertedPendulum:
    """A single inverted pendulum pivoting at the ankle.

    Attributes
    ----------
    h : float
        Height of the centre of mass above the ankle (m).
    m : float
        Moving mass (kg).
    inertia : float
        Moment of inertia about the ankle (kg m^2).
    g : float
        Gravitational acceleration (m/s^2).
    """

    h: float
    m: float
    inertia: float
    g: float = STANDARD_GRAVITY

    def __post_init__(self) -> None:
        for name in ("h", "m", "inertia", "g"):
            value = getattr(self, name)
            if not np.isfinite(value) or value <= 0:
                raise ValueError(f"InvertedPendulum.{name} must be a positive number; got {value}")

    @property
    def mgh(self) -> float:
        """Gravitational stiffness m g h (N m/rad): the toppling torque per radian."""
        return self.m * self.g * self.h

    @property
    def unstable_pole(self) -> float:
        """The open-loop right-half-plane pole sqrt(m g h / I) (rad/s)."""
        return float(np.sqrt(self.mgh / self.inertia))
