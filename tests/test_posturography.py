"""The shared differentiator on sinusoids and noise; RMS; the statistics wrappers."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from scipy import stats as sps

from quietstance.posturography import Differentiator, DifferentiatorState, rms
from quietstance.rng import make_rng
from quietstance.stats import (
    contributions,
    correlations,
    dominance_order,
    friedman,
    pairwise_wilcoxon,
)


@pytest.mark.parametrize("freq", [0.05, 0.1, 0.3, 1.0, 2.0])
def test_differentiator_recovers_sinusoid_amplitude_across_the_sway_band(freq):
    fs, amplitude = 1000.0, 3.0
    cycles = max(4, int(np.ceil(20 * freq)))
    t = np.arange(0, (cycles + 2) / freq, 1 / fs)
    x = amplitude * np.sin(2 * np.pi * freq * t)
    d = Differentiator()(x, fs)
    steady = d[int(fs / freq) :][: int(cycles * fs / freq)]  # whole cycles after one
    expected = amplitude * 2 * np.pi * freq / np.sqrt(2)
    assert rms(steady) == pytest.approx(expected, rel=0.005)
    # and the documented magnitude response says the same
    assert Differentiator().magnitude(freq, fs) == pytest.approx(2 * np.pi * freq, rel=0.005)


def test_differentiator_attenuates_above_the_cutoff():
    fs = 1000.0
    d = Differentiator(cutoff_hz=10.0)
    gain = d.magnitude(np.array([10.0, 40.0]), fs) / (2 * np.pi * np.array([10.0, 40.0]))
    assert gain[0] == pytest.approx(1 / np.sqrt(2), rel=0.01)
    assert gain[1] < 0.005


def test_streaming_equals_offline_and_constant_offset_has_no_transient():
    x = make_rng(3, "diff").standard_normal((2, 3000)) + 5.0
    d = Differentiator()
    offline = d(x, 1000.0)
    state = DifferentiatorState(d, 1000.0, x[:, 0])
    streamed = np.concatenate([state.step(x[:, :700]), state.step(x[:, 700:])], axis=1)
    np.testing.assert_allclose(streamed, offline, rtol=1e-12, atol=1e-12)
    flat = d(np.full(500, 7.0), 1000.0)
    np.testing.assert_allclose(flat, 0.0, atol=1e-9)


def test_derivative_rms_of_noise_does_not_depend_on_the_sampling_rate():
    # an OU process sampled at 1 kHz and, exactly, at 2 kHz (same path at odd samples)
    fs, tc, n = 2000.0, 0.025, 400_000
    a = np.exp(-1 / (fs * tc))
    xi = make_rng(4, "ou").standard_normal(n)
    x = np.empty(n)
    x[0] = xi[0]
    for k in range(1, n):
        x[k] = a * x[k - 1] + np.sqrt(1 - a * a) * xi[k]
    fine = rms(Differentiator()(x, fs)[2000:])
    coarse = rms(Differentiator()(x[::2], fs / 2)[1000:])
    assert coarse == pytest.approx(fine, rel=0.02)


def test_zero_phase_form_has_the_same_magnitude_and_no_delay():
    fs, f = 1000.0, 1.5
    t = np.arange(0, 20, 1 / fs)
    x = np.sin(2 * np.pi * f * t)
    d = Differentiator()
    zp = d.zero_phase(x, fs)
    exact = 2 * np.pi * f * np.cos(2 * np.pi * f * t)
    inner = slice(2000, -2000)
    np.testing.assert_allclose(
        zp[inner], exact[inner] * d.magnitude(f, fs) / (2 * np.pi * f), atol=2e-3 * exact.max()
    )
    noise = make_rng(8, "zp").standard_normal(200_000)
    assert rms(d.zero_phase(noise, fs)[5000:-5000]) == pytest.approx(
        rms(d(noise, fs)[5000:-5000]), rel=0.01
    )


def test_bad_cutoff_is_refused():
    with pytest.raises(ValueError, match="Nyquist"):
        Differentiator(cutoff_hz=600.0)(np.zeros(10), 1000.0)


def _terms(seed=1, n=60):
    rng = make_rng(seed, "terms")
    base = rng.uniform(1, 2, n)
    return pd.DataFrame(
        {
            "Kd": 5 * base + rng.normal(0, 0.2, n),
            "K": 3 * base,
            "Ki": 2 * base + rng.normal(0, 0.2, n),
            "B": 0.5 * base,
        }
    )


def test_correlations_match_numpy():
    df = _terms()
    out = correlations(df, [("a", "Kd", "K")]).iloc[0]
    assert out["r"] == pytest.approx(np.corrcoef(df["Kd"], df["K"])[0, 1], rel=1e-12)
    assert out["r_ci_low"] < out["r"] < out["r_ci_high"]


def test_friedman_matches_the_rank_formula():
    df = _terms()
    ranks = df.rank(axis=1).to_numpy()
    n, k = ranks.shape
    chi2 = 12 * n / (k * (k + 1)) * np.sum((ranks.mean(axis=0) - (k + 1) / 2) ** 2)
    res = friedman(df)
    assert res["statistic"] == pytest.approx(chi2, rel=1e-10)
    assert res["p"] == pytest.approx(sps.chi2.sf(chi2, k - 1), rel=1e-8)


def test_wilcoxon_bonferroni_and_order():
    df = _terms()
    pairs = pairwise_wilcoxon(df, 0.05)
    assert len(pairs) == 6
    np.testing.assert_allclose(pairs["p_bonferroni"], np.minimum(1, 6 * pairs["p_raw"]))
    order, strict, top = dominance_order(df, pairs)
    assert order == ["Kd", "K", "Ki", "B"] and strict and top
    # two indistinguishable columns break strictness
    noise = make_rng(5, "x").normal(0, 0.01, len(df))
    twin = df.assign(K2=df["K"] * (1 + noise))
    order2, strict2, top2 = dominance_order(twin, pairwise_wilcoxon(twin, 0.05))
    assert not strict2 and top2  # K and K2 tie below Kd: Kd still dominates
    rival = df.assign(Kd2=df["Kd"] * (1 + noise))
    _, _, top3 = dominance_order(rival, pairwise_wilcoxon(rival, 0.05))
    assert not top3  # Kd has a twin: it does not dominate


def test_contributions_are_ratios():
    df = pd.DataFrame({"a": [1.0, 2.0], "total": [4.0, 4.0]})
    np.testing.assert_allclose(contributions(df, {"A": "a"}, "total")["A"], [0.25, 0.5])
