"""The double inverted pendulum of Lee, Zhang & Hogan ("Balance Model", Table 1, Fig. 3).

Link 1 (legs) pivots at the ankle, link 2 (trunk) at the hip. q1 is the ankle angle of
link 1 from the vertical and q2 the hip angle of link 2 relative to link 1, both positive
in the same rotational sense; tau1 is the ankle torque (ground on link 1) and tau2 the hip
torque (link 1 on link 2). With theta2 = q1 + q2 the absolute angle of link 2 and
s = sin, c = cos, the equations of motion M(q) q'' + C(q, q') q' + G(q) = tau are::

    M11 = j1 + m1 c1^2 + j2 + m2 (l1^2 + c2^2 + 2 l1 c2 cos q2)
    M12 = M21 = j2 + m2 (c2^2 + l1 c2 cos q2),   M22 = j2 + m2 c2^2
    C q' = m2 l1 c2 sin q2 [-(2 q1' q2' + q2'^2), q1'^2]
    G = -g [(m1 c1 + m2 l1) sin q1 + m2 c2 sin(q1 + q2), m2 c2 sin(q1 + q2)]

(the potential energy g [(m1 c1 + m2 l1) cos q1 + m2 c2 cos(q1 + q2)] has its maximum at
upright: G = dV/dq). The state is x = [q1, q2, q1', q2'].
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .bodies import STANDARD_GRAVITY

__all__ = [
    "DoublePendulum",
    "closed_loop",
    "continuous_from_semi_implicit",
    "energy",
    "linearise",
    "lqr_gain",
    "semi_implicit_from_continuous",
    "simulate_dip",
]

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class DoublePendulum:
    """Table 1: masses (kg), lengths and COM distances from the proximal joint (m),
    moments of inertia about each link's COM (kg m^2), gravity (m/s^2)."""

    m1: float
    l1: float
    c1: float
    j1: float
    m2: float
    l2: float
    c2: float
    j2: float
    g: float = STANDARD_GRAVITY

    def mass_matrix(self, q: ArrayLike) -> FloatArray:
        """M(q), shape (..., 2, 2), for q of shape (..., 2)."""
        q = np.asarray(q, dtype=float)
        cos2 = np.cos(q[..., 1])
        m11 = (
            self.j1
            + self.m1 * self.c1**2
            + self.j2
            + self.m2 * (self.l1**2 + self.c2**2 + 2 * self.l1 * self.c2 * cos2)
        )
        m12 = self.j2 + self.m2 * (self.c2**2 + self.l1 * self.c2 * cos2)
        m22 = np.full_like(m11, self.j2 + self.m2 * self.c2**2)
        return np.stack([np.stack([m11, m12], -1), np.stack([m12, m22], -1)], -2)

    def coriolis(self, q: ArrayLike, qd: ArrayLike) -> FloatArray:
        """The Coriolis and centrifugal torques C(q, q') q', shape (..., 2)."""
        q, qd = np.asarray(q, dtype=float), np.asarray(qd, dtype=float)
        hh = self.m2 * self.l1 * self.c2 * np.sin(q[..., 1])
        return np.stack(
            [-hh * (2 * qd[..., 0] * qd[..., 1] + qd[..., 1] ** 2), hh * qd[..., 0] ** 2], -1
        )

    def gravity(self, q: ArrayLike) -> FloatArray:
        """The gravitational torques G(q) = dV/dq, shape (..., 2)."""
        q = np.asarray(q, dtype=float)
        s1, s12 = np.sin(q[..., 0]), np.sin(q[..., 0] + q[..., 1])
        g1 = -self.g * ((self.m1 * self.c1 + self.m2 * self.l1) * s1 + self.m2 * self.c2 * s12)
        g2 = -self.g * self.m2 * self.c2 * s12
        return np.stack([g1, g2], -1)

    def acceleration(self, q: ArrayLike, qd: ArrayLike, tau: ArrayLike) -> FloatArray:
        """q'' = M(q)^-1 (tau - C(q, q') q' - G(q)), shape (..., 2)."""
        rhs = np.asarray(tau, dtype=float) - self.coriolis(q, qd) - self.gravity(q)
        return np.linalg.solve(self.mass_matrix(q), rhs[..., None])[..., 0]


def energy(body: DoublePendulum, x: ArrayLike) -> FloatArray:
    """Kinetic plus potential energy (J) of states x (..., 4)."""
    x = np.asarray(x, dtype=float)
    q, qd = x[..., :2], x[..., 2:]
    kinetic = 0.5 * np.einsum("...i,...ij,...j->...", qd, body.mass_matrix(q), qd)
    potential = body.g * (
        (body.m1 * body.c1 + body.m2 * body.l1) * np.cos(q[..., 0])
        + body.m2 * body.c2 * np.cos(q[..., 0] + q[..., 1])
    )
    return kinetic + potential


def linearise(body: DoublePendulum) -> tuple[FloatArray, FloatArray]:
    """A_c, B_c at upright (appendix "Double Inverted Pendulum Linearization")::

    A_c = [[0, I], [-M^-1 dG/dq, 0]],   B_c = [[0], [M^-1]]
    """
    m_inv = np.linalg.inv(body.mass_matrix(np.zeros(2)))
    a = body.m1 * body.c1 + body.m2 * body.l1
    b = body.m2 * body.c2
    dg = -body.g * np.array([[a + b, b], [b, b]])
    a_c = np.zeros((4, 4))
    a_c[:2, 2:] = np.eye(2)
    a_c[2:, :2] = -m_inv @ dg
    b_c = np.zeros((4, 2))
    b_c[2:, :] = m_inv
    return a_c, b_c


def lqr_gain(a_c: ArrayLike, b_c: ArrayLike, q: ArrayLike, r: ArrayLike) -> FloatArray:
    """The infinite-horizon LQR gain K_x (python-control ``lqr``), u = -K_x x."""
    import control

    k, _, _ = control.lqr(np.asarray(a_c), np.asarray(b_c), np.asarray(q), np.asarray(r))
    return np.asarray(k, dtype=float)


def closed_loop(a_c: ArrayLike, b_c: ArrayLike, k_x: ArrayLike) -> FloatArray:
    """A_cl = A_c - B_c K_x."""
    return np.asarray(a_c) - np.asarray(b_c) @ np.asarray(k_x)


def semi_implicit_from_continuous(a_c: ArrayLike, dt: float) -> FloatArray:
    """The semi-implicit Euler map of x' = A_c x (appendix "Discrete-to-Continuous")::

    A_d = [[I, dt I], [0, I]] + [[0, dt^2 I], [0, dt I]] A_c
    """
    a_c = np.asarray(a_c, dtype=float)
    n = a_c.shape[-1] // 2
    eye = np.eye(n)
    first = np.block([[eye, dt * eye], [np.zeros((n, n)), eye]])
    second = np.block([[np.zeros((n, n)), dt**2 * eye], [np.zeros((n, n)), dt * eye]])
    return first + second @ a_c


def continuous_from_semi_implicit(a_d: ArrayLike, dt: float) -> FloatArray:
    """The inverse map for A_c with top rows [0, I] (the appendix)::

    A_c = (1/dt) [[I, -dt I], [0, I]] (A_d - I)
    """
    a_d = np.asarray(a_d, dtype=float)
    n = a_d.shape[-1] // 2
    eye = np.eye(n)
    left = np.block([[eye, -dt * eye], [np.zeros((n, n)), eye]])
    return left @ (a_d - np.eye(2 * n)) / dt


def simulate_dip(
    body: DoublePendulum,
    k_x: ArrayLike,
    *,
    sigma_e: ArrayLike,
    sigma_eta: ArrayLike,
    sigma_v: ArrayLike,
    n_steps: int,
    dt: float,
    rng: np.random.Generator,
    batch_shape: tuple[int, ...],
) -> FloatArray:
    """Measured states z = x + v of the nonlinear model under tau = -K_x (x + e) + eta.

    Semi-implicit Euler at step dt (s): q'[k+1] = q'[k] + dt q''(q[k], q'[k], tau[k]),
    q[k+1] = q[k] + dt q'[k+1], from rest at upright. e ~ N(0, sigma_e^2 I4) (rad,
    rad/s), eta ~ N(0, sigma_eta^2 I2) (N m) and v ~ N(0, sigma_v^2 I4) are drawn per step;
    the sigmas broadcast to ``batch_shape`` (a batch of trials, iterations and noise
    levels, simulated at once). Returns z of shape (*batch_shape, n_steps, 4).
    """
    k_x = np.asarray(k_x, dtype=float)
    se = np.broadcast_to(np.asarray(sigma_e, dtype=float), batch_shape)[..., None]
    sn = np.broadcast_to(np.asarray(sigma_eta, dtype=float), batch_shape)[..., None]
    sv = np.broadcast_to(np.asarray(sigma_v, dtype=float), batch_shape)[..., None]
    x = np.zeros((*batch_shape, 4))
    z = np.empty((*batch_shape, n_steps, 4))
    for k in range(n_steps):
        e = se * rng.standard_normal((*batch_shape, 4))
        eta = sn * rng.standard_normal((*batch_shape, 2))
        v = sv * rng.standard_normal((*batch_shape, 4))
        z[..., k, :] = x + v
        tau = -np.einsum("ij,...j->...i", k_x, x + e) + eta
        qdd = body.acceleration(x[..., :2], x[..., 2:], tau)
        qd = x[..., 2:] + dt * qdd
        x = np.concatenate([x[..., :2] + dt * qd, qd], axis=-1)
    return z


def relative_error(true: ArrayLike, estimate: ArrayLike) -> float:
    """||true - estimate||_2 / ||true||_2 (spectral norm), Lee et al. Eqs. (19)-(20)."""
    true = np.asarray(true, dtype=float)
    return float(np.linalg.norm(true - np.asarray(estimate), 2) / np.linalg.norm(true, 2))


def gains_from_discrete(a_d: ArrayLike, a_c: ArrayLike, b_c: ArrayLike, dt: float):
    """Closed-loop A_cl and gain K_x from a discrete estimate of the semi-implicit map.

    A_cl = the continuous conversion of ``a_d`` with its first two rows replaced by
    [0, I]; K_x = B_c^+ (A_c - A_cl) (Lee et al. Eq. 13).
    """
    a_cl = continuous_from_semi_implicit(a_d, dt)
    n = a_cl.shape[-1] // 2
    a_cl[:n] = np.hstack([np.zeros((n, n)), np.eye(n)])
    k_x = np.linalg.pinv(np.asarray(b_c)) @ (np.asarray(a_c) - a_cl)
    return a_cl, k_x


def identification_study(
    body: DoublePendulum,
    k_x: ArrayLike,
    *,
    sigma_e_values: list[float],
    sigma_v_values: list[float],
    sigma_eta: float,
    n_trials: int,
    n_steps: int,
    dt: float,
    iterations: int,
    m: int,
    yw_max_order: int,
    rng: np.random.Generator,
):
    """OLS, CR(m) and Yule-Walker identification of A_cl and K_x over the noise grid.

    Simulates ``n_trials`` trials of ``n_steps`` steps for every (sigma_e, sigma_v) and
    iteration at once (:func:`simulate_dip`), then identifies the discrete closed loop
    from each iteration's trials by OLS (Eq. 21), CR(m) (Eq. 9) and the Yule-Walker
    VAR(p) with the AIC order (its A_1), converts it (:func:`gains_from_discrete`) and
    scores it by Eqs. (19)-(20). Returns a tidy DataFrame: one row per (sigma_e,
    sigma_v, iteration, method) with ``e_A``, ``e_K`` (fractions) and ``order``.
    """
    import pandas as pd

    from .estimators import (
        cr_estimate_from_data,
        ols_estimate,
        yule_walker_order,
        yule_walker_var,
    )

    a_c, b_c = linearise(body)
    a_cl_true = closed_loop(a_c, b_c, k_x)
    se = np.asarray(sigma_e_values, dtype=float)[:, None, None, None]
    sv = np.asarray(sigma_v_values, dtype=float)[None, :, None, None]
    shape = (len(sigma_e_values), len(sigma_v_values), int(iterations), int(n_trials))
    z = simulate_dip(
        body,
        k_x,
        sigma_e=se,
        sigma_eta=sigma_eta,
        sigma_v=sv,
        n_steps=int(n_steps),
        dt=dt,
        rng=rng,
        batch_shape=shape,
    )
    rows = []
    for i, s_e in enumerate(sigma_e_values):
        for j, s_v in enumerate(sigma_v_values):
            for it in range(int(iterations)):
                trials = z[i, j, it]
                order, _ = yule_walker_order(trials, yw_max_order)
                estimates = {
                    "OLS": (ols_estimate(trials), 1),
                    f"CR({m})": (cr_estimate_from_data(trials, m), 1),
                    "YW-AIC": (yule_walker_var(trials, order)[0][0], order),
                }
                for method, (a_d, p) in estimates.items():
                    a_cl, k_hat = gains_from_discrete(a_d, a_c, b_c, dt)
                    rows.append(
                        {
                            "sigma_e": float(s_e),
                            "sigma_v": float(s_v),
                            "sigma_eta": float(sigma_eta),
                            "iteration": it,
                            "method": method,
                            "order": p,
                            "e_A": relative_error(a_cl_true, a_cl),
                            "e_K": relative_error(k_x, k_hat),
                        }
                    )
    return pd.DataFrame(rows)


__all__ += ["gains_from_discrete", "identification_study", "relative_error"]
