"""A Whittle fit's held inputs: their sensitivity, the plug-in SEs and the bound with a prior.

Oracles independent of the formulas: refits of the fine-step RK4 oracle's lean
(:mod:`continuous_body`, no project code) with a held input moved (the estimator's own
response to its input, against J = -F_tt^-1 F_tu); the lean spectrum's exact invariance
under scaling the body and every torque together (J's body columns, summed, are the
estimates themselves); and the bound's two limits, the input known (its SD -> 0) and
free (-> inf), against :func:`whittle_crlb`. A lean computed from the oracle's COP
by the plate's low-pass COM estimate, refitted with the body moved, checks the data's
part of J (``lean_from_torque``).
"""

from __future__ import annotations

import functools

import numpy as np
import pytest
from continuous_body import AVERAGE, MASANI, simulate_lab

from quietstance.identification.whittle import fit_whittle
from quietstance.identification.whittle_bound import whittle_crlb
from quietstance.identification.whittle_inputs import _with_body, input_uncertainty
from quietstance.identification.whittle_spectrum import SpectrumModel
from quietstance.posturography.com import com_by_lowpass

FS, H = 100.0, 5e-4  # the recording's rate and the oracle's step
LOWPASS = {"cutoff_hz": 10.0, "order": 4, "zero_phase": True}
LASER = 2e-5  # the lean's sensor SD per sample (rad)
TRUTH = dict(MASANI, tau=0.08, inv_omega_n=0.1, sd_n1=0.0, sd_n2=0.0, sd_n3=15.0,
             sd_sensor=LASER)  # fmt: skip
REC = dict(noise_taus=[0.0, 0.0, 0.0], lowpass=LOWPASS, filter_rate=1 / H)
# B held (at the truth): no bound binds, so the fit moves as the unconstrained J says
HELD = dict(b=5.0, tau=0.08, inv_omega_n=0.1, sd_n1=0.0, sd_n2=0.0)
FREE = ("k", "kp", "ki", "kd", "sd_n3", "sd_sensor")
BODY_SD = {"m": 0.01, "h": 0.02, "shape": 0.05}


@functools.cache
def _leans() -> tuple[np.ndarray, ...]:
    """Three 300 s trials of the oracle's lean, each with the laser's white noise."""
    out = []
    for seed in (11, 12, 13):
        theta, _ = simulate_lab(300.0, fs=FS, h=H, disturbance_psd=2.25, seed=seed)
        out.append(theta + LASER * np.random.default_rng(seed + 500).standard_normal(theta.size))
    return tuple(out)


def _fit(held: dict, body: dict):
    return fit_whittle(list(_leans()), FS, body, fixed=held, start=MASANI, n_starts=1, **REC)


def _change(new, old, name: str) -> float:
    """The estimate's change in the fitted coordinates (an SD by its logarithm)."""
    a, b = new.estimates[name], old.estimates[name]
    return float(np.log(a / b)) if name.startswith("sd") else a - b


def test_the_sensitivity_to_a_held_input_is_the_refits():
    base = _fit(HELD, AVERAGE)
    u = input_uncertainty(base.estimates, FS, AVERAGE, [300.0] * 3, free=base.bound.free,
                          inputs_sd={"inv_omega_n": 0.01, **BODY_SD},
                          covariance=base.bound.covariance, **REC)  # fmt: skip
    assert base.bound.free == FREE and u.inputs == ("inv_omega_n", "log_mgh", "log_inertia")
    # the independent sources' effects add up to the inputs' covariance, and m's moves
    # log m g h and log I alike (m g h and I are both proportional to m)
    assert u.sources == ("inv_omega_n", "m", "h", "shape")
    e, j = u.source_effects, u.sensitivity
    np.testing.assert_allclose(e @ e.T, j @ u.input_covariance @ j.T, rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose(e[:, 1], (j[:, 1] + j[:, 2]) * 0.01, rtol=1e-12)
    step = 5e-4  # 1/wn moved by 0.5 ms, a twentieth of the population's SD
    moved = _fit(HELD | {"inv_omega_n": 0.1 + step}, AVERAGE)
    heavier = _fit(HELD, AVERAGE | {"m": AVERAGE["m"] * np.exp(0.01)})  # m g h +1 %, I kept
    for i, name in enumerate(FREE):
        se = np.sqrt(base.bound.covariance[i, i])
        # the refit's change per 1-SD error of the input, against J's, in data SEs
        got = _change(moved, base, name) / step * 0.01
        assert abs(got - u.sensitivity[i, 0] * 0.01) < 0.15 * se + 0.05 * abs(got), name
        got = _change(heavier, base, name) / 0.01
        want = u.sensitivity[i, 1]
        assert abs(got - want) < 0.05 * se / 0.01 + 0.01 * abs(want), name


def test_a_parameter_at_its_bound_stays_there_as_the_input_moves():
    # B kept >= 10 N m s/rad, above its truth (5): the fit ends at the bound, and moving
    # 1/wn moves the others as the information without B says, not with it
    held = {k: v for k, v in HELD.items() if k != "b"}
    fit = functools.partial(fit_whittle, list(_leans()), FS, AVERAGE, start=MASANI | {"b": 20.0},
                            n_starts=1, bounds={"b": (10.0, 500.0)}, **REC)  # fmt: skip
    base, step = fit(fixed=held), 5e-4
    moved = fit(fixed=held | {"inv_omega_n": 0.1 + step})
    assert base.at_bound == ("b",) and moved.estimates["b"] == base.estimates["b"]
    args = (base.estimates, FS, AVERAGE, [300.0] * 3)
    kw = dict(free=base.bound.free, inputs_sd={"inv_omega_n": 0.01}, **REC)
    pinned = input_uncertainty(*args, at_bound=base.at_bound, **kw)
    unpinned = input_uncertainty(*args, **kw)
    for i, name in enumerate(base.bound.free):
        got = _change(moved, base, name) / step
        se = np.sqrt(base.bound.covariance[i, i]) / 0.01  # a data SE per 1-SD input error
        assert abs(got - pinned.sensitivity[i, 0]) < 0.15 * se + 0.05 * abs(got), name
    kd = base.bound.free.index("kd")
    assert abs(unpinned.sensitivity[kd, 0]) > 1.5 * abs(pinned.sensitivity[kd, 0])
    with pytest.raises(ValueError, match=r"at_bound names \['tau'\]"):
        input_uncertainty(*args, at_bound=["tau"], **kw)


def test_scaling_the_body_and_every_torque_together_leaves_the_lean_unchanged():
    # I theta'' = m g h theta - T: the lean's spectrum is the same with I, m g h, every
    # gain and the torque noise all times c, so J's body columns add up to the gains
    # themselves (and to 1 for the torque noise's log SD, 0 for the sensor's)
    est, free = TRUTH | {"k": 640.0, "kd": 190.0}, ("b", *FREE)  # every torque's gain free
    u = input_uncertainty(est, FS, AVERAGE, [300.0] * 5, free=free, inputs_sd=BODY_SD, **REC)
    assert u.inputs == ("log_mgh", "log_inertia")
    scale = u.sensitivity[:, 0] + u.sensitivity[:, 1]
    want = [est[n] if not n.startswith("sd") else float(n == "sd_n3") for n in free]
    np.testing.assert_allclose(scale, want, rtol=1e-5, atol=1e-6)
    # and a body known to within 1 %, 2 % and 5 % widens K + Kp's SE to about m g h's own
    # error (2.2 %): the data's is 1 %
    data = whittle_crlb(est, FS, AVERAGE, [300.0] * 5, free=free, **REC)
    assert u.plugin.relative_se["k+kp"] > 2 * data.relative_se["k+kp"]
    assert 0.015 < u.plugin.relative_se["k+kp"] < 0.04


@functools.cache
def _plate_cops() -> tuple[np.ndarray, ...]:
    """Three 300 s trials of the oracle's COP (its whole ankle torque over M g), with a
    force plate's white noise."""
    out = []
    for seed in (21, 22, 23):
        _, torque = simulate_lab(300.0, fs=FS, h=H, disturbance_psd=2.25, seed=seed,
                                 measured_disturbance=True)  # fmt: skip
        noise = 2e-5 * np.random.default_rng(seed + 500).standard_normal(torque.size)
        out.append(torque / (AVERAGE["m"] * 9.81) + noise)
    return tuple(out)


def _plate_fit(body: dict):
    """The Whittle fit of the lean the plate's low-pass COM estimate gives with ``body``."""
    w0 = np.sqrt(body["m"] * 9.81 * body["h"] / body["inertia"])
    leans = [com_by_lowpass(cop, FS, w0) / body["h"] for cop in _plate_cops()]
    return fit_whittle(leans, FS, body, fixed=HELD, start=MASANI, n_starts=1, **REC)


def test_a_lean_from_the_plate_moves_with_the_body_as_lean_from_torque_says():
    # the lean is the COP through the body's own filter: a heavier or wider body moves the
    # data and the model, and the refits follow J with the data's part, not without it
    base = _plate_fit(AVERAGE)
    kw = dict(free=base.bound.free, inputs_sd=BODY_SD, covariance=base.bound.covariance, **REC)
    args = (base.estimates, FS, AVERAGE, [300.0] * 3)
    plate = input_uncertainty(*args, lean_from_torque=True, **kw)
    model_only = input_uncertainty(*args, **kw)
    for col, key, step in ((0, "m", 0.01), (1, "inertia", 0.02)):  # log m g h, log I
        moved = _plate_fit(AVERAGE | {key: AVERAGE[key] * np.exp(step)})
        for i, name in enumerate(("k", "kp", "ki", "kd")):  # the gains (SDs take the scale)
            se = np.sqrt(base.bound.covariance[i, i]) / step
            got = _change(moved, base, name) / step
            want, wrong = plate.sensitivity[i, col], model_only.sensitivity[i, col]
            assert abs(got - want) < 0.05 * se + 0.03 * abs(want), (key, name)
            if name in ("k", "kp"):
                assert abs(got - wrong) > 0.15 * se + 0.1 * abs(got), (key, name)
    with pytest.raises(ValueError, match="lean_from_torque needs channel 'lean'"):
        input_uncertainty(*args, lean_from_torque=True, **(kw | {"channel": "torque"}))


@pytest.mark.parametrize("channel", ["lean", "torque"])
def test_a_model_moved_to_another_body_is_a_new_model_of_it(channel):
    f = np.linspace(0.01, 20.0, 400)
    const = dict(fs=FS, noise_taus=np.array([100.0, 100.0, 0.25]), lowpass=(10.0, 4, 2),
                 filter_rate=1 / H, n_alias=3, derivative_n=np.inf, channel=channel)  # fmt: skip
    p = TRUTH | {"sd_n1": 0.005, "sd_n2": 4.5, "sd_n3": 0.2, "sd_sensor": 0.05}
    base = SpectrumModel(f, mgh=491.3, inertia=55.2, **const)
    moved = _with_body(base, 500.0, 60.0)
    fresh = SpectrumModel(f, mgh=500.0, inertia=60.0, **const)
    for a, b in zip(moved.spectrum_and_gradient(p, ["k", "sd_n2"]),
                    fresh.spectrum_and_gradient(p, ["k", "sd_n2"]), strict=True):  # fmt: skip
        np.testing.assert_allclose(a, b, rtol=1e-12)
    assert base.spectrum_and_gradient(p, [])[0][0] != fresh.spectrum_and_gradient(p, [])[0][0]


@pytest.mark.parametrize("name", ["inv_omega_n", "tau"])
def test_the_bound_with_a_prior_lies_between_the_input_known_and_free(name):
    free = ["k", "b", "kp", "ki", "kd", "sd_n3", "sd_sensor"]
    known = whittle_crlb(TRUTH, FS, AVERAGE, [300.0] * 5, free=free, **REC)
    freed = whittle_crlb(TRUTH, FS, AVERAGE, [300.0] * 5, free=[*free, name], **REC)
    for sd, want in ((1e-9, known), (1e3, freed)):
        u = input_uncertainty(TRUTH, FS, AVERAGE, [300.0] * 5, free=free,
                              inputs_sd={name: sd}, **REC)  # fmt: skip
        for q in ("k+kp", "b+kd", "ki"):
            assert u.prior.se[q] == pytest.approx(want.se[q], rel=1e-6), (sd, q)
    u = input_uncertainty(TRUTH, FS, AVERAGE, [300.0] * 5, free=free,
                          inputs_sd={name: 0.01 if name == "inv_omega_n" else 0.005},
                          **REC)  # fmt: skip
    for q in ("k+kp", "b+kd", "ki"):
        assert known.se[q] <= u.prior.se[q] * (1 + 1e-9) <= freed.se[q] * (1 + 1e-9)
        # the plug-in estimate, its input left where it was given, does no better
        assert u.prior.se[q] <= u.plugin.se[q] * (1 + 1e-9)
    # an SD of 0 is an input known exactly
    exact = input_uncertainty(TRUTH, FS, AVERAGE, [300.0] * 5, free=free,
                              inputs_sd={name: 0.0}, **REC)  # fmt: skip
    assert exact.inputs == () and exact.plugin.se["k+kp"] == pytest.approx(known.se["k+kp"])


@pytest.mark.bad_input(
    "library",
    "input_uncertainty: an unknown or estimated input, an SD < 0 or NaN, a body SD of 0.5 "
    "or more (2 for 2 %), a covariance of the wrong shape, inputs that are not a mapping",
    "ValueError or TypeError naming inputs_sd['name'] or covariance and what is expected",
)
def test_bad_inputs_are_refused_naming_them():
    args = (TRUTH, FS, AVERAGE, [60.0])
    free = ["k", "kp", "sd_n3"]
    cases = [
        ({"inv_omega_n": 0.01, "wn": 1.0}, "unknown input 'wn'"),
        ({"k": 10.0}, r"inputs_sd\['k'\]: k is estimated"),
        ({"inv_omega_n": -0.01}, r"inputs_sd\['inv_omega_n'\]"),
        ({"tau": float("nan")}, r"inputs_sd\['tau'\]"),
        ({"h": 2.0}, r"inputs_sd\['h'\] = 2 is a relative SD"),
        ({"sd_n1": 0.1}, "unknown input 'sd_n1'"),
    ]
    for inputs, match in cases:
        with pytest.raises(ValueError, match=match):
            input_uncertainty(*args, free=free, inputs_sd=inputs, **REC)
    with pytest.raises(TypeError, match="inputs_sd must be a mapping"):
        input_uncertainty(*args, free=free, inputs_sd=[("m", 0.01)], **REC)
    with pytest.raises(ValueError, match=r"covariance must be a \(3, 3\)"):
        input_uncertainty(*args, free=free, inputs_sd={"m": 0.01}, covariance=np.eye(2), **REC)
