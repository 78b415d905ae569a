"""The double inverted pendulum: its physics, its linearisation, LQR, the discrete maps,
and identification against exact autocorrelations, consistency and statsmodels."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.linalg import solve_continuous_are, solve_discrete_lyapunov
from statsmodels.tsa.api import VAR

from quietstance.identification import (
    cr_estimate,
    ols_from_autocorrelation,
    relative_error,
    yule_walker_order,
    yule_walker_var,
)
from quietstance.models import double_pendulum as dip
from quietstance.rng import make_rng
from quietstance.studies.lee2021.dip import identification_study

BODY = dip.DoublePendulum(25.89, 0.857, 0.582, 1.350, 42.20, 0.841, 0.328, 2.547)
CASES = {"case1": np.diag([5.0, 0.2]), "case2": 1e6 * np.diag([0.3, 10 / 3])}


def _dynamics(x, tau=None):
    tau = np.zeros(2) if tau is None else tau
    return np.concatenate([x[2:], BODY.acceleration(x[:2], x[2:], tau)])


def test_linearisation_matches_finite_differences():
    a_c, b_c = dip.linearise(BODY)
    eps = 1e-6
    jac_x = np.array([(_dynamics(eps * e) - _dynamics(-eps * e)) / (2 * eps) for e in np.eye(4)]).T
    jac_u = np.array(
        [
            (_dynamics(np.zeros(4), eps * e) - _dynamics(np.zeros(4), -eps * e)) / (2 * eps)
            for e in np.eye(2)
        ]
    ).T
    np.testing.assert_allclose(a_c, jac_x, atol=1e-7)
    np.testing.assert_allclose(b_c, jac_u, atol=1e-9)


def test_unforced_motion_conserves_energy():
    sol = solve_ivp(
        lambda t, x: _dynamics(x), (0, 2.0), [0.1, -0.2, 0.05, 0.3], rtol=1e-11, atol=1e-12
    )
    energy = dip.energy(BODY, sol.y.T)
    assert np.ptp(energy) < 1e-8 * abs(energy[0])
    assert np.max(np.abs(sol.y[:2])) > 0.3  # it really moved (it falls)


@pytest.mark.parametrize("case", CASES)
def test_lqr_gain_solves_the_riccati_equation(case):
    a_c, b_c = dip.linearise(BODY)
    r = CASES[case]
    k = dip.lqr_gain(a_c, b_c, np.eye(4), r)
    p = solve_continuous_are(a_c, b_c, np.eye(4), r)
    np.testing.assert_allclose(k, np.linalg.solve(r, b_c.T @ p), rtol=1e-8)
    assert np.all(np.linalg.eigvals(dip.closed_loop(a_c, b_c, k)).real < 0)


def test_discrete_continuous_round_trip():
    a_c, b_c = dip.linearise(BODY)
    a_cl = dip.closed_loop(a_c, b_c, dip.lqr_gain(a_c, b_c, np.eye(4), CASES["case1"]))
    for dt in (0.01, 0.002):
        a_d = dip.semi_implicit_from_continuous(a_cl, dt)
        np.testing.assert_allclose(
            dip.continuous_from_semi_implicit(a_d, dt), a_cl, rtol=1e-10, atol=1e-9
        )


def test_semi_implicit_map_is_one_step_of_the_linear_simulation():
    a_c, _ = dip.linearise(BODY)
    dt, x = 0.01, np.array([0.01, -0.02, 0.03, 0.01])
    qd = x[2:] + dt * (a_c @ x)[2:]
    step = np.concatenate([x[:2] + dt * qd, qd])
    np.testing.assert_allclose(dip.semi_implicit_from_continuous(a_c, dt) @ x, step, rtol=1e-12)


def _exact_closed_loop_autocorrelation(case, sigma_e, sigma_eta, sigma_v, dt, lags):
    """R_zz(k) of the linearised, semi-implicitly discretised closed loop (Lyapunov)."""
    a_c, b_c = dip.linearise(BODY)
    k = dip.lqr_gain(a_c, b_c, np.eye(4), CASES[case])
    a_d = dip.semi_implicit_from_continuous(dip.closed_loop(a_c, b_c, k), dt)
    m_inv = b_c[2:]
    b_d = np.vstack([dt**2 * m_inv, dt * m_inv])  # tau enters like q''
    g = np.hstack([-b_d @ k, b_d])  # w = [e, eta]
    cov_w = np.diag([sigma_e**2] * 4 + [sigma_eta**2] * 2)
    p = solve_discrete_lyapunov(a_d, g @ cov_w @ g.T)
    r = [p + sigma_v**2 * np.eye(4)]
    for lag in range(1, lags + 1):
        r.append(np.linalg.matrix_power(a_d, lag) @ p)
    return np.stack(r), a_d, p


@pytest.mark.parametrize("case", CASES)
def test_cr_returns_the_closed_loop_from_exact_autocorrelations(case):
    r, a_d, p = _exact_closed_loop_autocorrelation(case, 0.02, 0.01, 0.003, 0.01, 11)
    np.testing.assert_allclose(cr_estimate(r, 10), a_d, atol=1e-8)
    # and through the appendix's conversion to A_cl and K_x (Eq. 13)
    a_c, b_c = dip.linearise(BODY)
    k = dip.lqr_gain(a_c, b_c, np.eye(4), CASES[case])
    a_cl, k_hat = dip.gains_from_discrete(cr_estimate(r, 10), a_c, b_c, 0.01)
    assert relative_error(dip.closed_loop(a_c, b_c, k), a_cl) < 1e-8
    assert relative_error(k, k_hat) < 1e-8
    ols = ols_from_autocorrelation(r)
    np.testing.assert_allclose(ols, a_d @ p @ np.linalg.inv(p + 0.003**2 * np.eye(4)), atol=1e-10)
    assert np.linalg.norm(ols - a_d) > 1e-3  # the OLS bias is real


def test_cr_gain_error_falls_as_trials_grow_longer_and_ols_does_not():
    # consistency: the CR error shrinks like 1/sqrt(length); the OLS error is a bias
    a_c, b_c = dip.linearise(BODY)
    k = dip.lqr_gain(a_c, b_c, np.eye(4), CASES["case2"])
    cr, ols = [], []
    for n_steps in (1500, 24000):  # 15 s and 240 s trials
        table = identification_study(
            BODY,
            k,
            sigma_e_values=[0.02],
            sigma_v_values=[0.003],
            sigma_eta=0.01,
            n_trials=2,
            n_steps=n_steps,
            dt=0.01,
            iterations=6,
            m=10,
            yw_max_order=2,
            rng=make_rng(4, "consistency", n_steps),
        )
        cr.append(table.loc[table["estimator"] == "CR(10)", "e_K"].mean())
        ols.append(table.loc[table["estimator"] == "OLS", "e_K"].mean())
    # 16 times longer: 1/4 of the error in expectation; allow for six iterations' scatter
    assert cr[1] < 0.5 * cr[0]
    assert min(ols) > 0.5 and ols[1] > 0.8 * ols[0]


def test_yule_walker_matches_statsmodels_var():
    rng = make_rng(5, "var2")
    a1 = np.array([[0.5, 0.2, 0.0], [-0.1, 0.4, 0.1], [0.0, 0.1, 0.3]])
    a2 = np.array([[-0.3, 0.1, 0.0], [0.05, 0.2, 0.0], [0.0, 0.0, -0.2]])
    n = 20000
    z = np.zeros((n, 3))
    noise = rng.standard_normal((n, 3))
    for t in range(2, n):
        z[t] = a1 @ z[t - 1] + a2 @ z[t - 2] + noise[t]
    coefs, sigma = yule_walker_var(z[None], 2)
    fit = VAR(z).fit(2, trend="n")
    np.testing.assert_allclose(coefs, fit.coefs, atol=0.015)  # the diagonal is ~1
    np.testing.assert_allclose(sigma, fit.sigma_u, atol=2e-3)
    order, _ = yule_walker_order(z[None], 6)
    assert order == VAR(z).select_order(6, trend="n").aic == 2
    # order 1 Yule-Walker is OLS in its autocorrelation form (the appendix's remark)
    from quietstance.identification import autocorrelation

    np.testing.assert_allclose(
        yule_walker_var(z[None], 1)[0][0],
        ols_from_autocorrelation(autocorrelation(z[None], 1)),
        atol=1e-12,
    )


def test_yule_walker_matches_statsmodels_on_dip_data():
    a_c, b_c = dip.linearise(BODY)
    k = dip.lqr_gain(a_c, b_c, np.eye(4), CASES["case1"])
    z = dip.simulate_dip(
        BODY,
        k,
        sigma_e=0.02,
        sigma_eta=0.01,
        sigma_v=0.003,
        n_steps=9000,
        dt=0.01,
        rng=make_rng(6, "dip-var"),
        batch_shape=(1,),
    )
    # order 1, where Yule-Walker and least squares coincide up to O(1/N) end terms (at
    # higher orders the near-unit-root sampled dynamics separate the two estimators)
    coefs, _ = yule_walker_var(z, 1)
    fit = VAR(z[0]).fit(1, trend="n")
    np.testing.assert_allclose(coefs, fit.coefs, atol=0.015)  # the diagonal is ~1


def test_identification_table_is_tidy():
    a_c, b_c = dip.linearise(BODY)
    k = dip.lqr_gain(a_c, b_c, np.eye(4), CASES["case1"])
    table = identification_study(
        BODY,
        k,
        sigma_e_values=[0.01, 0.03],
        sigma_v_values=[0.005],
        sigma_eta=0.01,
        n_trials=2,
        n_steps=2000,
        dt=0.01,
        iterations=2,
        m=5,
        yw_max_order=3,
        rng=make_rng(1, "tidy"),
    )
    assert len(table) == 2 * 1 * 2 * 3
    assert set(table["estimator"]) == {"OLS", "CR(5)", "YW-AIC"}
    assert (table["e_A"] > 0).all() and (table["e_K"] > 0).all()
