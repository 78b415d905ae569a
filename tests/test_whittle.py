"""The Whittle estimator of the delayed-PID loop: its spectrum, its bound, its fit.

Oracles independent of the estimator: a fine-step RK4 integration with the exact delay
(:mod:`continuous_body`, no project code) recorded through the lab's filter, its Welch
spectrum; SciPy's ``freqresp`` of the loop's rational parts times an exact e^{-s tau};
and the reviewer's Cramer-Rao table of issue 22.
"""

from __future__ import annotations

import functools

import numpy as np
import pytest
from continuous_body import AVERAGE, MASANI, simulate_lab
from scipy.signal import TransferFunction, butter, freqresp, sosfiltfilt, sosfreqz, welch

from quietstance.identification.whittle import fit_whittle
from quietstance.identification.whittle_bound import SingularInformationError, whittle_crlb
from quietstance.identification.whittle_spectrum import (
    PARAMETERS,
    SpectrumModel,
    filter_weight,
    sway_spectrum,
)
from quietstance.models.pendulum_loop import LoopGains, closed_loop_noise_responses

FS = 100.0
H = 5e-4  # the oracle's step (s)
GAINS = ["k", "b", "kp", "ki", "kd"]
LOOP = dict(MASANI, tau=0.08, inv_omega_n=0.1)
WHITE = dict(LOOP, sd_n1=0.0, sd_n2=0.0, sd_n3=15.0, sd_sensor=2e-5)  # 2.25 N^2 m^2/Hz
COLOURED = dict(LOOP, sd_n1=0.005, sd_n2=4.5, sd_n3=0.2, sd_sensor=2e-5)  # the cohort's
LOWPASS = {"cutoff_hz": 10.0, "order": 4, "zero_phase": True}
MGH = AVERAGE["m"] * 9.81 * AVERAGE["h"]


def _exact_delay_responses(p: dict, f: np.ndarray) -> np.ndarray:
    """|H_theta_ni|^2 from SciPy's freqresp of the rational parts and an exact delay."""
    w = 2 * np.pi * f
    wn = 1.0 / p["inv_omega_n"]
    _, nms = freqresp(TransferFunction([wn * wn], [1.0, 2 * wn, wn * wn]), w)
    _, pid = freqresp(TransferFunction([p["kd"], p["kp"], p["ki"]], [1.0, 0.0]), w)
    _, plant = freqresp(
        TransferFunction([AVERAGE["inertia"], p["b"], p["k"] - MGH], [1.0]), w
    )  # I s^2 + B s + K - m g h
    neural = np.exp(-1j * w * p["tau"]) * nms * pid
    delta = plant + neural
    return np.abs(np.stack([neural / delta, nms / delta, 1.0 / delta])) ** 2


@pytest.mark.parametrize("f", [[0.05, 0.3, 1.0, 2.5, 7.0, 30.0]])
def test_responses_match_an_exact_delay_freqresp(f):
    f = np.asarray(f)
    p = dict(LOOP)
    oracle = _exact_delay_responses(p, f)
    model = SpectrumModel(f, FS, MGH, AVERAGE["inertia"], np.zeros(3), None, None, 0, np.inf)
    np.testing.assert_allclose(model.responses(p), oracle, rtol=1e-9)
    gains = LoopGains(**{k: p[k] for k in (*GAINS, "tau", "inv_omega_n")}, mgh=MGH,
                      inertia=AVERAGE["inertia"])  # fmt: skip
    r = closed_loop_noise_responses(gains, 2j * np.pi * f)
    reference = np.abs(np.stack([r["theta_n1"], r["theta_n2"], r["theta_n3"]])) ** 2
    np.testing.assert_allclose(model.responses(p), reference, rtol=1e-12)
    # the spectrum itself, unfiltered, unaliased: 2 sum |H|^2 S_n + 2 sd_s^2 / fs
    taus = np.array([100.0, 100.0, 0.25])
    shape = 2 * taus[:, None] / (1 + (2 * np.pi * f * taus[:, None]) ** 2)
    sd = np.array([COLOURED["sd_n1"], COLOURED["sd_n2"], COLOURED["sd_n3"]])[:, None]
    expect = 2 * (sd**2 * oracle * shape).sum(axis=0) + 2 * COLOURED["sd_sensor"] ** 2 / FS
    got = sway_spectrum(COLOURED, f, FS, AVERAGE, noise_taus=taus, n_alias=0)
    np.testing.assert_allclose(got, expect, rtol=1e-9)


@pytest.mark.parametrize(
    "recording",
    [dict(), dict(lowpass=(10.0, 4, 2), filter_rate=1 / H),
     dict(lowpass=(10.0, 4, 2), filter_rate=FS, channel="torque")],
    ids=["unfiltered lean", "filtered lean", "torque filtered after sampling"],
)  # fmt: skip
def test_closed_form_gradient_matches_central_differences(recording):
    """SpectrumModel's derivatives of S by every parameter (the SDs by their logarithm)."""
    f = np.geomspace(0.003, 20.0, 200)
    kw = dict(dict(lowpass=None, filter_rate=None), **recording)
    model = SpectrumModel(f, FS, MGH, AVERAGE["inertia"], np.array([100.0, 100.0, 0.25]),
                          n_alias=3, derivative_n=40.0, **kw)  # fmt: skip
    p = dict(COLOURED, sd_sensor=0.05 if kw.get("channel") else 2e-5)
    s, ds = model.spectrum_and_gradient(p, PARAMETERS)
    for i, name in enumerate(PARAMETERS):
        h = 1e-6 if name.startswith("sd") else 1e-6 * max(p[name], 0.01)
        up, down = dict(p), dict(p)
        if name.startswith("sd"):
            up[name], down[name] = p[name] * np.exp(h), p[name] * np.exp(-h)
        else:
            up[name], down[name] = p[name] + h, p[name] - h
        numeric = (model.spectrum(up) - model.spectrum(down)) / (2 * h)
        assert np.max(np.abs(numeric - ds[i]) / s) < 1e-6, name


@pytest.mark.parametrize(
    "order, cutoff, rate, passes", [(4, 10.0, 1000.0, 2), (4, 10.0, 100.0, 1), (2, 5.0, 100.0, 2)]
)
def test_digital_filter_weight_is_scipys_butterworth(order, cutoff, rate, passes):
    """The closed-form bilinear Butterworth power against SciPy's design and response,
    at frequencies below and above rate / 2 (the alias points' images)."""
    g = np.linspace(0.0, 1.4 * rate, 3001)
    _, h = sosfreqz(butter(order, cutoff, fs=rate, output="sos"), worN=g, fs=rate)
    expected = (np.abs(h) ** 2) ** passes
    got = filter_weight(g, (cutoff, order, passes), rate)
    np.testing.assert_allclose(got, expected, rtol=1e-10, atol=1e-14)
    assert got[0] == 1.0 and got[np.argmin(np.abs(g - rate / 2))] < 1e-20  # DC, the zeros


def test_aliasing_truncation_is_small():
    f = np.linspace(1.0, 50.0, 50)
    kw = dict(noise_taus=[0.0, 0.0, 0.0])
    few = sway_spectrum(WHITE, f, FS, AVERAGE, n_alias=3, **kw)
    many = sway_spectrum(WHITE, f, FS, AVERAGE, n_alias=40, **kw)
    none = sway_spectrum(WHITE, f, FS, AVERAGE, n_alias=0, **kw)
    assert np.max(np.abs(few / many - 1)) < 1e-4  # unfiltered: f^-4 tails
    assert np.max(np.abs(none / many - 1)) > 1e-2  # the fold matters near fs / 2
    filt = dict(kw, lowpass=LOWPASS, filter_rate=1 / H)
    a, b = (sway_spectrum(WHITE, f, FS, AVERAGE, n_alias=n, **filt) for n in (3, 40))
    np.testing.assert_allclose(a, b, rtol=1e-8)


@functools.cache
def _oracle(duration, seed, psd, motor, torque, sensory=None):
    theta, _ = simulate_lab(duration, fs=FS, h=H, disturbance_psd=psd, ou_motor=motor,
                            ou_torque=torque, ou_sensory=sensory, lowpass_hz=10.0,
                            seed=seed)  # fmt: skip
    return theta


@pytest.mark.parametrize(
    "psd, motor, torque, sensory",
    [(2.25, None, None, None), (0.0, (4.5, 1.0), (2.0, 0.25), None),
     (0.0, None, None, (0.01, 1.0)), (0.0, (4.5, 100.0), (0.2, 0.25), (0.005, 100.0))],
    ids=["white-n3", "ou-n2-n3", "ou-n1", "the cohort's n1-n3"],
)  # fmt: skip
def test_spectrum_matches_a_fine_step_simulation(psd, motor, torque, sensory):
    """Welch PSD of 1000 s of the RK4 oracle through the 10 Hz zero-phase filter."""
    sensor = 2e-5
    theta = _oracle(1000.0, 7, psd, motor, torque, sensory)
    theta = theta + sensor * np.random.default_rng(1).standard_normal(theta.size)
    f, pxx = welch(theta, fs=FS, nperseg=2000)
    p = dict(LOOP, sd_n1=sensory[0] if sensory else 0.0, sd_n2=motor[0] if motor else 0.0,
             sd_n3=np.sqrt(psd * FS) if psd else torque[0] if torque else 0.0,
             sd_sensor=sensor)  # fmt: skip
    taus = [sensory[1] if sensory else 1.0, motor[1] if motor else 1.0,
            torque[1] if torque else 0.0]  # fmt: skip
    ok = (f >= 0.3) & (f <= 12.0)
    model = sway_spectrum(p, f[ok], FS, AVERAGE, noise_taus=taus, lowpass=LOWPASS,
                          filter_rate=1 / H)  # fmt: skip
    ratio = pxx[ok] / model
    # log-spaced bands of about 10 ordinates: each within 12 %, the median within 3 %
    edges = np.geomspace(0.3, 12.0, 12)
    pairs = zip(edges[:-1], edges[1:], strict=True)
    bands = [ratio[(f[ok] >= lo) & (f[ok] < hi)].mean() for lo, hi in pairs]
    assert np.all(np.abs(np.array(bands) - 1) < 0.12), bands
    assert abs(np.median(ratio) - 1) < 0.03, np.median(ratio)


# ------------------------------------------------------------------ the bound

TABLE = {
    # design: (params, noise_taus, free, K+Kp %, B+Kd %, tau SE ms)
    "white, tau and 1/wn known": (WHITE, [0, 0, 0], GAINS + ["sd_n3", "sd_sensor"],
                                  (1.0, 1.2), (9.0, 13.0), None),
    "coloured, tau and 1/wn known": (COLOURED, [100, 100, 0.25],
                                     GAINS + ["sd_n1", "sd_n2", "sd_n3", "sd_sensor"],
                                     (2.5, 3.5), (35.0, 45.0), None),
    "coloured, everything free": (COLOURED, [100, 100, 0.25], list(PARAMETERS),
                                  (40.0, 56.0), (400.0, np.inf), (100.0, 130.0)),
}  # fmt: skip


@pytest.mark.parametrize("design", TABLE)
def test_crlb_reproduces_the_reviewers_table(design):
    """Issue 22's table: 5 x 300 s at 100 Hz, 20 urad sensor noise (unfiltered lean)."""
    params, taus, free, kkp, bkd, tau = TABLE[design]
    b = whittle_crlb(params, FS, AVERAGE, [300.0] * 5, free=free, noise_taus=taus)
    assert kkp[0] <= 100 * b.relative_se["k+kp"] <= kkp[1]
    assert bkd[0] <= 100 * b.relative_se["b+kd"] <= bkd[1]
    if tau:
        assert tau[0] <= 1000 * b.se["tau"] <= tau[1]
    assert b.identifiable["k+kp"] == (kkp[1] < 30)
    assert b.identifiable["b+kd"] == (bkd[1] < 30)


def test_crlb_scales_with_trials():
    kw = dict(free=GAINS + ["sd_n3", "sd_sensor"], noise_taus=[0, 0, 0])
    one = whittle_crlb(WHITE, FS, AVERAGE, [300.0], **kw)
    five = whittle_crlb(WHITE, FS, AVERAGE, [300.0], 5, **kw)
    np.testing.assert_allclose(one.se["k+kp"] / five.se["k+kp"], np.sqrt(5), rtol=1e-6)


def test_skipping_the_lowest_ordinates_costs_information():
    """skip_lowest drops f_j, j <= skip, of each trial: in the bound and in the fit alike."""
    kw = dict(free=GAINS + ["sd_n3", "sd_sensor"], noise_taus=[0, 0, 0], lowpass=LOWPASS)
    full = whittle_crlb(WHITE, FS, AVERAGE, [300.0] * 5, **kw)
    cut = whittle_crlb(WHITE, FS, AVERAGE, [300.0] * 5, skip_lowest=2, **kw)
    assert full.n_ordinates - cut.n_ordinates == 2 * 5
    assert 1.03 < cut.se["ki"] / full.se["ki"] < 1.15  # 8 %: the integral action's band
    fixed = {k: v for k, v in WHITE.items() if k[:2] != "sd"}
    lean = [1e-3 * np.random.default_rng(i).standard_normal(6000) for i in range(2)]
    fits = [fit_whittle(lean, FS, AVERAGE, noise_taus=[0, 0, 0], fixed=fixed, n_starts=1,
                        skip_lowest=k, bin_width=0.0) for k in (0, 3)]  # fmt: skip
    assert fits[0].bound.n_ordinates - fits[1].bound.n_ordinates == 3 * 2
    with pytest.raises(ValueError, match="skip_lowest must be >= 0"):
        fit_whittle(lean, FS, AVERAGE, noise_taus=[0, 0, 0], skip_lowest=-1)


# ------------------------------------------------------------------ the fit

START = dict(k=400.0, b=20.0, kp=300.0, ki=50.0, kd=150.0)


@functools.cache
def _trials(design: str, n: int = 5, duration: float = 300.0):
    """5 x 300 s of the oracle's lean with 20 urad of sensor noise: white n3, or the
    cohort's three OU noises (n1 0.005 rad and n2 4.5 N m of 100 s, n3 0.2 N m of 0.25 s)."""
    kw = dict(psd=2.25, motor=None, torque=None, sensory=None) if design == "white" else dict(
        psd=0.0, motor=(4.5, 100.0), torque=(0.2, 0.25), sensory=(0.005, 100.0))  # fmt: skip
    rng = np.random.default_rng(11)
    return [
        _oracle(duration, 100 + i, kw["psd"], kw["motor"], kw["torque"], kw["sensory"])
        + 2e-5 * rng.standard_normal(int(duration * FS))
        for i in range(n)
    ]


def _check_recovery(fit, truth, quantities, n_se=3.0):
    for q in quantities:
        err = fit.estimates[q] - truth[q]
        assert abs(err) <= n_se * fit.bound.se[q], (q, fit.estimates[q], truth[q], fit.bound.se[q])


def test_fit_recovers_the_gains_under_white_torque_noise():
    truth = dict(WHITE, **{"k+kp": 700.0, "b+kd": 205.0})
    fixed = {k: WHITE[k] for k in ("tau", "inv_omega_n", "sd_n1", "sd_n2")}
    fit = fit_whittle(_trials("white"), FS, AVERAGE, noise_taus=[0, 0, 0], fixed=fixed,
                      start=START, lowpass=LOWPASS, filter_rate=1 / H)  # fmt: skip
    assert fit.converged and len(fit.starts) == 4
    _check_recovery(fit, truth, [*GAINS, "k+kp", "b+kd", "sd_n3", "sd_sensor"])
    assert fit.bound.identifiable["k+kp"] and not fit.bound.identifiable["kp"]
    table = fit.table()
    assert set(table.status) == {"identified", "not identifiable"}
    assert table.loc[table.status == "not identifiable", "estimate"].isna().all()


def test_the_untapered_periodogram_biases_the_fit():
    """Without the taper, leakage from the sway's peak fills the sensor-noise floor."""
    fixed = {k: WHITE[k] for k in ("tau", "inv_omega_n", "sd_n1", "sd_n2")}
    kw = dict(noise_taus=[0, 0, 0], fixed=fixed, start=START, lowpass=LOWPASS, n_starts=1,
              filter_rate=1 / H)  # fmt: skip
    raw = fit_whittle(_trials("white"), FS, AVERAGE, taper=0.0, **kw)
    tapered = fit_whittle(_trials("white"), FS, AVERAGE, **kw)
    assert abs(tapered.estimates["sd_sensor"] / 2e-5 - 1) < 0.03
    assert raw.estimates["sd_sensor"] > 1.5 * 2e-5  # 5.4e-5: the leakage floor
    assert abs(tapered.estimates["k+kp"] - 700.0) < 3 * tapered.bound.se["k+kp"]
    assert abs(raw.estimates["k+kp"] - 700.0) > 5 * tapered.bound.se["k+kp"]


def test_fit_recovers_total_stiffness_under_the_cohorts_three_noises():
    """The oracle's sensory n1, motor n2 and torque n3 (OU of 100, 100 and 0.25 s), tau and
    1/wn known, the gains and the four amplitudes free: K + Kp within 3 of the bound's SEs
    at the truth, and the fit's SE within 30 % of that bound (whittle_crlb)."""
    truth = dict(COLOURED, **{"k+kp": 700.0, "b+kd": 205.0})
    taus = [100.0, 100.0, 0.25]
    fixed = {"tau": 0.08, "inv_omega_n": 0.1}
    fit = fit_whittle(_trials("coloured"), FS, AVERAGE, noise_taus=taus, fixed=fixed,
                      start=START, lowpass=LOWPASS, filter_rate=1 / H)  # fmt: skip
    free = [q for q in PARAMETERS if q not in fixed]
    bound = whittle_crlb(COLOURED, FS, AVERAGE, [300.0] * 5, free=free, noise_taus=taus,
                         lowpass=LOWPASS, filter_rate=1 / H)  # fmt: skip
    assert fit.converged
    assert abs(fit.estimates["k+kp"] - 700.0) <= 3 * bound.se["k+kp"], (fit.estimates, bound.se)
    assert abs(fit.bound.se["k+kp"] / bound.se["k+kp"] - 1) < 0.3
    _check_recovery(fit, truth, ["ki", "sd_n3", "sd_sensor"])


# ------------------------------------------------------------------ the torque channel

TORQUE_SENSOR = 0.05  # N m per sample: 0.1 mm of COP noise times m g of 50 kg
POST = {"cutoff_hz": 10.0, "order": 4, "zero_phase": True}  # the same, run at fs
TORQUE_DESIGNS = {
    # name: (oracle noises, noise_taus, where the filter runs, sd_n2, sd_n3)
    "white-n3, filtered before sampling": (dict(psd=2.25, motor=None, torque=None),
                                           [0.0, 0.0, 0.0], "before", 0.0, 15.0),
    "ou-n2-n3, filtered after sampling": (dict(psd=0.0, motor=(4.5, 1.0), torque=(2.0, 0.25)),
                                          [1.0, 1.0, 0.25], "after", 4.5, 2.0),
}  # fmt: skip


@functools.cache
def _torque_trial(design: str, seed: int, duration: float = 300.0) -> np.ndarray:
    """The oracle's whole ankle torque T = m g h theta - I theta'' (N m), as a lab records it.

    Before sampling: the 10 Hz zero-phase filter at the oracle's step, then 0.05 N m of
    white sensor noise per sample. After sampling: the unfiltered torque sampled at fs
    (aliased), the sensor noise added, then the same filter run at fs (offline).
    """
    noises, _, where, _, _ = TORQUE_DESIGNS[design]
    _, torque = simulate_lab(duration, fs=FS, h=H, disturbance_psd=noises["psd"],
                             ou_motor=noises["motor"], ou_torque=noises["torque"],
                             measured_disturbance=True, seed=seed,
                             lowpass_hz=10.0 if where == "before" else None)  # fmt: skip
    noise = TORQUE_SENSOR * np.random.default_rng(seed + 1000).standard_normal(torque.size)
    if where == "before":
        return torque + noise
    return sosfiltfilt(butter(4, 10.0, fs=FS, output="sos"), torque + noise)


def _torque_model(design: str) -> tuple[dict, dict]:
    """(truth, the model's recording keywords) of a torque design."""
    _, taus, where, sd_n2, sd_n3 = TORQUE_DESIGNS[design]
    truth = dict(LOOP, sd_n1=0.0, sd_n2=sd_n2, sd_n3=sd_n3, sd_sensor=TORQUE_SENSOR)
    rec = dict(noise_taus=taus, lowpass=LOWPASS, filter_rate=1 / H, channel="torque")
    if where == "after":  # the aliases of the torque's n3 fall as f^-2 only: fold far
        rec.update(filter_rate=FS, n_alias=40)
    return truth, rec


@pytest.mark.parametrize("design", TORQUE_DESIGNS)
def test_torque_spectrum_matches_a_fine_step_simulation(design):
    """Welch PSD of the RK4 oracle's torque, averaged over 8 x 300 s, against the model.

    The spectrum's sampling error is measured across the trials: each log-spaced band's
    mean ratio lies within 4 of its standard errors of 1 (and within 10 %).
    """
    truth, rec = _torque_model(design)
    n = 8
    pxx = []
    for i in range(n):
        f, p = welch(_torque_trial(design, 100 + i), fs=FS, nperseg=2000)
        pxx.append(p)
    ok = (f >= 0.1) & (f <= 20.0)
    model = sway_spectrum(truth, f[ok], FS, AVERAGE, **rec)
    ratio = np.array(pxx)[:, ok] / model  # (trials, frequencies)
    edges = np.geomspace(0.1, 20.0, 16)
    for lo, hi in zip(edges[:-1], edges[1:], strict=True):
        band = ratio[:, (f[ok] >= lo) & (f[ok] < hi)].mean(axis=1)  # per trial
        mean, se = band.mean(), band.std(ddof=1) / np.sqrt(n)
        assert abs(mean - 1) < 4 * se, (design, lo, hi, mean, se)
    # the test has power: T = m g h theta (the inertia dropped) misses by far above 1 Hz
    lean = sway_spectrum(dict(truth, sd_sensor=TORQUE_SENSOR / MGH), f[ok], FS, AVERAGE,
                         **dict(rec, channel="lean"))  # fmt: skip
    naive = np.array(pxx)[:, ok].mean(axis=0) / (MGH**2 * lean)
    assert np.max(np.abs(naive - 1)) > 1.0


@pytest.mark.parametrize("design", TORQUE_DESIGNS)
def test_fit_recovers_the_gains_from_torque(design):
    """fit_whittle on 5 x 300 s of the oracle's torque: tau and 1/wn known, the rest free.

    Every free gain and combination within 3 SEs of the truth, the SEs within 30 % of
    the Cramer-Rao bound at the truth (whittle_crlb on the torque channel).
    """
    truth, rec = _torque_model(design)
    fixed = {"tau": 0.08, "inv_omega_n": 0.1, "sd_n1": 0.0}
    if truth["sd_n2"] == 0:
        fixed["sd_n2"] = 0.0
    trials = [_torque_trial(design, 100 + i) for i in range(5)]
    fit = fit_whittle(trials, FS, AVERAGE, fixed=fixed, start=START, **rec)
    assert fit.converged
    free = [q for q in PARAMETERS if q not in fixed]
    bound = whittle_crlb(truth, FS, AVERAGE, [300.0] * 5, free=free, **rec)
    expect = dict(truth, **{"k+kp": 700.0, "b+kd": 205.0})
    _check_recovery(fit, expect, [*GAINS, "k+kp", "b+kd", "sd_n3", "sd_sensor"])
    for q in ("k+kp", "b+kd", "ki"):
        assert abs(fit.bound.se[q] / bound.se[q] - 1) < 0.3, (q, fit.bound.se[q], bound.se[q])


# ------------------------------------------------------------------ bad input


@pytest.mark.parametrize(
    "change, match",
    [
        (dict(body={"m": 60.0, "h": 0.9}), "body"),
        (dict(fixed={"gain": 1.0}), "fixed"),
        (dict(fixed={"tau": -0.1}), r"fixed\['tau'\]"),
        (dict(noise_taus=[1.0, 1.0]), "noise_taus"),
        (dict(lowpass={"cutoff_hz": 10.0, "poles": 4}), "lowpass"),
        (dict(start={"k": 1e6}), r"start\['k'\]"),
        (dict(n_starts=0), "n_starts"),
    ],
)
def test_fit_refuses_bad_input(change, match):
    kw = dict(thetas=[np.random.default_rng(0).standard_normal(1000) * 1e-3], fs=FS,
              body=AVERAGE, noise_taus=[0, 0, 0], n_starts=1)  # fmt: skip
    kw.update(change)
    with pytest.raises((ValueError, TypeError), match=match):
        fit_whittle(**kw)


@pytest.mark.parametrize(
    "change, match",
    [
        (dict(durations=[2.0]), "durations"),
        (dict(free=["k", "gain"]), "free"),
        (dict(free="k"), "free"),
        (dict(params=dict(WHITE, sd_n2=np.nan)), r"params\['sd_n2'\]"),
        (dict(free=["sd_n1"]), r"params\['sd_n1'\]"),  # 0: cannot be fitted as a log
        (dict(n_trials=0), "n_trials"),
    ],
)
def test_crlb_refuses_bad_input(change, match):
    kw = dict(params=WHITE, fs=FS, body=AVERAGE, durations=[60.0], free=["k"],
              noise_taus=[0, 0, 0])  # fmt: skip
    kw.update(change)
    with pytest.raises((ValueError, TypeError), match=match):
        whittle_crlb(**kw)


def _lean(n: int = 1000) -> np.ndarray:
    return 1e-3 * np.random.default_rng(0).standard_normal(n)


WHITTLE_KW = dict(fs=FS, body=AVERAGE, noise_taus=[0, 0, 0], n_starts=1)


@pytest.mark.bad_input(
    "library",
    "NaN or infinity in a trial given to `fit_whittle`, `fit_delayed_pid` or `pid_nms_regressors`",
    "`thetas[0] contains NaN or infinite values` (`theta …` for one trial's regressors)",
)
def test_nan_in_a_trial_is_refused_naming_it():
    from quietstance.identification.controller import fit_delayed_pid, pid_nms_regressors

    bad = _lean(6000)
    bad[7] = np.nan
    with pytest.raises(ValueError, match=r"thetas\[1\] contains NaN or infinite"):
        fit_whittle([_lean(), bad], **WHITTLE_KW)
    with pytest.raises(ValueError, match=r"thetas\[0\] contains NaN or infinite"):
        fit_whittle([np.r_[np.inf, _lean()]], **WHITTLE_KW, channel="torque")
    with pytest.raises(ValueError, match=r"thetas\[0\] contains NaN or infinite"):
        fit_delayed_pid([bad], [_lean(6000)], FS, 0.08, 0.1)
    with pytest.raises(ValueError, match=r"torques\[0\] contains NaN or infinite"):
        fit_delayed_pid([_lean(6000)], [bad], FS, 0.08, 0.1)
    with pytest.raises(ValueError, match=r"theta contains NaN or infinite"):
        pid_nms_regressors(bad, FS, 0.08, 0.1)


@pytest.mark.bad_input(
    "library",
    "A trial too short: under 5 s (`MIN_DURATION`) for `fit_whittle` and `whittle_crlb`'s "
    "`durations`; for `fit_delayed_pid` no longer than discard_s fs + τ fs + 3 (or the "
    "longest instrument lag + 1) and 10 rows; for `pid_nms_regressors` no longer than "
    "τ fs + 3",
    "`thetas[0] has 400 samples (4 s at 100 Hz); fit_whittle needs at least 500 "
    "(MIN_DURATION = 5 s: …)`; `thetas[0] has 121 samples; fit_delayed_pid needs more than "
    "121: discard_s fs = 100, tau fs = 8 and 3 (…), then 10 rows`; `theta has 11 samples; "
    "the regressors need more than tau fs + 3 = 11 (…): no row would be valid`",
)
def test_a_trial_too_short_is_refused_saying_what_it_needs():
    from quietstance.identification.controller import fit_delayed_pid, pid_nms_regressors

    with pytest.raises(ValueError, match=r"thetas\[1\] has 400 samples \(4 s at 100 Hz\); "
                       r"fit_whittle needs at least 500 \(MIN_DURATION = 5 s"):  # fmt: skip
        fit_whittle([_lean(), _lean(400)], **WHITTLE_KW)
    with pytest.raises(ValueError, match="durations must be >= 5"):
        whittle_crlb(WHITE, FS, AVERAGE, [60.0, 4.0], free=["k"], noise_taus=[0, 0, 0])
    fit_whittle([_lean(500)], **WHITTLE_KW, fixed={k: v for k, v in WHITE.items() if k[:2] != "sd"})
    lean = _lean(121)
    with pytest.raises(ValueError, match=r"thetas\[0\] has 121 samples; fit_delayed_pid needs "
                       r"more than 121: discard_s fs = 100, tau fs = 8 and 3"):  # fmt: skip
        fit_delayed_pid([lean], [lean], FS, 0.08, 0.1)
    fit_delayed_pid([_lean(122)], [_lean(122)], FS, 0.08, 0.1)  # the shortest it takes
    with pytest.raises(ValueError, match=r"more than 24: the longest instrument lag \+ 1 = 14"):
        fit_delayed_pid([lean[:24]], [lean[:24]], FS, 0.08, 0.1, discard_s=0.0)
    with pytest.raises(ValueError, match=r"theta has 11 samples; the regressors need more than "
                       r"tau fs \+ 3 = 11"):  # fmt: skip
        pid_nms_regressors(lean[:11], FS, 0.08, 0.1)
    assert pid_nms_regressors(lean[:12], FS, 0.08, 0.1).shape == (12, 5)


@pytest.mark.bad_input(
    "library",
    "A delay τ of no whole number of samples (0.085 s at 100 Hz) given to the regressions "
    "(`fit_delayed_pid`, `pid_nms_regressors`)",
    "`the delay tau = 0.085 s must be a whole number (>= 1) of samples at 100.0 Hz`; "
    "`fit_whittle` needs none (its delay is exact) and fits with it",
)
def test_a_delay_of_no_whole_samples_is_refused_by_the_regressions_only():
    from quietstance.identification.controller import fit_delayed_pid, pid_nms_regressors

    lean = _lean(6000)
    message = r"the delay tau = 0.085 s must be a whole number \(>= 1\) of samples at 100.0 Hz"
    with pytest.raises(ValueError, match=message):
        fit_delayed_pid([lean], [lean], FS, 0.085, 0.1)
    with pytest.raises(ValueError, match=message):
        pid_nms_regressors(lean, FS, 0.085, 0.1)
    fixed = {k: v for k, v in WHITE.items() if k[:2] != "sd"} | {"tau": 0.085}
    fit = fit_whittle([lean], **WHITTLE_KW, fixed=fixed)
    assert fit.estimates["tau"] == 0.085


@pytest.mark.bad_input(
    "library",
    "A body with m g h <= 0 (h = 0 or negative: no inverted pendulum) given to "
    "`fit_whittle`, `whittle_crlb` or `sway_spectrum`",
    "`body must have m g h > 0 (an inverted pendulum); got m g h = 0`",
)
def test_a_body_with_no_positive_mgh_is_refused():
    flat = {"m": 60.0, "h": 0.0, "inertia": 55.0}
    message = r"body must have m g h > 0 \(an inverted pendulum\); got m g h = 0"
    with pytest.raises(ValueError, match=message):
        fit_whittle([_lean()], **dict(WHITTLE_KW, body=flat))
    with pytest.raises(ValueError, match=message):
        whittle_crlb(WHITE, FS, flat, [60.0], free=["k"], noise_taus=[0, 0, 0])
    with pytest.raises(ValueError, match="m g h > 0.*got m g h = -"):
        sway_spectrum(WHITE, [1.0], FS, dict(flat, h=-0.9), noise_taus=[0, 0, 0])


@pytest.mark.bad_input(
    "library",
    "No sway: a constant trial given to `fit_whittle` or `fit_delayed_pid`",
    "`thetas[0] is constant: no sway to fit`; `the design is singular: no sway to identify "
    "the controller from`",
)
def test_a_constant_trial_is_refused_as_no_sway():
    from quietstance.identification.controller import fit_delayed_pid

    with pytest.raises(ValueError, match=r"thetas\[1\] is constant: no sway to fit"):
        fit_whittle([_lean(), np.full(1000, 0.01)], **WHITTLE_KW)
    with pytest.raises(ValueError, match=r"thetas\[0\] is constant"):
        fit_whittle([np.full(1000, 5.0)], **WHITTLE_KW, channel="torque")
    with pytest.raises(ValueError, match="the design is singular: no sway"):
        fit_delayed_pid([np.full(6000, 0.01)], [_lean(6000)], FS, 0.08, 0.1)


@pytest.mark.bad_input(
    "library",
    "An unknown channel (`channel='cop'`, or not a string) given to `fit_whittle`, "
    "`whittle_crlb` or `sway_spectrum`",
    "`channel must be one of ['lean', 'torque']; got 'cop'` (a `TypeError` for a "
    "non-string); a COP is given as the torque m g COP with `channel='torque'`",
)
def test_an_unknown_channel_is_refused():
    message = r"channel must be one of \['lean', 'torque'\]; got 'cop'"
    with pytest.raises(ValueError, match=message):
        fit_whittle([_lean()], **WHITTLE_KW, channel="cop")
    with pytest.raises(ValueError, match=r"channel must be one of .*; got 'Torque'"):
        whittle_crlb(WHITE, FS, AVERAGE, [60.0], free=["k"], noise_taus=[0, 0, 0],
                     channel="Torque")  # fmt: skip
    with pytest.raises(TypeError, match=r"channel must be one of .* \(a str\); got 1"):
        sway_spectrum(WHITE, [1.0], FS, AVERAGE, noise_taus=[0, 0, 0], channel=1)


def test_spectrum_refuses_bad_input():
    with pytest.raises(ValueError, match="f"):
        sway_spectrum(WHITE, [0.0, 1.0], FS, AVERAGE, noise_taus=[0, 0, 0])
    with pytest.raises(ValueError, match="params"):
        sway_spectrum({"k": 1.0}, [1.0], FS, AVERAGE, noise_taus=[0, 0, 0])


def test_a_noise_the_spectrum_does_not_feel_raises_the_structured_singular_error():
    """A free SD of 1e-200 (its power underflows to 0): the information's column is zero,
    and the error carries the free and the flat parameters, so callers catch the type
    (and hold the flat ones), not a message."""
    p = dict(WHITE, sd_n1=1e-200, sd_n2=4.5, sd_n3=0.2)
    body = {"m": 59.2, "h": 0.846, "inertia": 55.2}
    with pytest.raises(SingularInformationError, match=r"does not depend on .*\['sd_n1'\]") as e:
        whittle_crlb(p, FS, body, [60.0], free=["k", "sd_n1"], noise_taus=[100.0, 100.0, 0.25])
    assert isinstance(e.value, ValueError)
    assert e.value.free == ("k", "sd_n1") and e.value.flat == ("sd_n1",)
