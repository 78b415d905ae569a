"""The library surface for a researcher's own recordings (the docs' walk-through):
the COM from body parameters, the HBEDB folder read by the own-recordings analysis,
and the identification fits exported from ``quietstance.identification``."""

from __future__ import annotations

import csv
import gzip

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from snakemake_runs import REPO

import quietstance.identification as ident
from quietstance.identification import controller, delay_free, grid_fits
from quietstance.models.body import anthropometry
from quietstance.posturography import Differentiator, com_from_force_plate, natural_frequency
from quietstance.recordings import RecordingError, convert_hbedb, hbedb_recordings, open_hbedb
from quietstance.recordings.hbedb import is_hbedb_folder
from quietstance.studies.masani2014.experiment.analysis import analyse_recordings, estimate_com

SAMPLE = REPO / "data" / "hbedb_sample"
ANALYSIS = {"fs": None, "differentiator": Differentiator(), "discard": 0.5, "min_duration": 10.0}


# ------------------------------------------------------------------ COM from the body


@pytest.mark.parametrize(("mass", "height"), [(45.0, 1.5), (70.0, 1.75), (110.0, 1.95)])
def test_natural_frequency_is_the_linearised_pendulums_unstable_eigenvalue(mass, height):
    """Oracle: the positive eigenvalue of I theta'' = m g h theta, by LAPACK."""
    body = anthropometry(mass, height)
    a = np.array([[0.0, 1.0], [body.m * 9.81 * body.h / body.inertia, 0.0]])
    assert natural_frequency(body.m, body.h, body.inertia) == pytest.approx(
        np.linalg.eigvals(a).real.max(), rel=1e-12
    )


def test_natural_frequency_refuses_a_bad_body():
    with pytest.raises(ValueError, match="inertia"):
        natural_frequency(70.0, 0.9, 0.0)
    with pytest.raises(ValueError, match="mass"):
        natural_frequency(float("nan"), 0.9, 50.0)


def _pendulum_trial(fs: float = 100.0, seconds: float = 120.0):
    """A body driven by a known torque, integrated by SciPy's RK45 (not our code).

    I theta'' = m g h theta - T with T = m g x_COP; the COP is chosen as the COM plus a
    sum of sinusoids, so x_COM'' = (x_COM - x_COP) w0^2 and f_AP = m x_COM''."""
    body = anthropometry(68.0, 1.72)
    w0 = np.sqrt(body.m * 9.81 * body.h / body.inertia)
    freqs, amps = np.array([0.05, 0.17, 0.4, 0.8]), np.array([3.0, 2.0, 1.0, 0.4]) * 1e-3

    def offset(t):  # x_COP - x_COM: what the controller adds, smooth and bounded
        return (amps * (2 * np.pi * freqs) ** 2 / w0**2 * np.sin(2 * np.pi * freqs * t)).sum()

    def rhs(t, y):
        return [y[1], -offset(t) * w0**2]

    # the COM of the periodic solution: x = sum(a sin); start on it
    y0 = [0.0, float((amps * 2 * np.pi * freqs).sum())]
    t = np.arange(int(seconds * fs)) / fs
    sol = solve_ivp(rhs, (0, t[-1]), y0, t_eval=t, rtol=1e-10, atol=1e-13)
    com = sol.y[0]
    cop = com + np.array([offset(x) for x in t]) + 0.03  # the plate's origin 3 cm behind
    f_ap = body.m * np.array([-offset(x) * w0**2 for x in t])
    return body, fs, com + 0.03, cop, f_ap


@pytest.mark.parametrize(("estimator", "tolerance"), [("lowpass", 1e-3), ("integration", 0.02)])
def test_com_from_force_plate_recovers_an_integrated_pendulums_com(estimator, tolerance):
    body, fs, com, cop, f_ap = _pendulum_trial()
    est = com_from_force_plate(
        cop, f_ap, fs, mass=body.m, com_height=body.h, inertia=body.inertia, estimator=estimator
    )
    inner = slice(2000, -2000)
    error = np.sqrt(np.mean((est - com)[inner] ** 2)) / np.std(com[inner])
    assert error < tolerance


def test_the_studies_com_is_the_tools_com_bit_for_bit():
    """estimate_com (the studies' trial-and-body form) calls the tool, with the w0 it
    computed inline before the tool existed: sqrt(m g h / I) in that order."""
    import pandas as pd

    body, fs, _, cop, f_ap = _pendulum_trial(seconds=30.0)
    trial = pd.DataFrame({"cop_ap": cop, "f_ap": f_ap})
    from quietstance.posturography import com_by_lowpass

    inline = (
        com_by_lowpass(cop - cop.mean(), fs, float(np.sqrt(body.m * 9.81 * body.h / body.inertia)))
        + cop.mean()
    )
    assert np.array_equal(estimate_com(trial, body, fs, "lowpass"), inline)


def test_com_from_force_plate_refuses_what_it_cannot_do():
    body, fs, _, cop, _ = _pendulum_trial(seconds=20.0)
    kw = {"mass": body.m, "com_height": body.h, "inertia": body.inertia}
    with pytest.raises(ValueError, match="needs f_ap"):
        com_from_force_plate(cop, None, fs, estimator="integration", **kw)
    with pytest.raises(ValueError, match="estimator must be one of"):
        com_from_force_plate(cop, None, fs, estimator="kalman", **kw)


# ------------------------------------------------------------------ the HBEDB folder


def _sample_by_hand() -> dict[str, list[int]]:
    """Oracle: BDSinfo.txt read with the csv module, the files listed by glob."""
    present = {p.name.split(".")[0] for p in (SAMPLE / "data").glob("BDS*.txt.gz")}
    out: dict[str, list[int]] = {}
    with open(SAMPLE / "BDSinfo.txt", encoding="latin-1", newline="") as handle:
        for row in csv.DictReader(handle, delimiter="\t"):
            if row["Vision"] == "Open" and row["Surface"] == "Firm" and row["Trial"] in present:
                out.setdefault(row["Subject"], []).append(int(row["Trial"][3:]))
    return {s: sorted(k) for s, k in out.items()}


def test_hbedb_recordings_lists_what_the_metadata_and_files_say():
    subjects, trials = hbedb_recordings(SAMPLE)
    expected = _sample_by_hand()
    assert {s: [k for k, _ in v] for s, v in trials.items()} == expected
    assert sorted(subjects["id"]) == sorted(expected)
    assert set(subjects["group"]) <= {"Young", "Old"}
    for sid, found in trials.items():
        for k, path in found:
            with gzip.open(path, "rt") as handle:  # the file is the trial it is named for
                assert handle.readline().startswith("Time[s]")
            assert path.name == f"BDS{k:05d}.txt.gz", sid
    assert is_hbedb_folder(SAMPLE)


def test_an_hbedb_folder_is_analysed_as_its_conversion_is(tmp_path):
    """The own-recordings analysis on the HBEDB folder itself equals the analysis of the
    folder convert_hbedb writes (the recording format's reader, a separate path)."""
    convert_hbedb(open_hbedb(SAMPLE), tmp_path / "ours")
    assert not is_hbedb_folder(tmp_path / "ours")
    kw = {**ANALYSIS, "groups": ["Young", "Old"], "com_estimator": "lowpass"}
    direct_trials, direct_subjects = analyse_recordings(SAMPLE, **kw)
    conv_trials, conv_subjects = analyse_recordings(tmp_path / "ours", **kw)
    assert len(direct_trials) == 15 and len(direct_subjects) == 5
    for direct, conv in ((direct_trials, conv_trials), (direct_subjects, conv_subjects)):
        direct = direct.sort_values(list(direct.columns[:2])).reset_index(drop=True)
        conv = conv.sort_values(list(conv.columns[:2])).reset_index(drop=True)
        assert list(direct.columns) == list(conv.columns)
        numbers = direct.select_dtypes("number").columns
        np.testing.assert_allclose(direct[numbers], conv[numbers], rtol=1e-12)


def test_an_hbedb_folder_needs_its_groups_and_a_com_estimator():
    with pytest.raises(RecordingError, match="unknown group"):
        analyse_recordings(SAMPLE, **ANALYSIS, groups=["young", "old"], com_estimator="lowpass")
    with pytest.raises(RecordingError, match="needs a COM estimator"):
        analyse_recordings(SAMPLE, **ANALYSIS, groups=["Young", "Old"])
    with pytest.raises(RecordingError, match="not the expected 1000"):
        analyse_recordings(
            SAMPLE, **{**ANALYSIS, "fs": 1000.0}, groups=["Young", "Old"], com_estimator="lowpass"
        )


# ------------------------------------------------------------------ identification


def test_the_fits_are_exported_from_the_identification_package():
    assert ident.fit_delay_free is delay_free.fit_delay_free
    assert ident.fit_delayed_pid is controller.fit_delayed_pid
    assert ident.ControllerFit is controller.ControllerFit
    assert ident.choose_inv_omega_n is grid_fits.scan_inv_omega_n
    for name in ("fit_delay_free", "fit_delayed_pid", "choose_inv_omega_n", "ControllerFit"):
        assert name in ident.__all__


def test_choose_inv_omega_n_finds_the_filter_of_a_torque_built_by_scipy():
    """Oracle: the torque's NMS filter applied by scipy.signal (cont2discrete + lfilter),
    not the package's filter; the scan must pick that filter's 1/wn."""
    from scipy import signal

    fs, tau, true = 100.0, 0.08, 0.12
    rng = np.random.default_rng(7)
    theta = np.cumsum(rng.normal(0, 1e-4, 9000))
    theta -= theta.mean()
    wn = 1.0 / true
    num, den, _ = signal.cont2discrete(([wn**2], [1, 2 * wn, wn**2]), 1 / fs, method="zoh")
    delayed = np.concatenate([np.zeros(int(tau * fs)), theta[: -int(tau * fs)]])
    torque = 600.0 * theta + signal.lfilter(num.ravel(), den, 150.0 * delayed)
    torque += rng.normal(0, 1e-3, theta.size)
    best, sds = ident.choose_inv_omega_n([theta], [torque], fs, tau, [0.08, 0.1, 0.12, 0.14])
    assert best == pytest.approx(true)
    assert sds.argmin() == 2 and sds.shape == (4,)
