"""Bodies: the constants of the single inverted pendulum of quiet standing.

Masani et al. 2014, Appendix 1: I theta'' = m g h sin(theta) - TQ (Eq. A.1), linearised
about upright as I theta'' = m g h theta - TQ. The pendulums themselves (h, m, I) are
config values (``masani2014.simulation.pendulums``) or, for the synthetic cohort and
real recordings, the anthropometry of :func:`quietstance.recordings.anthropometry`.
"""

from __future__ import annotations

__all__ = ["STANDARD_GRAVITY"]

STANDARD_GRAVITY = 9.81  # m/s^2, as in both papers
