"""The joint lean and torque Whittle fit: its spectral matrix, likelihood, bound and fit.

Oracles independent of the estimator: the fine-step RK4 oracle (:mod:`continuous_body`,
no project code) recording lean and the whole ankle torque together through the lab's
filter, and SciPy's Welch cross-spectral matrix of it (``csd``); the likelihood's
gradient and expected Hessian by finite differences of its value; and two information
inequalities: the joint bound is never above either channel's own
(:func:`whittle_crlb`), and it tends to the lean's as the torque's sensor noise grows.
"""

from __future__ import annotations

import functools

import numpy as np
import pytest
from continuous_body import AVERAGE, MASANI, simulate_lab
from scipy.signal import csd, welch

from quietstance.identification.whittle_bound import whittle_crlb
from quietstance.identification.whittle_joint import (
    JOINT_PARAMETERS,
    _joint_score,
    _JointModel,
    fit_whittle_joint,
    whittle_crlb_joint,
)
from quietstance.identification.whittle_spectrum import sway_spectrum

FS, H = 100.0, 5e-4  # the recording's rate and the oracle's step
LOWPASS = {"cutoff_hz": 10.0, "order": 4, "zero_phase": True}
LASER, TORQUE = 2e-4, 0.05  # sensor SDs per sample: a noisy lean (rad), a plate's torque (N m)
TRUTH = dict(MASANI, tau=0.08, inv_omega_n=0.1, sd_n1=0.0, sd_n2=0.0, sd_n3=15.0,
             sd_sensor=LASER, sd_torque=TORQUE)  # fmt: skip
REC = dict(noise_taus=[0.0, 0.0, 0.0], lowpass=LOWPASS, filter_rate=1 / H)
MGH = AVERAGE["m"] * 9.81 * AVERAGE["h"]
LOOP_FREE = ["k", "b", "kp", "ki", "kd", "sd_n3", "sd_sensor"]


@functools.cache
def _pair(seed: int, duration: float = 300.0) -> tuple[np.ndarray, np.ndarray]:
    """The oracle's lean and whole ankle torque of one trial, each with its sensor noise."""
    theta, torque = simulate_lab(duration, fs=FS, h=H, disturbance_psd=2.25,
                                 measured_disturbance=True, torque_sample="mean",
                                 seed=seed)  # fmt: skip
    rng = np.random.default_rng(seed + 2000)
    return theta + LASER * rng.standard_normal(theta.size), torque + TORQUE * rng.standard_normal(
        torque.size
    )


def _model(f: np.ndarray) -> _JointModel:
    return _JointModel(f, fs=FS, mgh=MGH, inertia=AVERAGE["inertia"], noise_taus=np.zeros(3),
                       lowpass=(10.0, 4, 2), filter_rate=1 / H, n_alias=3,
                       derivative_n=np.inf)  # fmt: skip


def _spectra(params: dict, f: np.ndarray, torque: bool = False) -> np.ndarray:
    """The model's S_xx, S_xy~, S_y~y~ (y~ the torque as a lean, y / P); with ``torque``
    the torque's own S_xy = P S_xy~, S_yy = P^2 S_y~y~."""
    theta = np.array([params[n] for n in JOINT_PARAMETERS])
    spec = _model(f).evaluate(theta, np.zeros(0, np.int64))[0]
    if torque:
        factor = MGH + AVERAGE["inertia"] * (2 * np.pi * f) ** 2  # independent of the code
        spec = spec * np.array([np.ones_like(f), factor, factor**2])
    return spec


def test_spectral_matrix_matches_a_fine_step_simulation():
    """Welch auto- and cross-spectra of 8 x 300 s of the oracle: each log band's mean ratio
    within 4 of its SEs (across the trials) of 1; the quadrature spectrum nil."""
    n, got = 8, []
    for i in range(n):
        x, y = _pair(300 + i)
        f, pxx = welch(x, fs=FS, nperseg=2000)
        _, pyy = welch(y, fs=FS, nperseg=2000)
        _, pxy = csd(x, y, fs=FS, nperseg=2000)
        got.append([pxx, pxy.real, pyy, pxy.imag])
    got = np.array(got)  # (trials, 4, f)
    ok = (f >= 0.1) & (f <= 15.0)
    model = _spectra(TRUTH, f[ok], torque=True)
    edges = np.geomspace(0.1, 15.0, 14)
    for j, name in enumerate(["xx", "xy", "yy"]):
        ratio = got[:, j, ok] / model[j]
        for lo, hi in zip(edges[:-1], edges[1:], strict=True):
            band = ratio[:, (f[ok] >= lo) & (f[ok] < hi)].mean(axis=1)
            mean, se = band.mean(), band.std(ddof=1) / np.sqrt(n)
            assert abs(mean - 1) < 4 * se + 1e-3, (name, lo, hi, mean, se)
    quad = got[:, 3, ok].mean(axis=0) / np.sqrt(model[0] * model[2])
    assert np.median(np.abs(quad)) < 0.05
    # the diagonal is the univariate model's lean and torque spectrum
    lean = sway_spectrum({k: TRUTH[k] for k in JOINT_PARAMETERS[:-1]}, f[ok], FS, AVERAGE, **REC)
    np.testing.assert_allclose(model[0], lean, rtol=1e-12)
    torque = sway_spectrum(dict({k: TRUTH[k] for k in JOINT_PARAMETERS[:-1]}, sd_sensor=TORQUE),
                           f[ok], FS, AVERAGE, channel="torque", **REC)  # fmt: skip
    np.testing.assert_allclose(model[2], torque, rtol=1e-12)


def _score_at(params: dict, f, counts, sums, info=False):
    free = [*LOOP_FREE, "sd_torque"]
    theta = np.array([params[n] for n in JOINT_PARAMETERS])
    which = np.array([JOINT_PARAMETERS.index(n) for n in free], np.int64)
    spec, ds = _model(f).evaluate(theta, which)
    return _joint_score(spec, ds, counts, sums, info)


def _moved(params: dict, name: str, h: float) -> dict:
    """The parameters with ``name`` moved by h (an SD's logarithm by h)."""
    out = dict(params)
    out[name] = params[name] * np.exp(h) if name.startswith("sd") else params[name] + h
    return out


def test_gradient_and_information_match_finite_differences():
    """-l's closed-form gradient against central differences of -l, and the expected
    information against the Hessian of -l at the truth with I replaced by its mean.

    Noisy sensors (1 mrad, 1 N m) keep det S well above the round-off of a d - c^2: with
    the fit's quiet ones -l's value carries ~1e-10 of relative noise per ordinate, which
    central differences of it would amplify (the gradient itself has none)."""
    f = np.geomspace(0.02, 20.0, 120)
    counts = np.full(f.size, 7.0)
    free = [*LOOP_FREE, "sd_torque"]
    truth = dict(TRUTH, sd_sensor=1e-3, sd_torque=1.0)
    point = dict(truth, k=650.0, kd=180.0, sd_sensor=1.3e-3)
    rng = np.random.default_rng(4)
    spec = _spectra(truth, f)
    mean = spec * counts
    # periodogram sums as the data give them: 7 complex normal 2-vectors of covariance S
    low = np.sqrt(spec[0])
    chol = np.array([[low, 0 * low], [spec[1] / low, np.sqrt(spec[2] - spec[1] ** 2 / spec[0])]])
    z = rng.standard_normal((2, 7, f.size)) + 1j * rng.standard_normal((2, 7, f.size))
    x = (chol[0, 0] * z[0]) / np.sqrt(2)
    y = (chol[1, 0] * z[0] + chol[1, 1] * z[1]) / np.sqrt(2)
    sums = np.array([(np.abs(x) ** 2).sum(0), (x * y.conj()).real.sum(0), (np.abs(y) ** 2).sum(0)])
    _, grad, _ = _score_at(point, f, counts, sums)
    for i, name in enumerate(free):
        h = 1e-5 if name.startswith("sd") else 1e-5 * max(point[name], 1.0)
        up = _score_at(_moved(point, name, h), f, counts, sums)[0]
        down = _score_at(_moved(point, name, -h), f, counts, sums)[0]
        assert abs((up - down) / (2 * h) - grad[i]) < 1e-5 * (abs(grad[i]) + 1.0), name
    _, _, fisher = _score_at(truth, f, counts, mean, info=True)
    hessian = np.empty_like(fisher)
    for i, name in enumerate(free):  # 1e-4: the gradient's round-off / h stays below 1e-4
        h = 1e-4 if name.startswith("sd") else 1e-4 * max(truth[name], 1.0)
        up = _score_at(_moved(truth, name, h), f, counts, mean)[1]
        down = _score_at(_moved(truth, name, -h), f, counts, mean)[1]
        hessian[i] = (up - down) / (2 * h)
    scale = np.sqrt(np.outer(np.diag(fisher), np.diag(fisher)))
    assert np.max(np.abs(hessian - fisher) / scale) < 1e-4


@pytest.mark.parametrize("design", ["white", "coloured"])
def test_joint_bound_is_never_above_either_channels_own(design):
    """The joint data hold each channel's: its information dominates both."""
    taus = [0.0] * 3 if design == "white" else [100.0, 100.0, 0.25]
    noise = {} if design == "white" else dict(sd_n1=0.005, sd_n2=4.5, sd_n3=0.2)
    p = dict(TRUTH, **noise)
    free = LOOP_FREE + (["sd_n1", "sd_n2"] if noise else [])
    kw = dict(REC, noise_taus=taus)
    loop = {k: p[k] for k in JOINT_PARAMETERS[:-1]}
    joint = whittle_crlb_joint(p, FS, AVERAGE, [300.0] * 5, free=[*free, "sd_torque"], **kw)
    lean = whittle_crlb(loop, FS, AVERAGE, [300.0] * 5, free=free, **kw)
    torque = whittle_crlb(dict(loop, sd_sensor=TORQUE), FS, AVERAGE, [300.0] * 5, free=free,
                          channel="torque", **kw)  # fmt: skip
    for q in lean.se:
        assert joint.se[q] <= min(lean.se[q], torque.se[q]) * (1 + 1e-9), q
    # and the noisy lean gains from the torque: B + Kd's bound falls by far
    assert joint.se["b+kd"] < 0.7 * lean.se["b+kd"]
    # a torque drowned in its sensor's noise adds nothing: the joint bound -> the lean's
    deaf = whittle_crlb_joint(dict(p, sd_torque=1e4), FS, AVERAGE, [300.0] * 5,
                              free=[*free, "sd_torque"], **kw)  # fmt: skip
    for q in lean.se:
        assert abs(deaf.se[q] / lean.se[q] - 1) < 0.01, q


def test_fit_recovers_the_loop_from_lean_and_torque():
    """5 x 300 s of the oracle's noisy lean and torque, tau and 1/wn known: every free
    gain and combination within 3 SEs of the truth, the SEs within 30 % of the joint
    bound, and B + Kd's SE well below the lean-only fit's.

    The fit turns the torque into a lean (y / P by the whole trial's DFT) before the
    taper and the bins: tapered or binned as it is, the torque would not be P times the
    tapered lean (w T - P (w theta) = I (2 w' theta' + w'' theta)) nor P constant in a
    bin, and the sensor SDs would absorb that (sd_torque 1.6 times its truth here).
    """
    pairs = [_pair(400 + i) for i in range(5)]
    fixed = {k: TRUTH[k] for k in ("tau", "inv_omega_n", "sd_n1", "sd_n2")}
    start = dict(k=400.0, b=20.0, kp=300.0, ki=50.0, kd=150.0)
    kw = dict(REC, fixed=fixed, start=start)
    fit = fit_whittle_joint([p[0] for p in pairs], [p[1] for p in pairs], FS, AVERAGE, **kw)
    truth = dict(TRUTH, **{"k+kp": 700.0, "b+kd": 205.0})
    bound = whittle_crlb_joint(TRUTH, FS, AVERAGE, [300.0] * 5, free=list(fit.bound.free), **REC)
    assert fit.converged and len(fit.starts) == 4
    for q in ["k", "b", "kp", "ki", "kd", "k+kp", "b+kd"]:
        assert abs(fit.estimates[q] - truth[q]) <= 3 * fit.bound.se[q], (q, fit.estimates[q])
        assert abs(fit.bound.se[q] / bound.se[q] - 1) < 0.3, q
    for q in ["sd_n3", "sd_sensor", "sd_torque"]:
        assert abs(fit.estimates[q] - truth[q]) <= 3 * fit.bound.se[q], (q, fit.estimates[q])
    assert abs(fit.estimates["sd_torque"] / TORQUE - 1) < 0.15
    from quietstance.identification.whittle import fit_whittle

    lean = fit_whittle([p[0] for p in pairs], FS, AVERAGE, n_starts=1, **kw)
    assert fit.bound.se["b+kd"] < 0.7 * lean.bound.se["b+kd"]
    assert list(fit.table().quantity).count("sd_torque") == 1


KW = dict(fs=FS, body=AVERAGE, noise_taus=[0, 0, 0], n_starts=1,
          fixed={k: TRUTH[k] for k in ("k", "b", "kp", "ki", "kd", "tau", "inv_omega_n",
                                       "sd_n1", "sd_n2")})  # fmt: skip


def _noise(n: int = 1000, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    x = 1e-3 * rng.standard_normal(n)
    return x, 500.0 * x + 0.05 * rng.standard_normal(n)


@pytest.mark.bad_input(
    "library",
    "fit_whittle_joint: lean and torque trials that do not pair (count, length), NaN, a "
    "constant torque, a trial too short",
    "ValueError naming the trial and both counts or lengths",
)
def test_unpaired_or_bad_trials_are_refused_naming_them():
    x, y = _noise()
    with pytest.raises(ValueError, match="leans has 2 trials but torques 1"):
        fit_whittle_joint([x, x], [y], **KW)
    with pytest.raises(ValueError, match=r"leans\[0\] has 1000 samples but torques\[0\] 999"):
        fit_whittle_joint([x], [y[:-1]], **KW)
    with pytest.raises(ValueError, match=r"torques\[0\]"):
        fit_whittle_joint([x], [np.where(np.arange(y.size) == 5, np.nan, y)], **KW)
    with pytest.raises(ValueError, match=r"torques\[0\] is constant"):
        fit_whittle_joint([x], [np.ones_like(y)], **KW)
    with pytest.raises(ValueError, match=r"leans\[0\] has 100 samples"):
        fit_whittle_joint([x[:100]], [y[:100]], **KW)


@pytest.mark.bad_input(
    "library",
    "fit_whittle_joint / whittle_crlb_joint: a sensor SD held at 0, an unknown parameter",
    "ValueError: the singular spectral matrix, or the unknown name",
)
@pytest.mark.bad_input(
    "library",
    "fit_whittle_joint: a torque in the wrong unit (COP in m, or mm), of the wrong sign, or "
    "a sample out of step with the lean",
    "ValueError naming torques: the cross-spectrum's ratio to the lean's, or the lag in ms",
)
def test_torques_that_are_not_the_leans_pendulum_torque_are_refused():
    x, y = _pair(400)
    kw = dict(REC, fixed={k: TRUTH[k] for k in ("tau", "inv_omega_n", "sd_n1", "sd_n2")},
              n_starts=1)  # fmt: skip
    mg = AVERAGE["m"] * 9.81
    for torque in (y / mg, 1000 * y, -y):  # COP in m, N mm, the sign flipped
        with pytest.raises(ValueError, match="torques do not match leans"):
            fit_whittle_joint([x], [torque], FS, AVERAGE, **kw)
    with pytest.raises(ValueError, match=r"torques lag leans by about (9\.9\d|10) ms"):
        fit_whittle_joint([x[1:]], [y[:-1]], FS, AVERAGE, **kw)
    with pytest.raises(ValueError, match=r"torques lead leans by about (9\.9\d|10) ms"):
        fit_whittle_joint([x[:-1]], [y[1:]], FS, AVERAGE, **kw)


@pytest.mark.bad_input(
    "library",
    "fit_whittle_joint: a lean computed from the same plate's COP (one signal twice)",
    "ValueError: leans and torques are one signal, fit one of them alone",
)
def test_a_lean_computed_from_the_torque_is_refused_as_no_second_sensor():
    from quietstance.posturography.com import com_by_lowpass

    _, y = _pair(400)
    mg = AVERAGE["m"] * 9.81
    omega0 = np.sqrt(MGH / AVERAGE["inertia"])
    lean = com_by_lowpass(y / mg, FS, omega0) / AVERAGE["h"]  # the COM over h, from the COP
    kw = dict(REC, fixed={k: TRUTH[k] for k in ("tau", "inv_omega_n", "sd_n1", "sd_n2")},
              n_starts=1)  # fmt: skip
    with pytest.raises(ValueError, match="leans and torques are one signal"):
        fit_whittle_joint([lean], [y], FS, AVERAGE, **kw)


def test_a_silent_sensor_and_unknown_names_are_refused():
    x, y = _noise()
    for sensor in ("sd_sensor", "sd_torque"):
        with pytest.raises(ValueError, match=rf"fixed\['{sensor}'\] must be > 0"):
            fit_whittle_joint([x], [y], **dict(KW, fixed=dict(KW["fixed"], **{sensor: 0.0})))
    with pytest.raises(ValueError, match="unknown parameter 'sd_cop'"):
        fit_whittle_joint([x], [y], bounds={"sd_cop": (0, 1)}, **KW)
    with pytest.raises(ValueError, match=r"unknown parameters \['sd_cop'\]; known: .*sd_torque"):
        fit_whittle_joint([x], [y], start={"sd_cop": 1.0}, **KW)
    with pytest.raises(ValueError, match="lacks 'sd_torque'"):
        whittle_crlb_joint({k: TRUTH[k] for k in JOINT_PARAMETERS[:-1]}, FS, AVERAGE, [60.0],
                           free=["k"], **REC)  # fmt: skip
    with pytest.raises(ValueError, match="free must be distinct names"):
        whittle_crlb_joint(TRUTH, FS, AVERAGE, [60.0], free=["k", "sd_cop"], **REC)


# ------------------------------------------------------------------ the search's driver


def _rosenbrock(x: np.ndarray) -> tuple[float, np.ndarray]:
    from scipy.optimize import rosen, rosen_der

    return float(rosen(x)), rosen_der(x)


@pytest.mark.parametrize("maxiter", [2000, 7])
@pytest.mark.parametrize("start", [[-1.2, 1.0, 0.5, -0.3], [2.0, 2.0, 2.0, 2.0]])
def test_the_lbfgsb_driver_is_scipys_minimize_bit_for_bit(start, maxiter):
    """whittle_search.lbfgsb drives SciPy's compiled L-BFGS-B itself: against
    scipy.optimize.minimize on a bounded Rosenbrock (some bounds active), the same x,
    value, iterations, evaluations and message, to the last bit."""
    from scipy.optimize import minimize

    from quietstance.identification.whittle_search import OPTIONS, lbfgsb

    lo, hi = np.array([-2.0, 0.3, -2.0, 1.2]), np.array([2.0, 2.0, 0.8, 3.0])
    opts = dict(OPTIONS, maxiter=maxiter)
    ours = lbfgsb(_rosenbrock, np.array(start), lo, hi, **opts)
    theirs = minimize(_rosenbrock, np.array(start), jac=True, method="L-BFGS-B",
                      bounds=list(zip(lo, hi, strict=True)), options=opts)  # fmt: skip
    assert np.array_equal(ours.x, theirs.x) and ours.fun == theirs.fun
    assert (ours.nit, ours.nfev, ours.success, ours.message) == (
        theirs.nit, theirs.nfev, theirs.success, theirs.message)  # fmt: skip
    assert ours.success == (maxiter == 2000)
