"""The experimental analysis: Eqs. (1)-(2) on noise-free synthetic data, the recording
format's validation, and the statistics against independent recomputation."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from scipy import stats as sps

from quietstance.models.body import Anthropometry, anthropometry
from quietstance.models.pendulum_loop import LoopGains
from quietstance.posturography import Differentiator
from quietstance.recordings import RecordingError, write_recordings
from quietstance.recordings.checks import check_trial
from quietstance.rng import make_rng
from quietstance.screening import screen
from quietstance.stats import group_tests, regressions
from quietstance.studies.masani2014.experiment.analysis import analyse_recordings, analyse_trial
from quietstance.studies.masani2014.experiment.cohort import draw_cohort, record_subject
from quietstance.studies.masani2014.simulation.grid import gains_from_table

GROUP = {
    "n": 2,
    "n_female": 1,
    "age": [30.0, 3.0],
    "height_cm": [170.0, 5.0],
    "weight_kg": [65.0, 5.0],
    "gains": {
        "kp": [100.0, 20.0],
        "ki": [100.0, 20.0],
        "kd": [200.0, 20.0],
        "k": [600.0, 50.0],
        "inv_omega_n": [0.1, 0.005],
    },
    "noise_sd": {"n1": [0.005, 0.2], "n2": [4.5, 0.2], "n3": [0.3, 0.2]},
}
SCREEN = {"phase_margin_deg": 5.0, "gain_margin_db": 2.0, "gain_margin_reading": "upper"}


def _cohort(deviation=0.0):
    body = {
        "laser_height_fraction": 0.59,
        "deviation_sd": {"m": deviation, "h": deviation, "k": deviation},
    }
    return draw_cohort({"young": GROUP, "elderly": GROUP}, body, SCREEN, seed=3, b=5.0, tau=0.08)


def _record(cohort, sensors, duration=12.0, n_trials=1):
    return {
        s["id"]: record_subject(
            s,
            n_trials=n_trials,
            duration=duration,
            transient=3.0,
            fs=1000.0,
            b=5.0,
            tau=0.08,
            noise_taus=[100.0, 100.0, 0.25],
            sensor_sd=sensors,
            seed=1,
        )
        for _, s in cohort.iterrows()
    }


NO_NOISE = {"cop_ap": 0.0, "f_ap": 0.0, "laser_d": 0.0}


def test_the_cohorts_gains_are_a_one_by_one_search_of_each_subjects_draws():
    """draw_cohort screens many candidates at once; the reference here draws each
    subject's candidates one by one from its own generator and screens each alone,
    keeping the first accepted: the same gains, draws and later draws (the noise SDs).
    A wide, mostly rejected group needs several rounds; one group draws its own b."""
    wide = dict(GROUP, n=6, gains=dict(GROUP["gains"], kp=[100.0, 40.0], k=[400.0, 80.0]))
    own_b = dict(GROUP, gains=dict(GROUP["gains"], b=[50.0, 10.0]))
    body = {"laser_height_fraction": 0.59, "deviation_sd": {"m": 0.01, "h": 0.02, "k": 0.05}}
    cohort = draw_cohort({"young": wide, "elderly": own_b}, body, SCREEN, seed=7, b=5.0,
                         tau=0.08)  # fmt: skip
    assert cohort["draws"].max() > 8  # past the first round of candidates
    for _, row in cohort.iterrows():
        group = {"young": wide, "elderly": own_b}[row["group"]]
        rng = make_rng(7, "cohort", row["group"], int(row["id"][1:]) - 1)
        # the person: age, height and weight (one draw each: all within their bounds
        # here), then m, h and the shape
        rng.standard_normal(6)
        for draws in range(1, 1001):  # noqa: B007 - the count is checked after the loop
            cfg = group["gains"]
            gains = {n: max(0.0, rng.normal(*cfg[n])) for n in ("kp", "ki", "kd", "k")}
            inv_wn = float(np.clip(rng.normal(*cfg["inv_omega_n"]), 0.05, 0.3))
            b = max(0.0, rng.normal(*cfg["b"])) if "b" in cfg else 5.0
            one = LoopGains(**{n: [v] for n, v in gains.items()}, b=b, tau=0.08,
                            inv_omega_n=[inv_wn], mgh=[row["true_m"] * 9.81 * row["true_h"]],
                            inertia=[row["true_inertia"]])  # fmt: skip
            if bool(screen(one)["accepted_upper"].iloc[0]):
                break
        assert draws == row["draws"]
        for n, v in gains.items():
            assert row[n] == v
        assert row["inv_omega_n"] == inv_wn
        sd_n1 = group["noise_sd"]["n1"][0] * np.exp(group["noise_sd"]["n1"][1]
                                                    * rng.standard_normal())  # fmt: skip
        assert row["sd_n1"] == sd_n1


def test_eqs_1_and_2_hold_on_noise_free_data_with_exact_anthropometry():
    cohort = _cohort(deviation=0.0)
    trials = _record(cohort, NO_NOISE)
    for _, s in cohort.iterrows():
        exact = Anthropometry(m=s["true_m"], h=s["true_h"], inertia=s["true_inertia"])
        out = analyse_trial(trials[s["id"]][0], s, 1000.0, Differentiator(), 0.5, exact=exact)
        assert out["eq1_f_rms_mm"] == pytest.approx(out["cop_disp_rms_mm"], rel=0.01)
        assert out["eq2_f_rms_mm_s"] == pytest.approx(out["cop_vel_rms_mm_s"], rel=0.01)
        # with the laser's COMaccl: Eq. 1 as well; Eq. 2 within the extra low-pass that
        # D^3(COM) applies to the jerk band (the zero-phase form leaves no phase error)
        assert out["eq1_l_rms_mm"] == pytest.approx(out["cop_disp_rms_mm"], rel=0.01)
        assert out["eq2_l_rms_mm_s"] == pytest.approx(out["cop_vel_rms_mm_s"], rel=0.06)


def test_the_regressions_are_the_papers_anthropometry():
    body = anthropometry(70.0, 1.75)
    assert body.m == pytest.approx(0.971 * 70)
    assert body.h == pytest.approx(0.52 * 1.75)
    assert body.inertia / (body.m * body.h**2) == pytest.approx(1.32, rel=0.01)


def test_cohort_draws_are_screened_and_deviate_from_the_regressions():
    cohort = _cohort(deviation=0.05)
    assert len(cohort) == 4
    assert list(cohort["sex"]) == ["F", "M", "F", "M"]
    # a Kd spread that the screen often rejects (no Kd near 0 is accepted): some subjects
    # need redraws, and every subject's true loop passes the screen it was drawn under
    wide = {**GROUP, "n": 6, "gains": {**GROUP["gains"], "kd": [60.0, 60.0]}}
    body = {"laser_height_fraction": 0.59, "deviation_sd": {"m": 0.05, "h": 0.05, "k": 0.05}}
    screened = draw_cohort({"young": wide}, body, SCREEN, seed=3, b=5.0, tau=0.08)
    assert (screened["draws"] > 1).any()
    true_bodies = screened.rename(columns={"true_m": "m", "true_h": "h", "true_inertia": "inertia"})
    verdict = screen(
        gains_from_table(true_bodies, 5.0, 0.08, np.inf),
        phase_margin_deg=SCREEN["phase_margin_deg"],
        gain_margin_db=SCREEN["gain_margin_db"],
    )
    assert verdict["accepted_upper"].all()
    ratio = cohort["true_h"] / (0.52 * cohort["height"])
    assert not np.allclose(ratio, 1.0)
    # with no individual deviation the true body is the analysis's regression
    exact = _cohort(deviation=0.0)
    for _, s in exact.iterrows():
        est = anthropometry(s["mass"], s["height"])
        assert (s["true_m"], s["true_h"]) == pytest.approx((est.m, est.h), rel=1e-12)
        assert s["true_inertia"] == pytest.approx(est.inertia, rel=1e-12)


def test_a_groups_own_passive_damping_is_drawn_last_screened_and_simulated():
    body = {"laser_height_fraction": 0.59, "deviation_sd": {"m": 0.0, "h": 0.0, "k": 0.0}}
    own = {**GROUP, "gains": {**GROUP["gains"], "b": [55.0, 10.0]}}
    plain = draw_cohort({"young": GROUP, "elderly": GROUP}, body, SCREEN, seed=3, b=5.0, tau=0.08)
    mixed = draw_cohort({"young": GROUP, "elderly": own}, body, SCREEN, seed=3, b=5.0, tau=0.08)
    young = mixed["group"] == "young"
    # drawn last: the group without its own B draws exactly as before, and has none
    pd.testing.assert_frame_equal(
        mixed.loc[young, plain.columns].reset_index(drop=True),
        plain.loc[plain["group"] == "young"].reset_index(drop=True),
    )
    assert mixed.loc[young, "b"].isna().all() and (mixed.loc[~young, "b"] > 20.0).all()
    # the screen judged each loop with its own B
    true_bodies = mixed.rename(columns={"true_m": "m", "true_h": "h", "true_inertia": "inertia"})
    for _, row in true_bodies[~young].iterrows():
        gains = gains_from_table(row.to_frame().T, float(row["b"]), 0.08, np.inf)
        assert screen(gains, phase_margin_deg=5.0, gain_margin_db=2.0)["accepted_upper"].all()
    # the simulation uses the subject's own B: the same as everyone's B set to it
    subject = mixed[~young].iloc[0]
    kwargs = dict(
        n_trials=1,
        duration=4.0,
        transient=1.0,
        fs=200.0,
        tau=0.08,
        noise_taus=[100.0, 100.0, 0.25],
        sensor_sd=NO_NOISE,
        seed=1,
    )
    with_own = record_subject(subject, b=5.0, **kwargs)[0]
    as_everyone = record_subject(subject.drop("b"), b=float(subject["b"]), **kwargs)[0]
    without = record_subject(subject.drop("b"), b=5.0, **kwargs)[0]
    pd.testing.assert_frame_equal(with_own, as_everyone)
    assert not np.allclose(with_own["cop_ap"], without["cop_ap"])


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    path = tmp_path_factory.mktemp("recordings")
    cohort = _cohort(0.02)
    write_recordings(
        path, cohort, _record(cohort, {"cop_ap": 5e-5, "f_ap": 0.02, "laser_d": 1e-5}), fmt="csv"
    )
    return path


def _analyse(path):
    return analyse_recordings(
        path,
        groups=["young", "elderly"],
        fs=1000.0,
        differentiator=Differentiator(),
        discard=0.5,
        min_duration=10.0,
    )


def test_analysis_reads_the_format(folder):
    per_trial, per_subject = _analyse(folder)
    assert len(per_trial) == 4 and len(per_subject) == 4
    assert (per_subject["cop_vel_rms_mm_s"] > 0).all()


def _copy(folder, tmp_path):
    import shutil

    target = tmp_path / "copy"
    shutil.copytree(folder, target)
    return target


@pytest.mark.bad_input(
    "recordings",
    "A trial file that lacks a column, holds NaN or text, is not uniformly sampled, is "
    "sampled at another rate than `masani2014.experiment.protocol.fs`, or is shorter than "
    "`min_duration_s`",
    "`…/Y01_trial1.csv: column 'f_ap' has 1 NaN, infinite or non-numeric value(s), the "
    "first at row 5`, `missing column(s) ['f_ap']`, `column 'time' is sampled at 500 Hz, "
    "not 1000 Hz`, `… shorter than the 10 s the analysis needs` and the like",
)
@pytest.mark.parametrize(
    ("damage", "words"),
    [
        (lambda t: t.drop(columns="f_ap"), "missing column(s) ['f_ap']"),
        (
            lambda t: t.assign(cop_ap=t["cop_ap"].where(t.index != 5, np.nan)),
            "column 'cop_ap' has 1 NaN",
        ),
        (lambda t: t.assign(time=t["time"] * 2), "sampled at 500 Hz, not 1000 Hz"),
        (lambda t: t.iloc[:3000], "shorter than the 10 s"),
        (
            lambda t: t.astype({"f_ap": object}).assign(
                f_ap=lambda x: x["f_ap"].where(x.index != 5, "abc")
            ),
            "column 'f_ap' has 1 NaN, infinite or non-numeric value(s), the first at row 5",
        ),
        (lambda t: t.drop(index=range(100, 110)), "not sampled uniformly at 1000 Hz"),
    ],
    ids=["missing-column", "nan", "wrong-rate", "too-short", "text", "uneven-time"],
)
def test_bad_trials_are_refused_naming_the_file_and_column(folder, tmp_path, damage, words):
    target = _copy(folder, tmp_path)
    path = target / "Y01_trial1.csv"
    damage(pd.read_csv(path)).to_csv(path, index=False)
    with pytest.raises(RecordingError, match="Y01_trial1.csv") as err:
        _analyse(target)
    assert words in str(err.value)


@pytest.mark.bad_input(
    "recordings",
    "A subject in `subjects.csv` with no trial file, or a group the config does not have (`teen`)",
    "`…: no trial files (<id>_trial<k>.csv or .parquet) for subject(s) ['E02']`; "
    "`…/subjects.csv: column 'group' has unknown group(s) ['teen']; expected one of "
    "['young', 'elderly']`",
)
def test_subject_without_trials_and_unknown_group_are_refused(folder, tmp_path):
    target = _copy(folder, tmp_path)
    (target / "E02_trial1.csv").unlink()
    with pytest.raises(RecordingError, match=r"subject\(s\) \['E02'\]"):
        _analyse(target)
    target = _copy(folder, tmp_path / "b")
    subjects = pd.read_csv(target / "subjects.csv")
    subjects.loc[0, "group"] = "teen"
    subjects.to_csv(target / "subjects.csv", index=False)
    with pytest.raises(RecordingError, match="unknown group"):
        _analyse(target)


def test_group_tests_and_regressions_match_independent_formulas():
    rng = np.random.default_rng(0)
    table = pd.DataFrame(
        {"g": ["a"] * 20 + ["b"] * 15, "x": np.r_[rng.normal(1, 1, 20), rng.normal(2, 2, 15)]}
    )
    table["y"] = 0.8 * table["x"] + rng.normal(0, 0.3, len(table))
    out = group_tests(table, ["x"], "g", ("a", "b")).iloc[0]
    a, b = table.loc[table.g == "a", "x"], table.loc[table.g == "b", "x"]
    sp = np.sqrt(((len(a) - 1) * a.var() + (len(b) - 1) * b.var()) / (len(a) + len(b) - 2))
    t = (a.mean() - b.mean()) / (sp * np.sqrt(1 / len(a) + 1 / len(b)))
    assert out["t_student"] == pytest.approx(t, rel=1e-10)
    assert out["p_student"] == pytest.approx(2 * sps.t.sf(abs(t), len(a) + len(b) - 2), rel=1e-8)
    reg = regressions(table, [("xy", "x", "y")]).iloc[0]
    lin = sps.linregress(table["x"], table["y"])
    assert reg["slope"] == pytest.approx(lin.slope, rel=1e-10)
    assert reg["intercept"] == pytest.approx(lin.intercept, rel=1e-10)
    half = sps.t.ppf(0.975, len(table) - 2) * lin.stderr
    assert reg["slope_ci_low"] == pytest.approx(lin.slope - half, rel=1e-8)
    assert reg["r"] == pytest.approx(lin.rvalue, rel=1e-10)


def test_parquet_and_csv_recordings_give_the_same_analysis(tmp_path):
    cohort = _cohort(0.02)
    trials = _record(cohort, {"cop_ap": 5e-5, "f_ap": 0.02, "laser_d": 1e-5})
    write_recordings(tmp_path / "csv", cohort, trials, fmt="csv")
    write_recordings(tmp_path / "pq", cohort, trials, fmt="parquet")
    a, b = _analyse(tmp_path / "csv")[1], _analyse(tmp_path / "pq")[1]
    pd.testing.assert_frame_equal(a, b, rtol=1e-12)


def test_sensor_noise_keeps_its_stream_order_when_channels_are_noise_free():
    """The channels draw cop_ap, f_ap, laser_d in that order from one stream per trial;
    a noise-free channel adds nothing and a noise-free recording draws nothing, yet each
    noisy channel's noise is the same draw as with every channel noisy."""
    from quietstance.rng import make_rng

    subject = _cohort().iloc[0]
    kwargs = dict(
        n_trials=1,
        duration=3.0,
        transient=1.0,
        fs=200.0,
        b=5.0,
        tau=0.08,
        noise_taus=[100.0, 100.0, 0.25],
        seed=4,
    )
    clean = record_subject(subject, sensor_sd=NO_NOISE, **kwargs)[0]
    all_noisy = record_subject(
        subject, sensor_sd={"cop_ap": 5e-5, "f_ap": 0.02, "laser_d": 1e-5}, **kwargs
    )[0]
    laser_only = record_subject(
        subject, sensor_sd={"cop_ap": 0.0, "f_ap": 0.0, "laser_d": 1e-5}, **kwargs
    )[0]
    z = make_rng(4, "sensors", str(subject["id"]), 0).standard_normal((3, len(clean)))
    for i, (channel, sd) in enumerate((("cop_ap", 5e-5), ("f_ap", 0.02), ("laser_d", 1e-5))):
        np.testing.assert_array_equal(all_noisy[channel], clean[channel] + sd * z[i])
    np.testing.assert_array_equal(laser_only["laser_d"], all_noisy["laser_d"])
    pd.testing.assert_frame_equal(laser_only[["cop_ap", "f_ap"]], clean[["cop_ap", "f_ap"]])
    gap = record_subject(  # a noise-free channel between two noisy ones
        subject, sensor_sd={"cop_ap": 5e-5, "f_ap": 0.0, "laser_d": 1e-5}, **kwargs
    )[0]
    np.testing.assert_array_equal(gap["cop_ap"], all_noisy["cop_ap"])
    np.testing.assert_array_equal(gap["f_ap"], clean["f_ap"])
    np.testing.assert_array_equal(gap["laser_d"], all_noisy["laser_d"])


@pytest.mark.parametrize(
    ("sensors", "message"),
    [
        ({"cop_ap": float("nan"), "f_ap": 0.0, "laser_d": 0.0}, "cop_ap.*finite"),
        ({"cop_ap": 0.0, "f_ap": 0.0, "laser_d": -1e-5}, "laser_d.*>= 0"),
        ({"cop_ap": 0.0, "laser_d": 0.0}, "f_ap.*missing"),
    ],
)
def test_a_bad_sensor_noise_sd_is_refused_naming_the_channel(sensors, message):
    with pytest.raises(ValueError, match=message):
        _record(_cohort().iloc[:1], sensors, duration=1.0)


# ------------------------------ class 1: every channel of every format is checked


def _full_trial(mass: float = 70.0) -> pd.DataFrame:
    t = np.arange(2000) / 100.0
    return pd.DataFrame(
        {
            "time": t,
            "cop_ap": 0.01 * np.sin(t),
            "f_ap": 2 * np.cos(t),
            "laser_d": 0.01 * np.sin(t - 0.1),
            "f_z": mass * 9.81 + 5 * np.sin(3 * t),
            "cop_ml": 0.005 * np.sin(1.3 * t),
            "f_ml": np.cos(1.3 * t),
        }
    )


CLASS1_CHANNELS = {
    "cop_ml-1000x": (lambda t: t.assign(cop_ml=1000 * t["cop_ml"]), "'cop_ml' spans"),
    "f_ml-too-large": (lambda t: t.assign(f_ml=100 * t["f_ml"]), "'f_ml' reaches"),
    "forces-in-kgf": (lambda t: t.assign(f_z=t["f_z"] / 9.81), "forces in kgf rather than N"),
    "mass-in-lb": (lambda t: t, "lb rather than kg"),
    **{
        f"dead-{col}": (lambda t, col=col: t.assign(**{col: 1.0}), f"'{col}'")
        for col in ["cop_ap", "f_ap", "laser_d", "f_z", "cop_ml", "f_ml"]
    },
}


@pytest.mark.bad_input(
    "recordings",
    "The optional channels too (`f_z`, `cop_ml`, `f_ml`): `cop_ml` 1000× too large, "
    "`f_ml` beyond 0.1 of the body weight, forces in kgf, a mass in lb, any of the six "
    "channels dead",
    "`s1_trial1.csv: column 'cop_ml' spans 9.99998 m …: positions in mm rather than m?`; "
    "the mean `f_z` is checked against the weight m g (`forces in kgf rather than N?`, "
    "`the mass in lb rather than kg?`)",
)
@pytest.mark.parametrize("case", CLASS1_CHANNELS, ids=list(CLASS1_CHANNELS))
def test_class1_every_channel_of_the_own_format_is_checked(case):
    change, words = CLASS1_CHANNELS[case]
    mass = 70.0 * 2.20462 if case == "mass-in-lb" else 70.0
    check_trial(_full_trial(), "s1_trial1.csv", None, 10.0, mass=70.0)  # the good trial passes
    with pytest.raises(RecordingError) as err:
        check_trial(change(_full_trial()), "s1_trial1.csv", None, 10.0, mass=mass)
    message = str(err.value)
    assert message.startswith("s1_trial1.csv: column") and words in message, message
