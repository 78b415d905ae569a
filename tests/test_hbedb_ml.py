"""The HBEDB's ML study and its tools: the ICC against Shrout & Fleiss's worked example and
a Monte Carlo of its intervals; the study's fits against a continuous body written as
HBEDB files (RK4 with an exact delay, :mod:`continuous_body`, no project code)."""

from __future__ import annotations

import gzip
import shutil
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from continuous_body import MASANI, simulate_lab
from scipy.signal import butter, sosfiltfilt
from scipy.stats import norm
from snakemake_runs import REPO

from quietstance.models.body import anthropometry
from quietstance.recordings.hbedb import open_hbedb
from quietstance.stats_icc import ICC_KINDS, icc
from quietstance.studies.identification.realdata_ml import (
    NORMALISED,
    fit_hbedb_ml,
    hbedb_ml_units,
)
from quietstance.studies.identification.realdata_ml_plots import plot_realdata_ml
from quietstance.studies.identification.realdata_ml_rows import SOURCES
from quietstance.studies.identification.realdata_ml_tables import (
    identifiability_note,
    identifiability_summary,
    retest_agreement,
    vision_differences,
    vision_paired_tests,
)

SAMPLE = REPO / "data" / "hbedb_sample"

# Shrout & Fleiss (1979), Table 2: 6 targets rated by 4 judges
SF_SCORES = [[9, 2, 5, 8], [6, 1, 3, 2], [8, 4, 6, 8], [7, 1, 2, 6], [10, 5, 6, 9], [6, 2, 4, 7]]
# their Table 3 (mean squares) and Table 4 (the six ICCs), to their two decimals
SF_MEAN_SQUARES = {"BMS": 11.24, "WMS": 6.26, "JMS": 32.49, "EMS": 1.02}
SF_ICC = {"ICC(1,1)": 0.17, "ICC(2,1)": 0.29, "ICC(3,1)": 0.71,
          "ICC(1,k)": 0.44, "ICC(2,k)": 0.62, "ICC(3,k)": 0.91}  # fmt: skip


def _long(scores) -> pd.DataFrame:
    return pd.DataFrame(
        [(i, j, s) for i, row in enumerate(scores) for j, s in enumerate(row)],
        columns=["target", "judge", "score"],
    )


# ------------------------------------------------------------------------ the ICC


@pytest.mark.parametrize("kind", list(SF_ICC))
def test_icc_reproduces_shrout_and_fleiss_worked_example(kind):
    r = icc(_long(SF_SCORES), "target", "judge", "score", kind=kind)
    assert round(r.icc, 2) == SF_ICC[kind]
    assert {k: round(v, 2) for k, v in r.mean_squares.items()} == SF_MEAN_SQUARES
    assert r.ci_low < r.icc < r.ci_high
    assert (r.n_targets, r.n_raters) == (6, 4)
    same = icc(_long(SF_SCORES), "target", "judge", "score", kind=ICC_KINDS[kind])
    assert same.icc == r.icc and same.mcgraw_wong == ICC_KINDS[kind]  # McGraw & Wong's name


def test_the_average_forms_are_the_single_forms_stepped_up():
    """Spearman-Brown: ICC(.,k) = k r / (1 + (k - 1) r), bounds too (S&F Eq. 18)."""
    t = _long(SF_SCORES)
    for form in "123":
        one = icc(t, "target", "judge", "score", kind=f"ICC({form},1)")
        avg = icc(t, "target", "judge", "score", kind=f"ICC({form},k)")
        for a, b in ((one.icc, avg.icc), (one.ci_low, avg.ci_low), (one.ci_high, avg.ci_high)):
            assert b == pytest.approx(4 * a / (1 + 3 * a), rel=1e-12)


@pytest.mark.parametrize(("kind", "rater_sd"), [("ICC(1,1)", 0.0), ("ICC(2,1)", 0.7),
                                                ("ICC(3,1)", 0.7)])  # fmt: skip
def test_the_icc_intervals_cover_the_true_icc_at_their_level(kind, rater_sd):
    """Monte Carlo of the normal models: 1000 studies of 8 subjects x 3 trials.

    One-way (no rater effect): ICC(1,1) = s_t^2 / (s_t^2 + s_e^2), an exact interval.
    Two-way random: ICC(2,1) = s_t^2 / (s_t^2 + s_r^2 + s_e^2), Satterthwaite's
    approximate interval. Mixed (consistency): ICC(3,1) = s_t^2 / (s_t^2 + s_e^2), exact.
    """
    rng = np.random.default_rng(11)
    n, k, st, se = 8, 3, 1.0, 0.8
    truth = st**2 / (st**2 + (rater_sd**2 if kind == "ICC(2,1)" else 0.0) + se**2)
    raters = rng.normal(0.0, rater_sd, k)  # fixed for the mixed model's consistency
    hits = 0
    for _ in range(1000):
        if kind == "ICC(2,1)":
            raters = rng.normal(0.0, rater_sd, k)
        x = rng.normal(0.0, st, (n, 1)) + raters[None, :] + rng.normal(0.0, se, (n, k))
        r = icc(_long(x), "target", "judge", "score", kind=kind)
        hits += r.ci_low <= truth <= r.ci_high
    assert 0.93 <= hits / 1000 <= 0.97, hits


@pytest.mark.bad_input(
    "library",
    "A table given to `quietstance.stats_icc.icc` with a target lacking a trial, a "
    "repeated (target, trial), NaN, one target, or an unknown `kind`",
    "`table is not complete: target 5 lacks 1 of the 4 judge values`, `table has two "
    "values for …`, `table['score'] must hold finite numbers`, `needs at least 2 "
    "targets`, `kind must be one of ['ICC(1,1)', …]`",
)
def test_icc_refuses_incomplete_repeated_or_bad_tables_naming_them():
    t = _long(SF_SCORES)
    with pytest.raises(ValueError, match=r"not complete: target 5 lacks 1 of the 4 judge"):
        icc(t.iloc[:-1], "target", "judge", "score")
    with pytest.raises(ValueError, match=r"two values for target 0, judge 0"):
        icc(pd.concat([t, t.iloc[:1]]), "target", "judge", "score")
    with pytest.raises(ValueError, match=r"table\['score'\] must hold finite numbers"):
        icc(t.assign(score=t["score"].where(t.index != 3)), "target", "judge", "score")
    with pytest.raises(ValueError, match="at least 2 targets"):
        icc(t[t["target"] == 0], "target", "judge", "score")
    with pytest.raises(ValueError, match=r"kind must be one of \['ICC\(1,1\)'"):
        icc(t, "target", "judge", "score", kind="ICC(4,1)")
    with pytest.raises(ValueError, match="must have the column"):
        icc(t, "target", "rater", "score")
    with pytest.raises(ValueError, match="alpha must be"):
        icc(t, "target", "judge", "score", alpha=1.0)


# ------------------------------------------------ the study on the shipped sample


def test_every_subject_and_condition_of_the_sample_is_a_unit_of_three_trials():
    db = open_hbedb(SAMPLE, vision=["Open", "Closed"], surface=["Firm", "Foam"])
    units = hbedb_ml_units(db)
    assert len(units) == 20 and units["trials"].map(len).eq(3).all()
    assert units[["subject", "vision", "surface"]].iloc[:4].values.tolist() == [
        ["1", "Open", "Firm"], ["1", "Open", "Foam"], ["1", "Closed", "Firm"],
        ["1", "Closed", "Foam"]]  # fmt: skip
    assert set(hbedb_ml_units(db, ["2", "4"])["subject"]) == {"2", "4"}
    with pytest.raises(ValueError, match=r"subjects \['7'\] have no selected trial"):
        hbedb_ml_units(db, ["7"])


# ------------------------------- the study against a continuous body, as HBEDB files

SUBJECT = {"Weight": 54.2, "Height": 157.5}  # subject 1 of the sample's metadata
COP_NOISE = 5e-5  # the plate's white COP noise (m)


def _write_trial(path: Path, theta, torque, body, seed):
    """An HBEDB trial file of a body: COP = T / (M g) in cm, the moments and forces
    consistent with it, every channel through the authors' 10 Hz zero-lag filter."""
    rng = np.random.default_rng(seed)
    mass, fs, g = SUBJECT["Weight"], 100.0, 9.81
    n = theta.size
    cop = torque / (mass * g) + COP_NOISE * rng.standard_normal(n) + 0.03
    raw = {
        "cop": cop,
        "fz": mass * g * (1 + 1e-3 * rng.standard_normal(n)),
        "fx": -body.m * body.h * np.gradient(np.gradient(theta, 1 / fs), 1 / fs),
        "fy": 0.05 * rng.standard_normal(n),
        "copy": 1e-3 * rng.standard_normal(n),
    }
    sos = butter(4, 10.0, fs=fs, output="sos")
    s = {k: sosfiltfilt(sos, v) for k, v in raw.items()}
    table = pd.DataFrame({
        "Time[s]": np.arange(1, n + 1) / fs, "Fx[N]": s["fx"], "Fy[N]": s["fy"],
        "Fz[N]": s["fz"], "Mx[Nm]": s["copy"] * s["fz"], "My[Nm]": -s["cop"] * s["fz"],
        "Mz[Nm]": 0.01 * rng.standard_normal(n), "COPx[cm]": 100 * s["cop"],
        "COPy[cm]": 100 * s["copy"]})  # fmt: skip
    with gzip.open(path, "wt") as fh:
        table.to_csv(fh, sep="\t", index=False)


@pytest.fixture(scope="module")
def continuous_folder(tmp_path_factory):
    """Subject 1's metadata, three 300-s trials of Masani's loop under his coloured
    motor (n2: 4.5 N m, 100 s) and torque (n3: 0.2 N m, 0.25 s) noises, simulated at
    0.5 ms and sampled at 100 Hz, then filtered and written as the authors did."""
    folder = tmp_path_factory.mktemp("continuous") / "hbedb"
    (folder / "data").mkdir(parents=True)
    shutil.copy(SAMPLE / "BDSinfo.txt", folder)
    body = anthropometry(SUBJECT["Weight"], SUBJECT["Height"] / 100)
    bdict = {"m": body.m, "h": body.h, "inertia": body.inertia}
    for k in (1, 2, 3):
        theta, torque = simulate_lab(300.0, fs=100.0, h=5e-4, body=bdict, gains=MASANI,
                                     disturbance_psd=0.0, ou_motor=(4.5, 100.0),
                                     ou_torque=(0.2, 0.25), measured_disturbance=True,
                                     lowpass_hz=None, seed=k)  # fmt: skip
        _write_trial(folder / f"data/BDS{k:05d}.txt.gz", theta, torque, body, seed=100 + k)
    return open_hbedb(folder), body


FIT = dict(signals=["torque", "lean"], readings=["population"], trial_readings=[], tau=0.08,
           inv_omega_n=0.1, noise_taus=[100.0, 100.0, 0.25],
           lowpass={"cutoff_hz": 10.0, "order": 4, "zero_phase": True}, com_estimator="lowpass",
           discard_s=0.5, min_duration=10.0, starts={"population": 2})  # fmt: skip
INPUT_SD = {"inv_omega_n": 0.02, "m": 0.01, "h": 0.02, "shape": 0.05}


@pytest.fixture(scope="module")
def continuous_hbedb(continuous_folder):
    db, body = continuous_folder
    return fit_hbedb_ml(db, hbedb_ml_units(db), **FIT), body


@pytest.fixture(scope="module")
def continuous_hbedb_uncertain(continuous_folder):
    db, _ = continuous_folder
    return fit_hbedb_ml(db, hbedb_ml_units(db), input_sd=INPUT_SD, **FIT)


def test_the_torque_reading_recovers_the_continuous_bodys_loop(continuous_hbedb):
    """K + Kp, Ki, Kd and the noise amplitudes within 3 SE of the truth, from the
    plate's COP in cm (T = M g COP) and the authors' filter modelled at 100 Hz."""
    table, _ = continuous_hbedb
    rows = table[table["signal"] == "torque"].set_index("quantity")
    truth = {"k+kp": MASANI["k"] + MASANI["kp"], "ki": MASANI["ki"], "kd": MASANI["kd"],
             "sd_n2": 4.5, "sd_n3": 0.2}  # fmt: skip
    for q, value in truth.items():
        r = rows.loc[q]
        assert r["status"] == "identified", q
        assert abs(r["estimate"] - value) < 3 * r["se"], (q, r["estimate"], r["se"])
        assert r["ci_low"] < r["estimate"] < r["ci_high"]
    assert rows.loc["k+kp", "relative_se"] < 0.1
    assert rows.loc["sd_sensor", "estimate"] == pytest.approx(
        COP_NOISE * SUBJECT["Weight"] * 9.81, rel=0.3
    )  # the COP's white noise, as torque (the authors' filter leaves its level below 10 Hz)
    assert rows.loc["tau", "status"] == "held" and rows.loc["tau", "estimate"] == 0.08


def test_the_lean_reading_recovers_the_total_stiffness(continuous_hbedb):
    table, _ = continuous_hbedb
    r = table[(table["signal"] == "lean") & (table["quantity"] == "k+kp")].iloc[0]
    assert r["status"] == "identified"
    assert abs(r["estimate"] - (MASANI["k"] + MASANI["kp"])) < 3 * r["se"]


def test_stiffness_and_damping_are_given_over_m_g_h_and_nothing_bare(continuous_hbedb):
    table, body = continuous_hbedb
    mgh = 0.971 * 54.2 * 9.81 * 0.520 * 1.575  # Masani's anthropometry, by hand
    assert table["mgh"].unique() == pytest.approx([mgh], rel=1e-12)
    norm = table[table["quantity"].isin(list(NORMALISED))]
    np.testing.assert_allclose(norm["normalised_estimate"], norm["estimate"] / mgh)
    np.testing.assert_allclose(norm["normalised_ci_high"], norm["ci_high"] / mgh)
    assert set(norm["normalised_unit"]) <= {"1", "s"}
    assert table.loc[~table["quantity"].isin(list(NORMALISED)), "normalised_estimate"].isna().all()
    bare = table[table["status"] == "not identifiable"]
    assert bare[["estimate", "ci_low", "ci_high"]].isna().all().all() and len(bare) > 0


def test_inputs_known_only_so_well_widen_the_intervals_by_their_effects(
    continuous_hbedb, continuous_hbedb_uncertain
):
    exact, _ = continuous_hbedb
    wide = continuous_hbedb_uncertain
    key = ["signal", "quantity"]
    both = exact.merge(wide, on=key, suffixes=("_exact", ""))
    ok = both[both["status"] == "identified"]
    # the estimates are the fit's; its own SE is the exact fit's, the inputs add to it
    np.testing.assert_allclose(ok["estimate"], ok["estimate_exact"], rtol=1e-12)
    np.testing.assert_allclose(ok["se_data"], ok["se_exact"], rtol=1e-9)
    np.testing.assert_allclose(exact["se_data"], exact["se"], equal_nan=True)
    assert exact[[f"input_{s}" for s in SOURCES]].isna().all().all()
    effects = ok[[f"input_{s}" for s in SOURCES]].to_numpy()
    np.testing.assert_allclose(ok["se"] ** 2, ok["se_data"] ** 2 + (effects**2).sum(axis=1),
                               rtol=1e-6)  # fmt: skip
    # the population's 1/wn (0.02 s) and the body move the total stiffness most
    for signal in ("torque", "lean"):
        r = ok[(ok["signal"] == signal) & (ok["quantity"] == "k+kp")].iloc[0]
        assert r["se"] > 1.5 * r["se_data"], signal
        assert r["ci_high"] - r["ci_low"] == pytest.approx(2 * 1.959964 * r["se"])
    # over m g h: the body's m and h move m g h as well; nothing moves 1/wn's effect
    norm = ok[ok["quantity"].isin(list(NORMALISED))]
    mgh = norm["mgh"]
    for src, moves in (("m", 0.01), ("h", 0.02), ("shape", 0.0), ("inv_omega_n", 0.0)):
        want = (norm[f"input_{src}"] - norm["estimate"] * moves) / mgh
        np.testing.assert_allclose(norm[f"normalised_input_{src}"], want, rtol=1e-9, atol=1e-15)
    n_eff = norm[[f"normalised_input_{s}" for s in SOURCES]].to_numpy()
    n_var = (norm["se_data"] / mgh) ** 2 + (n_eff**2).sum(axis=1)
    np.testing.assert_allclose(norm["normalised_se"] ** 2, n_var, rtol=1e-6)
    # a quantity not identified shows no estimate, but its SEs keep every input's part
    hidden = wide[(wide["status"] == "not identifiable") & wide["quantity"].isin(list(NORMALISED))]
    assert len(hidden) > 0 and hidden["estimate"].isna().all()
    assert hidden[[f"normalised_input_{s}" for s in SOURCES]].notna().all().all()
    h_eff = hidden[[f"normalised_input_{s}" for s in SOURCES]].to_numpy()
    h_var = (hidden["se_data"] / hidden["mgh"]) ** 2 + (h_eff**2).sum(axis=1)
    np.testing.assert_allclose(hidden["normalised_se"] ** 2, h_var, rtol=1e-6)
    # eyes "closed" = the same fit: the shared inputs cancel, the data SEs do not
    pair = wide.assign(vision="Closed")
    d = vision_differences(pd.concat([wide, pair], ignore_index=True))
    row = d[(d["signal"] == "torque") & (d["quantity"] == "k+kp")].iloc[0]
    r = ok[(ok["signal"] == "torque") & (ok["quantity"] == "k+kp")].iloc[0]
    assert row["se"] == pytest.approx(np.sqrt(2) * r["se_data"] / r["mgh"], rel=1e-9)


@pytest.mark.bad_input(
    "library",
    "`fit_hbedb_ml`'s `input_sd` with an unknown key (tau), a negative SD, a percentage for a "
    "fraction, 1/wn's SD in ms, or not a mapping",
    "ValueError or TypeError naming input_sd (or input_sd['h']) and the keys expected",
)
def test_input_sd_is_checked_naming_the_key(continuous_folder):
    db, _ = continuous_folder
    units = hbedb_ml_units(db)
    with pytest.raises(ValueError, match=r"input_sd has unknown key\(s\) \['tau'\]"):
        fit_hbedb_ml(db, units, input_sd={"tau": 0.01}, **FIT)
    with pytest.raises(ValueError, match=r"input_sd\['h'\]"):
        fit_hbedb_ml(db, units, input_sd={"h": -0.02}, **FIT)
    with pytest.raises(TypeError, match="input_sd must be a mapping"):
        fit_hbedb_ml(db, units, input_sd=0.02, **FIT)
    with pytest.raises(ValueError, match=r"input_sd\['h'\] is a relative SD \(0.02 for 2 %\)"):
        fit_hbedb_ml(db, units, input_sd={"h": 2.0}, **FIT)
    with pytest.raises(ValueError, match=r"input_sd\['inv_omega_n'\] must be below inv_omega_n"):
        fit_hbedb_ml(db, units, input_sd={"inv_omega_n": 14.0}, **FIT)  # ms for s


# ------------------------------------------- the summaries, on tables made by hand


def _fits(values: dict, fit: str = "trial") -> pd.DataFrame:
    """Fit rows: {(subject, vision, trial): estimate} of K + Kp, identified, se 10."""
    return pd.DataFrame([
        dict(subject=s, vision=v, surface="Firm", signal="torque", reading="population",
             fit=fit, trial=t, quantity="k+kp", estimate=e, se=10.0, status="identified",
             normalised_estimate=e / 500.0, normalised_se=0.02, relative_se=0.02)
        for (s, v, t), e in values.items()])  # fmt: skip


def test_the_retest_icc_is_icc_1_1_of_the_trials_and_leaves_out_unidentified_ones():
    values = {(s, "Open", f"T{s}{j}"): 100.0 * s + e
              for s in (1, 2, 3, 4) for j, e in enumerate((0.0, 15.0, -10.0))}  # fmt: skip
    table = _fits(values)
    table.loc[table["trial"] == "T41", ["status", "estimate", "normalised_estimate"]] = (
        "not identifiable", np.nan, np.nan)  # fmt: skip
    r = retest_agreement(table)
    row = r[(r["vision"] == "Open")].iloc[0]
    assert (row["n_targets"], row["n_left_out"], row["kind"]) == (3, 1, "ICC(1,1)")
    wide = [[(100.0 * s + e) / 500 for e in (0.0, 15.0, -10.0)] for s in (1, 2, 3)]
    expect = icc(_long(wide), "target", "judge", "score")
    assert row["icc"] == pytest.approx(expect.icc) and row["ci_low"] == pytest.approx(expect.ci_low)
    one = retest_agreement(table[table["subject"] == 1])
    assert one["status"].iloc[0].startswith("too few targets")


def test_eyes_closed_minus_open_is_z_tested_per_subject_and_paired_across():
    values = {}
    for s, (o, c) in enumerate([(600, 640), (700, 760), (650, 660), (800, 850)], start=1):
        values[(s, "Open", "pooled")], values[(s, "Closed", "pooled")] = o, c
    d = vision_differences(_fits(values, fit="pooled"))
    first = d.iloc[0]
    assert first["difference"] == pytest.approx(40 / 500)
    assert first["se"] == pytest.approx(np.hypot(0.02, 0.02))
    z = 40 / 500 / np.hypot(0.02, 0.02)
    assert first["p"] == pytest.approx(2 * norm.sf(z))
    assert (d["p_holm"] >= d["p"]).all()
    t = vision_paired_tests(d).iloc[0]
    diffs = np.array([40, 60, 10, 50]) / 500
    assert t["t"] == pytest.approx(diffs.mean() / (diffs.std(ddof=1) / 2))
    assert t["n_subjects"] == 4 and t["status"] == "computed"


def test_the_identifiability_note_and_the_figure_come_from_the_table(continuous_hbedb):
    table, _ = continuous_hbedb
    summary = identifiability_summary(table)
    note = identifiability_note(summary)
    assert "## torque, population reading" in note and "| k+kp | 1 of 1 |" in note
    fig = plot_realdata_ml(table.assign(group="Young"), [{"kind": "stiffness", "value": 1.0,
                                                          "source": "m g h"}])  # fmt: skip
    assert len(fig.axes) == 6
