"""The identification study's maximum-likelihood fits and their summaries.

The fit of a whole loop is checked on data from an independent simulator (the
continuous-time RK4 body of :mod:`continuous_body`, no project code); what each fit
holds, on a spy of the Whittle tool; the summaries against numbers worked by hand and
statsmodels' binomial interval.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from continuous_body import AVERAGE, MASANI, simulate_lab
from statsmodels.stats.proportion import proportion_confint

import quietstance.studies.identification.ml as ml
from quietstance.identification.whittle_bound import SingularInformationError, whittle_crlb
from quietstance.models.body import anthropometry
from quietstance.rng import make_rng
from quietstance.studies.identification.ml import fit_ml, ml_truth
from quietstance.studies.identification.ml_tables import ml_summary, ml_targets
from quietstance.studies.identification.synthetic import (
    identify_subject,
    recorded_leans,
    simulate_subject,
)

FS = 100.0
LOOP = {"b": 5.0, "tau": 0.08, "g": 9.81, "derivative_n": float("inf")}
# Masani's average loop and pendulum as a cohort row (the continuous body's truth)
SUBJECT = {
    "id": "T01", "group": "young", "mass": 62.0, "height": 1.7,
    "true_m": AVERAGE["m"], "true_h": AVERAGE["h"], "true_inertia": AVERAGE["inertia"],
    **{g: v for g, v in MASANI.items() if g != "b"}, "inv_omega_n": 0.1,
    "laser_height": 1.0, "sd_n1": 0.005, "sd_n2": 4.5, "sd_n3": 0.2,
}  # fmt: skip
LAB = {"design": "lab", "dt": 5e-4, "lowpass": {"cutoff_hz": 10.0, "order": 4, "zero_phase": True}}
OPTIONS = dict(
    fs=FS, loop=LOOP, noise_taus=[100.0, 100.0, 0.25], white_sd_n3=15.0,
    population_inv_omega_n=0.11, n_starts=1, max_relative_se=0.3, bin_width=0.02,
    taper=0.2, seed=3, recording=LAB,
)  # fmt: skip


def _fit(name, n_trials, duration, hold, body):
    return {"name": name, "n_trials": n_trials, "duration": duration, "hold": hold, "body": body}


@pytest.fixture(scope="module")
def continuous_lean():
    """Three 100-s trials of Masani's loop in continuous time under the white design's
    torque noise (15 N m per 10-ms sample), through the HBEDB's filter at 100 Hz, with
    a 10-urad white sensor noise."""
    rng = np.random.default_rng(7)
    out = []
    for seed in range(3):
        theta, _ = simulate_lab(100.0, fs=FS, h=5e-4, disturbance_psd=15.0**2 / FS, seed=seed)
        out.append(theta + 1e-5 * rng.standard_normal(theta.size))
    return out


def test_the_fit_of_a_continuous_body_finds_its_stiffness_within_the_bound(continuous_lean):
    fits = [_fit("3x100_truth", 3, 100.0, "truth", "truth"), _fit("1x60", 1, 60.0, "free", "truth")]
    t = fit_ml(SUBJECT, "white", continuous_lean, fits=fits, laser_sd=1e-5, **OPTIONS)
    first = t[t["fit"] == "3x100_truth"].set_index("quantity")
    # the white design: n1, n2 known absent, tau and 1/wn held; the sums are reported
    assert sorted(first.index) == sorted(
        ["k", "b", "kp", "ki", "kd", "sd_n3", "sd_sensor", "k_plus_kp", "b_plus_kd"]
    )
    k = first.loc["k_plus_kp"]
    assert k["true"] == 700.0 and k["status"] == "identified"
    assert abs(k["estimate"] - 700.0) < 4 * k["crlb_se"]
    assert k["crlb_se"] / 700.0 < 0.05
    # the fit's own SE is the bound's at its estimate, with the taper's inflation
    assert 1.0 < k["se"] / k["crlb_se"] < 1.25
    assert k["ci_low"] < k["estimate"] < k["ci_high"]
    assert first.loc["sd_n3", "true"] == 15.0
    assert first.loc["sd_sensor", "true"] == pytest.approx(1e-5)
    assert abs(np.log(first.loc["sd_n3", "estimate"] / 15.0)) < 0.1
    # the bound is whittle_crlb's at the truth, the true body, the same free set
    truth = ml_truth(SUBJECT, "white", loop=LOOP, white_sd_n3=15.0, sensor_sd=1e-5)
    bound = whittle_crlb(
        {p: truth[p] for p in ml.PARAMETERS}, FS, AVERAGE, [100.0], 3,
        free=["k", "b", "kp", "ki", "kd", "sd_n3", "sd_sensor"], noise_taus=[0, 0, 0],
        lowpass=LAB["lowpass"], filter_rate=2000.0,
    )  # fmt: skip
    assert k["crlb_se"] == pytest.approx(bound.se["k+kp"], rel=1e-9)
    free = t[t["fit"] == "1x60"]
    assert {"tau", "inv_omega_n"} <= set(free["quantity"])
    assert set(free["n_starts"]) == {1} and set(free["best_start"]) == {0}


def test_uncertain_inputs_widen_only_the_fits_given_them(continuous_lean):
    # a population 1/wn known to 0.01 s and a body to 1 %, 2 % and 5 %: the population
    # and anthropometric fit's SEs include them, its bound is the design's with them so
    # known; a fit given the truth is untouched
    fits = [_fit("3x100_truth", 3, 100.0, "truth", "truth"),
            _fit("3x100_pop", 3, 100.0, "population", "anthropometric")]  # fmt: skip
    sd = {"inv_omega_n": 0.01, "m": 0.01, "h": 0.02, "shape": 0.05}
    exact = fit_ml(SUBJECT, "white", continuous_lean, fits=fits, laser_sd=1e-5, **OPTIONS)
    wide = fit_ml(SUBJECT, "white", continuous_lean, fits=fits, laser_sd=1e-5,
                  input_sd=sd, **OPTIONS)  # fmt: skip
    pd.testing.assert_frame_equal(exact[exact["fit"] == "3x100_truth"],
                                  wide[wide["fit"] == "3x100_truth"])  # fmt: skip
    assert (exact["se"] == exact["se_data"]).all()
    e, w = (t[t["fit"] == "3x100_pop"].set_index("quantity") for t in (exact, wide))
    pd.testing.assert_series_equal(e["estimate"], w["estimate"])  # the estimates stay
    pd.testing.assert_series_equal(e["se"], w["se_data"], check_names=False)
    # the body's error moves K + Kp by about 3 % (m g h's 2.2 % and I's 6.5 %), more
    # than its own SE from 3 x 100 s (2.7 %); the torque noise's level (0.8 %) by 6.5 %
    for q, factor in (("k_plus_kp", 1.3), ("sd_n3", 3.0)):
        assert w.loc[q, "se"] > factor * w.loc[q, "se_data"]
        assert w.loc[q, "crlb_se"] > factor * e.loc[q, "crlb_se"]
        assert w.loc[q, "ci_low"] < e.loc[q, "ci_low"] < e.loc[q, "ci_high"] < w.loc[q, "ci_high"]
    with pytest.raises(TypeError, match="input_sd must be a mapping"):
        fit_ml(SUBJECT, "white", continuous_lean, fits=fits, laser_sd=1e-5, input_sd=0.01,
               **OPTIONS)  # fmt: skip


def test_each_fit_holds_what_its_design_hold_and_body_say(monkeypatch, continuous_lean):
    calls = []
    real = ml.fit_whittle

    def spy(thetas, fs, body, **kwargs):
        calls.append({"n": [len(x) for x in thetas], "body": body, **kwargs})
        return real(thetas, fs, body, **kwargs)

    monkeypatch.setattr(ml, "fit_whittle", spy)
    lean = continuous_lean[:2]
    fits = [
        _fit("truth", 2, 20.0, "truth", "truth"),
        _fit("population", 1, 10.0, "population", "anthropometric"),
        _fit("free", 1, 10.0, "free", "truth"),
    ]
    fit_ml(SUBJECT, "white", lean, fits=fits, laser_sd=1e-5, **OPTIONS)
    fit_ml(SUBJECT, "cohort", lean, fits=fits[:1], laser_sd=0.0, **OPTIONS)
    fit_ml(SUBJECT, "white", lean, fits=fits[:1], laser_sd=1e-5,
           **OPTIONS | {"recording": {"design": "sampled"}})  # fmt: skip
    white_truth, white_pop, white_free, cohort, sampled = calls
    assert white_truth["n"] == [2000, 2000] and white_pop["n"] == [1000]
    assert len(lean[0]) == 10_000  # the first samples of the first trials
    assert white_truth["fixed"] == {"sd_n1": 0.0, "sd_n2": 0.0, "tau": 0.08, "inv_omega_n": 0.1}
    assert white_pop["fixed"] == {"sd_n1": 0.0, "sd_n2": 0.0, "tau": 0.08, "inv_omega_n": 0.11}
    assert white_free["fixed"] == {"sd_n1": 0.0, "sd_n2": 0.0}
    assert white_truth["noise_taus"] == [0.0, 0.0, 0.0]
    assert white_truth["body"] == {k: SUBJECT[f"true_{k}"] for k in ("m", "h", "inertia")}
    assert white_pop["body"] == anthropometry(62.0, 1.7)
    # the cohort design: its time constants, every amplitude free; a noise-free laser
    assert cohort["noise_taus"] == [100.0, 100.0, 0.25]
    assert cohort["fixed"] == {"sd_sensor": 0.0, "tau": 0.08, "inv_omega_n": 0.1}
    # the lab's filter at the simulation step; none for the sampled recording
    assert white_truth["lowpass"] == LAB["lowpass"] and white_truth["filter_rate"] == 2000.0
    assert sampled["lowpass"] is None and sampled["filter_rate"] is None
    # each (subject, design, fit) its own seed of the random starts
    assert len({c["seed"] for c in calls[:3]}) == 3


def test_a_singular_information_gives_rows_that_say_so(monkeypatch):
    def singular(*args, **kwargs):
        raise SingularInformationError(
            "the free parameters ['k', 'kp'] cannot be told apart (singular)", ["k", "kp"]
        )

    monkeypatch.setattr(ml, "fit_whittle", singular)
    lean = [np.cumsum(np.random.default_rng(0).normal(0.0, 1e-4, 1000))]
    t = fit_ml(SUBJECT, "white", lean, fits=[_fit("f", 1, 10.0, "truth", "truth")],
               laser_sd=1e-5, **OPTIONS)  # fmt: skip
    assert set(t["status"]) == {"not identifiable"}
    assert t["estimate"].isna().all() and t["note"].str.contains("cannot be told apart").all()
    assert "k_plus_kp" in set(t["quantity"])


def test_any_other_value_error_of_the_fit_is_not_taken_for_a_verdict(monkeypatch):
    """Only the structured exception is the data's verdict; a bad argument still raises."""

    def bad(*args, **kwargs):
        raise ValueError("the free parameters cannot be told apart: a message, not the type")

    monkeypatch.setattr(ml, "fit_whittle", bad)
    lean = [np.cumsum(np.random.default_rng(0).normal(0.0, 1e-4, 1000))]
    with pytest.raises(ValueError, match="a message, not the type"):
        fit_ml(SUBJECT, "white", lean, fits=[_fit("f", 1, 10.0, "truth", "truth")],
               laser_sd=1e-5, **OPTIONS)  # fmt: skip


@pytest.mark.bad_input(
    "library",
    "An ML fit (`fit_ml`, the identification study) taking more trials or samples than the "
    "subject's recordings hold, or an unknown `hold` or `body`",
    "`fits[0] takes 3 trials of 1000 samples; thetas holds [1000, 1000]`, "
    "`fits[0]['hold'] must be one of ('truth', 'population', 'free')`",
)
def test_a_fit_beyond_the_recordings_or_of_an_unknown_hold_is_refused():
    lean = [np.zeros(1000) + np.arange(1000) * 1e-6] * 2
    with pytest.raises(ValueError, match=r"fits\[0\] takes 3 trials of 1000 samples"):
        fit_ml(SUBJECT, "white", lean, fits=[_fit("f", 3, 10.0, "truth", "truth")],
               laser_sd=0.0, **OPTIONS)  # fmt: skip
    with pytest.raises(ValueError, match=r"fits\[0\] takes 1 trials of 2000"):
        fit_ml(SUBJECT, "white", lean, fits=[_fit("f", 1, 20.0, "truth", "truth")],
               laser_sd=0.0, **OPTIONS)  # fmt: skip
    with pytest.raises(ValueError, match=r"fits\[0\]\['hold'\] must be one of"):
        fit_ml(SUBJECT, "white", lean, fits=[_fit("f", 1, 10.0, "known", "truth")],
               laser_sd=0.0, **OPTIONS)  # fmt: skip
    with pytest.raises(ValueError, match=r"fits\[0\]\['body'\] must be one of"):
        fit_ml(SUBJECT, "white", lean, fits=[_fit("f", 1, 10.0, "truth", True)],
               laser_sd=0.0, **OPTIONS)  # fmt: skip


def test_the_truth_of_each_design():
    white = ml_truth(SUBJECT, "white", loop=LOOP, white_sd_n3=15.0, sensor_sd=2e-5)
    cohort = ml_truth(SUBJECT, "cohort", loop=LOOP, white_sd_n3=15.0, sensor_sd=2e-5)
    assert (white["sd_n1"], white["sd_n2"], white["sd_n3"]) == (0.0, 0.0, 15.0)
    assert (cohort["sd_n1"], cohort["sd_n2"], cohort["sd_n3"]) == (0.005, 4.5, 0.2)
    assert white["b"] == 5.0 and white["b_plus_kd"] == 205.0 and white["tau"] == 0.08
    assert ml_truth(SUBJECT | {"b": 55.0}, "white", loop=LOOP, white_sd_n3=15.0,
                    sensor_sd=0.0)["b"] == 55.0  # fmt: skip


def test_the_recorded_lean_is_the_regressions_own_at_that_laser_noise():
    common = dict(n_trials=2, duration=12.0, transient=2.0, fs=FS, loop=LOOP,
                  noise_taus=[100.0, 100.0, 0.25], white_sd_n3=15.0, seed=4)  # fmt: skip
    trials = simulate_subject(SUBJECT, "cohort", **common)
    lean = recorded_leans(SUBJECT | {"laser_height": 0.9}, trials, design="cohort",
                          laser_sd=2e-5, seed=4)  # fmt: skip
    # the laser's unit noise of the identification's grid (its first draws)
    rng = make_rng(4, "identification_sensors", "T01", "cohort")
    for t, x in zip(trials, lean, strict=True):
        z = rng.standard_normal(len(t))
        np.testing.assert_allclose(x, (t["laser_d"].to_numpy() + 2e-5 * z) / 0.9, rtol=1e-12)
    # and the identification given these trials is the one that simulates them itself
    kwargs = dict(designs=["cohort"], durations=[6.0, 12.0], laser_sds=[0.0, 2e-5],
                  cop_sds=[0.0], default_sensors={"laser_d": 2e-5, "cop_ap": 0.0},
                  n_trials=2, transient=2.0, fs=FS, loop=LOOP,
                  noise_taus=[100.0, 100.0, 0.25], white_sd_n3=15.0, inv_omega_n_grid=[0.1],
                  model1={"m": 4, "first_lag": 2},
                  model2={"discard_s": 1.0, "torque_lags": [1, 2, 3]}, seed=4)  # fmt: skip
    pd.testing.assert_frame_equal(
        identify_subject(SUBJECT, recorded={"cohort": trials}, **kwargs),
        identify_subject(SUBJECT, **kwargs),
    )
    with pytest.raises(ValueError, match="recorded has no trials of the design 'cohort'"):
        identify_subject(SUBJECT, recorded={"white": trials}, **kwargs)


def _ml_rows(errors, se, *, quantity="k_plus_kp", true=700.0, rel=None, design="cohort"):
    e = np.asarray(errors, float)
    return pd.DataFrame({
        "id": [f"S{i}" for i in range(e.size)], "design": design, "fit": "5x300_population",
        "n_trials": 5, "duration_s": 300.0, "hold": "population", "body": "anthropometric",
        "quantity": quantity, "estimate": true + e, "true": true,
        "error_pct": 100 * e / true, "ci_low": true + e - 1.96 * se,
        "ci_high": true + e + 1.96 * se, "crlb_se": se,
        "crlb_relative_se": se / true if rel is None else rel, "status": "identified",
        "converged": True, "at_bound": False,
    })  # fmt: skip


def test_the_summary_against_numbers_worked_by_hand():
    errors = [-30.0, -10.0, 0.0, 10.0, 30.0, 5.0, -5.0, 15.0, -15.0, 100.0]
    ml_rows = pd.concat([
        _ml_rows(errors, 10.0),
        _ml_rows([500.0, -400.0, 300.0], 200.0, quantity="b_plus_kd", true=205.0),
    ])  # fmt: skip
    reg = pd.DataFrame({
        "cohort": ["default"] * 4 + ["variant"], "design": "cohort",
        "duration_s": [300.0, 300.0, 60.0, 300.0, 300.0], "laser_sd_m": 1e-5,
        "cop_sd_m": [5e-5, 5e-5, 5e-5, 0.0, 5e-5], "model": 2,
        "estimator": ["OLS", "CR", "OLS", "OLS", "OLS"], "quantity": "k_plus_kp",
        "error_pct": [-30.0, 28.0, 99.0, 1.0, 2.0],
    })  # fmt: skip
    s = ml_summary(ml_rows, reg, default_sensors={"laser_d": 1e-5, "cop_ap": 5e-5},
                   max_relative_se=0.3).set_index("quantity")  # fmt: skip
    k = s.loc["k_plus_kp"]
    assert k["ml_median_abs_error_pct"] == pytest.approx(100 * 12.5 / 700)
    # only the default cohort's cell at the default sensors and the fit's duration
    assert k["ols_median_abs_error_pct"] == 30.0 and k["iv_median_abs_error_pct"] == 28.0
    assert k["spread_to_crlb"] == pytest.approx(np.std(errors, ddof=1) / 10.0)
    assert k["rmse_to_crlb"] == pytest.approx(np.sqrt(np.mean(np.square(errors))) / 10.0)
    hits = sum(abs(e) <= 19.6 for e in errors)  # 7 of 10 intervals hold the truth
    assert k["coverage"] == hits / 10
    low, high = proportion_confint(hits, 10, alpha=0.05, method="beta")
    assert (k["coverage_low"], k["coverage_high"]) == pytest.approx((low, high))
    assert bool(k["identifiable"]) and k["verdict"].startswith("identifiable")
    b = s.loc["b_plus_kd"]  # bound 98 % of the value: not identifiable, and said so
    assert not b["identifiable"] and "not identifiable (bound 97.6 % > 30 %)" in b["verdict"]
    assert np.isnan(b["ols_median_abs_error_pct"])
    assert list(s.index) == ["k_plus_kp", "b_plus_kd"]


def test_the_targets_pass_and_fail_from_the_summary_alone():
    summary = pd.DataFrame({
        "design": ["cohort", "cohort", "white", "cohort"],
        "fit": ["5x300_population", "5x300_population", "5x300_truth", "5x300_truth"],
        "hold": ["population", "population", "truth", "truth"],
        "quantity": ["k_plus_kp", "b_plus_kd", "k_plus_kp", "k_plus_kp"],
        "ml_median_abs_error_pct": [6.0, 80.0, 1.0, 2.0], "spread_to_crlb": [1.2, 9.0, 1.6, 1.0],
        "coverage": [0.92, 0.4, 0.99, 0.95], "identifiable": [True, False, True, True],
    })  # fmt: skip
    t = ml_targets(summary, max_k_plus_kp_error_pct=5.0, max_spread_to_crlb=1.5,
                   coverage=[0.9, 0.98])  # fmt: skip
    # K + Kp only under the cohort's noise with the population's tau and 1/wn
    k = t[t["target"] == "k_plus_kp_error"]
    assert k[["fit", "value", "passed"]].values.tolist() == [["5x300_population", 6.0, False]]
    spread = t[t["target"] == "spread_to_crlb"].set_index("fit")["passed"]
    coverage = t[t["target"] == "coverage"].set_index("fit")["passed"]
    # the not-identifiable B + Kd is not judged
    assert len(spread) == 3 and "b_plus_kd" not in set(t["quantity"])
    assert spread.tolist() == [True, False, True]
    assert coverage.tolist() == [True, False, True]
    with pytest.raises(ValueError, match="coverage must be"):
        ml_targets(summary, max_k_plus_kp_error_pct=5.0, max_spread_to_crlb=1.5,
                   coverage=[0.98, 0.9])  # fmt: skip
