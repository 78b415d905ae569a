"""Models of the standing body and its control.

Tools layer: knows no study.

- :mod:`.body` -- gravity and the single pendulum's parameters from anthropometry;
- :mod:`.pendulum_loop` -- the delayed-PID inverted-pendulum loop (Masani et al. 2014,
  Fig. 1): loop gain and closed-loop noise responses in the frequency domain;
- :mod:`.neuromuscular` -- its neuromuscular filter: frequency response, state-space
  realisation and zero-order-hold discretisation;
- :mod:`.double_pendulum` -- the double inverted pendulum, its linearisation, LQR and
  semi-implicit Euler simulation (Lee, Zhang & Hogan);
- :mod:`.scalar` -- the scalar stochastic system of Lee et al. Eq. (14).
"""

from .body import STANDARD_GRAVITY, Anthropometry, anthropometry
from .double_pendulum import DoublePendulum
from .pendulum_loop import LoopGains

__all__ = ["STANDARD_GRAVITY", "Anthropometry", "DoublePendulum", "LoopGains", "anthropometry"]
