"""The quiet-standing control loop of Masani et al. 2014, Fig. 1.

Plant (linearised Eq. A.1)::

    I theta'' = m g h theta - T

Torque::

    T = NMS(s) [ e^{-s tau} PID(s) (theta + n1) + n2 ] + K theta + B theta' + n3

with PID(s) = Kp + Ki/s + Kd D(s), D(s) = s (ideal derivative, the default: the paper
draws no derivative filter) or D(s) = N s / (s + N) (a first-order derivative filter,
Simulink's PID block with filter coefficient N), and the critically damped
neuromuscular filter NMS(s) = wn^2 / (s + wn)^2. n1 is sensory noise (rad), n2 motor
noise (N m) and n3 neuro-mechanical noise (N m).

With negative feedback the loop gain is L(s) = C(s) / (I s^2 - m g h) with
C(s) = PID(s) e^{-s tau} NMS(s) + K + B s, and the closed-loop characteristic equation
is 1 + L(s) = 0. Every function here broadcasts over arrays of gains, so that a whole
gain grid is evaluated at once.
"""

from __future__ import annotations

from dataclasses import dataclass, fields

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = [
    "LoopGains",
    "closed_loop_noise_responses",
    "loop_gain",
    "neural_pid",
    "nms",
]


@dataclass(frozen=True)
class LoopGains:
    """Gains and constants of the loop; each field may be a scalar or an array.

    Units: kp (N m/rad), ki (N m/(rad s)), kd (N m s/rad), k (N m/rad), b (N m s/rad),
    tau (s), inv_omega_n = 1/wn (s), derivative_n (rad/s; ``inf`` for the ideal
    derivative). Plant: mgh (N m/rad), inertia (kg m^2).
    """

    kp: ArrayLike
    ki: ArrayLike
    kd: ArrayLike
    k: ArrayLike
    b: ArrayLike
    tau: ArrayLike
    inv_omega_n: ArrayLike
    mgh: ArrayLike
    inertia: ArrayLike
    derivative_n: ArrayLike = np.inf

    def arrays(self) -> dict[str, NDArray[np.float64]]:
        """Every field as a float array, broadcast to a common shape."""
        raw = {f.name: np.asarray(getattr(self, f.name), dtype=float) for f in fields(self)}
        shape = np.broadcast_shapes(*(v.shape for v in raw.values()))
        return {k: np.broadcast_to(v, shape) for k, v in raw.items()}

    def take(self, idx) -> LoopGains:
        """The configurations at ``idx`` (an index into the broadcast shape)."""
        return LoopGains(**{k: v[idx] for k, v in self.arrays().items()})

    @property
    def shape(self) -> tuple[int, ...]:
        return np.broadcast_shapes(*(np.shape(getattr(self, f.name)) for f in fields(self)))


def _expand(gains: LoopGains, elementwise: bool) -> dict[str, np.ndarray]:
    """The parameters as arrays; with a trailing axis (an outer product with ``s``)
    unless ``elementwise``, in which case they broadcast against ``s`` as they are."""
    values = gains.arrays()
    if elementwise:
        return values
    return {k: v[..., None] for k, v in values.items()}


def derivative(s: ArrayLike, derivative_n: ArrayLike) -> NDArray[np.complex128]:
    """D(s) = s (N = inf) or N s / (s + N)."""
    s = np.asarray(s, dtype=complex)
    n = np.asarray(derivative_n, dtype=float)
    finite = np.isfinite(n)
    n_safe = np.where(finite, n, 1.0)
    return np.where(finite, n_safe * s / (s + n_safe), s)


def neural_pid(gains: LoopGains, s: ArrayLike, elementwise: bool = False) -> NDArray[np.complex128]:
    """PID(s) = Kp + Ki/s + Kd D(s) on the parameter shape + s.shape (N m/rad)."""
    p = _expand(gains, elementwise)
    s = np.asarray(s, dtype=complex)
    with np.errstate(divide="ignore", invalid="ignore"):
        integral = np.where(p["ki"] == 0, 0.0, p["ki"] / s)
    return p["kp"] + integral + p["kd"] * derivative(s, p["derivative_n"])


def nms(gains: LoopGains, s: ArrayLike, elementwise: bool = False) -> NDArray[np.complex128]:
    """Critically damped NMS(s) = wn^2 / (s + wn)^2 (dimensionless)."""
    p = _expand(gains, elementwise)
    wn = 1.0 / p["inv_omega_n"]
    return wn**2 / (np.asarray(s, dtype=complex) + wn) ** 2


def loop_gain(gains: LoopGains, s: ArrayLike, elementwise: bool = False) -> NDArray[np.complex128]:
    """Open-loop gain L(s) = C(s) / (I s^2 - m g h) with the exact delay e^{-s tau}.

    Returns an array of shape ``gains.shape + s.shape``; with ``elementwise=True``,
    parameters and ``s`` are broadcast against each other instead (configuration i at
    its own s_i).
    """
    p = _expand(gains, elementwise)
    s = np.asarray(s, dtype=complex)
    neural = neural_pid(gains, s, elementwise) * np.exp(-s * p["tau"]) * nms(gains, s, elementwise)
    controller = neural + p["k"] + p["b"] * s
    return controller / (p["inertia"] * s**2 - p["mgh"])


def closed_loop_noise_responses(
    gains: LoopGains, s: ArrayLike, elementwise: bool = False
) -> dict[str, np.ndarray]:
    """Closed-loop responses of theta and T to each noise, exact delay.

    With Delta(s) = I s^2 - m g h + C(s)::

        theta = -[PID e^{-s tau} NMS n1 + NMS n2 + n3] / Delta,   T = (m g h - I s^2) theta

    Returns a dict with keys ``theta_n1``, ``theta_n2``, ``theta_n3``, ``torque_n1``,
    ``torque_n2``, ``torque_n3`` (rad per noise unit and N m per noise unit), each of
    shape ``gains.shape + s.shape``.
    """
    p = _expand(gains, elementwise)
    s = np.asarray(s, dtype=complex)
    g_nms = nms(gains, s, elementwise)
    neural = neural_pid(gains, s, elementwise) * np.exp(-s * p["tau"]) * g_nms
    plant_den = p["inertia"] * s**2 - p["mgh"]
    delta = plant_den + neural + p["k"] + p["b"] * s
    out = {
        "theta_n1": -neural / delta,
        "theta_n2": -g_nms / delta,
        "theta_n3": -1.0 / delta,
    }
    for name in ("n1", "n2", "n3"):
        out[f"torque_{name}"] = -plant_den * out[f"theta_{name}"]
    return out


def derivative_coefficient(form: str, filter_n: float) -> float:
    """The D-term coefficient N (rad/s): ``inf`` for the ideal derivative, else filter_n."""
    if form == "ideal":
        return float("inf")
    if form == "filtered":
        if not filter_n > 0:
            raise ValueError(f"the derivative filter coefficient must be > 0; got {filter_n}")
        return float(filter_n)
    raise ValueError(f"derivative form must be 'ideal' or 'filtered'; got {form!r}")


__all__ += ["derivative_coefficient"]
