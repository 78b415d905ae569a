"""The batched simulator against the frequency-domain prediction, itself at half the
step, itself in other batches, and the linear decomposition of the torque."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from scipy.signal import butter, lfilter, sosfilt, sosfiltfilt

from quietstance.models.pendulum_loop import LoopGains, closed_loop_noise_responses
from quietstance.posturography import Differentiator
from quietstance.rng import make_rng
from quietstance.simulation import (
    QUANTITIES,
    SOURCES,
    BatchSystems,
    lab_record,
    mix_rms,
    noise_settings,
    ou_from_innovations,
    ou_innovations,
    run_plan,
    simulate_batch,
    simulation_plan,
)
from quietstance.simulation.kernel import CHUNK, discretised_loop
from quietstance.simulation.recording import record_batch

CONFIGS = [  # accepted configurations of the Appendix 2 grid
    {
        "h": 0.846,
        "m": 59.2,
        "inertia": 55.2,
        "kp": 100,
        "ki": 100,
        "kd": 200,
        "k": 600,
        "inv_omega_n": 0.1,
    },
    {
        "h": 0.896,
        "m": 68.8,
        "inertia": 69.0,
        "kp": 0,
        "ki": 0,
        "kd": 300,
        "k": 900,
        "inv_omega_n": 0.1,
    },
    {
        "h": 0.797,
        "m": 49.6,
        "inertia": 41.3,
        "kp": 100,
        "ki": 300,
        "kd": 200,
        "k": 400,
        "inv_omega_n": 0.1,
    },
]
TAUS = np.array([5.0, 5.0, 0.025])


def _systems(configs, copies=1, derivative_n=np.inf):
    rows = [c for c in configs for _ in range(copies)]
    n = len(rows)
    return BatchSystems(
        **{
            k: np.array([r[k] for r in rows], float)
            for k in ("h", "m", "inertia", "kp", "ki", "kd", "k", "inv_omega_n")
        },
        b=np.full(n, 5.0),
        tau=np.full(n, 0.08),
        derivative_n=np.full(n, derivative_n),
    )


def _predicted_variance(cfg, source, quantity, tc, window, derivative_n=np.inf):
    """E[mean-removed variance over the window] from the exact closed-loop response."""
    g = LoopGains(
        kp=cfg["kp"],
        ki=cfg["ki"],
        kd=cfg["kd"],
        k=cfg["k"],
        b=5.0,
        tau=0.08,
        inv_omega_n=cfg["inv_omega_n"],
        mgh=cfg["m"] * 9.81 * cfg["h"],
        inertia=cfg["inertia"],
        derivative_n=derivative_n,
    )
    w = np.linspace(1e-5, 600.0, 600_001)
    h = closed_loop_noise_responses(g, 1j * w)
    key, scale = {"com": ("theta", cfg["h"]), "cop": ("torque", 1 / (cfg["m"] * 9.81))}[quantity]
    spectrum = 2 * tc / (1 + (w * tc) ** 2)  # unit-variance OU, two-sided, per rad/s
    window_factor = 1 - np.sinc(w * window / (2 * np.pi)) ** 2  # mean removal
    return (
        np.trapezoid(np.abs(h[f"{key}_{source}"]) ** 2 * spectrum * window_factor, w)
        / np.pi
        * scale**2
    )


@pytest.mark.parametrize(
    ("index", "derivative_n"), [(0, np.inf), (1, np.inf), (2, np.inf), (0, 100.0)]
)
def test_com_and_cop_rms_match_the_frequency_domain_prediction(index, derivative_n):
    cfg = CONFIGS[index]
    copies, duration = 48, 150.0
    res = simulate_batch(
        _systems([cfg], copies, derivative_n),
        np.tile(TAUS, (copies, 1)),
        keys=[(index, i) for i in range(copies)],
        stream="masani2014_sim",
        seed=5,
        dt=0.001,
        duration=duration,
        transient=20.0,
        differentiator=Differentiator(),
    )
    for quantity in ("com", "cop"):
        q = list(QUANTITIES).index(quantity)
        for si, source in enumerate(SOURCES):
            simulated = res.cov[:, q, si, si].mean()
            predicted = _predicted_variance(cfg, source, quantity, TAUS[si], duration, derivative_n)
            assert np.sqrt(simulated / predicted) == pytest.approx(1.0, abs=0.05), (
                quantity,
                source,
            )


def test_long_time_constants_match_the_prediction_with_the_window_correction():
    # the middle noise setting of Appendix 2: n1, n2 with tc = 100 s (far from stationary
    # averages over 150 s) and n3 with 0.25 s; many runs and the exact expectation of the
    # mean-removed variance over the window
    cfg, copies, duration = CONFIGS[0], 256, 150.0
    taus = np.array([100.0, 100.0, 0.25])
    res = simulate_batch(
        _systems([cfg], copies),
        np.tile(taus, (copies, 1)),
        keys=[(99, i) for i in range(copies)],
        stream="masani2014_sim",
        seed=6,
        dt=0.001,
        duration=duration,
        transient=20.0,
        differentiator=Differentiator(),
    )
    for quantity in ("com", "cop"):
        q = list(QUANTITIES).index(quantity)
        for si, source in enumerate(SOURCES):
            runs = res.cov[:, q, si, si]
            rel_se = runs.std(ddof=1) / np.sqrt(copies) / runs.mean()
            assert rel_se < 0.05  # the sampling error of the variance (2.5 % in RMS)
            predicted = _predicted_variance(cfg, source, quantity, taus[si], duration)
            assert np.sqrt(runs.mean() / predicted) == pytest.approx(1.0, abs=0.05), (
                quantity,
                source,
            )


def test_rms_values_do_not_depend_on_the_time_step():
    # the same noise paths at 0.5 ms and, subsampled, at 1 ms (an exact OU path at 1 ms)
    cfg = CONFIGS[0]
    copies, duration, transient = 4, 150.0, 20.0
    n_fine = int((duration + transient) / 0.0005)
    fine, coarse = [], []
    for i in range(copies):
        xi = make_rng(9, "dt", i).standard_normal((n_fine + 2, 3))
        values = np.empty_like(xi)
        a = np.exp(-0.0005 / TAUS)
        for s in range(3):
            values[:, s], _ = lfilter(
                [np.sqrt(1 - a[s] ** 2)],
                [1, -a[s]],
                xi[:, s],
                zi=[a[s] * xi[0, s] / np.sqrt(1 - a[s] ** 2)],
            )
        fine.append(values[1:])
        coarse.append(values[::2][: n_fine // 2 + 1])
    results = []
    for dt, noise in ((0.0005, fine), (0.001, coarse)):
        results.append(
            simulate_batch(
                _systems([cfg], copies),
                noise_values=noise,
                dt=dt,
                duration=duration,
                transient=transient,
                differentiator=Differentiator(),
            )
        )
    diag = [r.cov[:, :, [0, 1, 2], [0, 1, 2]] for r in results]  # (copies, Q, 3)
    ratio = np.sqrt(diag[1].mean(axis=0) / diag[0].mean(axis=0))
    for qi, q in enumerate(QUANTITIES):
        for si, s in enumerate(SOURCES):
            if diag[0][:, qi, si].mean() == 0:
                continue
            assert ratio[qi, si] == pytest.approx(1.0, abs=0.02), (q, s)


def test_a_result_depends_only_on_its_simulation_identity():
    systems = _systems(CONFIGS)
    keys = [(1,), (2,), (3,)]
    whole = simulate_batch(
        systems,
        np.tile(TAUS, (3, 1)),
        keys=keys,
        seed=4,
        dt=0.001,
        duration=5.0,
        transient=1.0,
        differentiator=Differentiator(),
    )
    for i in range(3):
        one = simulate_batch(
            systems.take(np.array([i])),
            TAUS[None],
            keys=[keys[i]],
            seed=4,
            dt=0.001,
            duration=5.0,
            transient=1.0,
            differentiator=Differentiator(),
        )
        np.testing.assert_array_equal(one.cov[0], whole.cov[i])


def test_a_source_left_out_costs_nothing_and_changes_no_other():
    """The three paths are independent: simulating n3 alone gives exactly the n3
    responses of the full run, and zeros for the others."""
    kwargs = dict(
        keys=[(7, 0), (7, 1)],
        stream="masani2014_sim",
        seed=8,
        dt=0.001,
        duration=20.0,
        transient=5.0,
        differentiator=Differentiator(),
        example_systems=[0, 1],
        example_window=5.0,
    )
    systems, taus = _systems([CONFIGS[0]], 2), np.tile(TAUS, (2, 1))
    full = simulate_batch(systems, taus, **kwargs)
    alone = simulate_batch(systems, taus, sources=[False, False, True], **kwargs)
    np.testing.assert_array_equal(alone.cov[:, :, 2, 2], full.cov[:, :, 2, 2])
    np.testing.assert_array_equal(alone.examples[1][:, 2], full.examples[1][:, 2])
    assert not alone.examples[1][:, :2].any() and not alone.cov[:, :, :2, :].any()
    with pytest.raises(ValueError, match="three booleans"):
        simulate_batch(systems, taus, sources=[True, False], **kwargs)


def test_without_rates_cop_and_com_are_the_same_bits_and_the_rest_is_nan():
    """rates=False skips the differentiator: COP and COM (which never pass through it)
    are bit-identical to the full run's; every rate quantity is NaN, not a silent 0."""
    kwargs = dict(
        keys=[(3, 0), (3, 1)],
        stream="masani2014_sim",
        seed=2,
        dt=0.01,
        duration=30.0,
        transient=5.0,
        example_systems=[0, 1],
        example_window=30.0,
    )
    systems, taus = _systems(CONFIGS[:2]), np.tile(TAUS, (2, 1))
    full = simulate_batch(systems, taus, differentiator=Differentiator(cutoff_hz=4.0), **kwargs)
    raw = simulate_batch(systems, taus, differentiator=None, rates=False, **kwargs)
    for q in ("cop", "com"):
        i = list(QUANTITIES).index(q)
        np.testing.assert_array_equal(raw.cov[:, i], full.cov[:, i])
        np.testing.assert_array_equal(raw.examples[1][i], full.examples[1][i])
    assert np.isnan(raw.cov[:, 2:]).all() and np.isnan(raw.examples[0][2:]).all()
    with pytest.raises(ValueError, match="differentiator"):
        simulate_batch(systems, taus, differentiator=None, **kwargs)
    with pytest.raises(ValueError, match="rates must be True or False"):
        simulate_batch(systems, taus, differentiator=None, rates="False", **kwargs)


def _reference_cop_com(cfg, xi, *, dt, delay, n_transient, stride, n_ex):
    """COP and COM of the three unit paths, step by step in plain Python floats.

    The kernel's recursion written out directly: one path after another over every
    step, x <- Phi x + Gamma [u, n] with the delayed command u = (P + I) + D of ``delay``
    steps before, for noise values given as they are (no OU recursion).
    """
    mgh = cfg["m"] * 9.81 * cfg["h"]
    phi, gam = discretised_loop(
        *(np.full(1, v) for v in (cfg["inv_omega_n"], mgh, cfg["k"], 5.0, cfg["inertia"])),
        None,
        dt,
    )
    phi, gam = phi[0].tolist(), gam[0].tolist()
    out = np.zeros((2, 3, n_ex))
    for s in range(3):
        x, ring, prev = [0.0] * 5, [0.0] * delay, xi[0, s]
        for step in range(xi.shape[0] - 1):
            nv = xi[step + 1, s]
            n1, n1p, n3 = (nv, prev, 0.0) if s == 0 else (0.0, 0.0, nv if s == 2 else 0.0)
            prev = nv
            theta, omega = x[0], x[1]
            e = theta + n1
            u = ring[step % delay]
            ring[step % delay] = (
                cfg["kp"] * e + cfg["ki"] * x[2] + cfg["kd"] * (omega + (n1 - n1p) * (1.0 / dt))
            )
            torque = x[3] + cfg["k"] * theta + 5.0 * omega + n3
            new = []
            for i in range(5):
                acc = gam[i][0] * u + gam[i][1 + s] * nv
                for j in range(5):
                    acc += phi[i][j] * x[j]
                new.append(acc)
            x = new
            idx = step - n_transient
            if idx >= 0 and idx % stride == 0 and idx // stride < n_ex:
                out[0, s, idx // stride] = torque / (cfg["m"] * 9.81)
                out[1, s, idx // stride] = cfg["h"] * theta
    return out


def test_the_kernel_is_its_recursion_step_by_step_across_its_chunks():
    """The kernel runs each path over chunks of steps with its state in registers: its
    series are those of the plain step-by-step recursion, bit for bit, over several
    chunks with the transient and the kept samples off the chunk boundaries; its
    covariances are those of the series (summed in another order, so to rounding)."""
    dt, delay, n_transient, stride = 0.001, 80, CHUNK // 2 + 3, 3
    n_steps = 2 * CHUNK + 357
    xi = make_rng(4, "chunks").standard_normal((n_steps + 1, 3))
    n_ex = (n_steps - n_transient) // stride - 5  # not to the end
    kwargs = dict(
        noise_values=[xi],
        dt=dt,
        duration=(n_steps - n_transient) * dt,
        transient=n_transient * dt,
        example_systems=[0],
        example_window=n_ex * stride * dt,
        example_stride=stride,
    )
    expected = _reference_cop_com(
        CONFIGS[0], xi, dt=dt, delay=delay, n_transient=n_transient, stride=stride, n_ex=n_ex
    )
    for rates in (False, True):
        run = simulate_batch(
            _systems(CONFIGS[:1]),
            differentiator=Differentiator() if rates else None,
            rates=rates,
            **kwargs,
        )
        np.testing.assert_array_equal(run.examples[0][:2], expected)
    whole = dict(example_stride=1, example_window=(n_steps - n_transient) * dt)
    every = simulate_batch(
        _systems(CONFIGS[:1]), differentiator=None, rates=False, **(kwargs | whole)
    )
    for q in (0, 1):
        series = every.examples[0][q]
        np.testing.assert_allclose(every.cov[0, q], np.cov(series, bias=True), rtol=1e-9)


def test_a_recording_skips_the_covariances_and_keeps_only_its_series_bit_for_bit():
    """covariances=False and example_quantities change no value of the series kept."""
    kwargs = dict(
        keys=[(5, 0), (5, 1)],
        stream="masani2014_sim",
        seed=3,
        dt=0.001,
        duration=4.0,
        transient=1.0,
        example_systems=[1],
        example_window=4.0,
    )
    systems, taus = _systems(CONFIGS[1:], derivative_n=40.0), np.tile(TAUS, (2, 1))
    full = simulate_batch(systems, taus, differentiator=Differentiator(), **kwargs)
    raw = simulate_batch(
        systems,
        taus,
        differentiator=None,
        rates=False,
        covariances=False,
        example_quantities=["com", "cop"],
        **kwargs,
    )
    assert raw.cov is None and list(raw.examples) == [1]
    assert raw.examples[1].shape == (2, 3, 4000)
    names = list(QUANTITIES)
    np.testing.assert_array_equal(raw.examples[1][0], full.examples[1][names.index("com")])
    np.testing.assert_array_equal(raw.examples[1][1], full.examples[1][names.index("cop")])
    rates = simulate_batch(
        systems,
        taus,
        differentiator=None,
        rates=False,
        example_quantities=["cop_vel", "com"],
        **kwargs,
    )
    assert np.isnan(rates.examples[1][0]).all()  # a rate not simulated is NaN, not 0
    np.testing.assert_array_equal(rates.examples[1][1], full.examples[1][names.index("com")])
    np.testing.assert_array_equal(rates.cov[:, :2], full.cov[:, :2])
    assert np.isnan(rates.cov[:, 2:]).all()


@pytest.mark.parametrize("derivative_n", [np.inf, 40.0], ids=["ideal-D", "filtered-D"])
def test_a_recording_is_the_paths_summed_at_their_amplitudes(derivative_n):
    """record_batch's one pass is simulate_batch's three unit paths, each scaled by its
    amplitude and summed (linearity), to rounding: a source of amplitude 0 drops out, and
    a system with other gains under the same key (a variant, its draws kept) too."""
    kwargs = dict(stream="masani2014_sim", seed=3, dt=0.001, duration=6.0, transient=1.0)
    systems, taus = _systems(CONFIGS, derivative_n=derivative_n), np.tile(TAUS, (3, 1))
    amplitudes = np.array([[0.004, 3.0, 0.5], [0.0, 0.0, 15.0], [0.002, 0.0, 0.2]])
    keys = [(5, 0), (5, 1), (6, 0)]
    paths = simulate_batch(systems, taus, keys=keys, differentiator=None, rates=False,
                           covariances=False, example_systems=[0, 1, 2], example_window=6.0,
                           example_quantities=["com", "cop"], **kwargs)  # fmt: skip
    theta, torque = record_batch(systems, taus, amplitudes, keys=keys, **kwargs)
    assert theta.shape == torque.shape == (3, 6000)
    for b, cfg in enumerate(CONFIGS):
        com, cop = amplitudes[b] @ paths.examples[b][0], amplitudes[b] @ paths.examples[b][1]
        np.testing.assert_allclose(theta[b] * cfg["h"], com, rtol=0,
                                   atol=1e-12 * np.ptp(com))  # fmt: skip
        np.testing.assert_allclose(torque[b] / (cfg["m"] * 9.81), cop, rtol=0,
                                   atol=1e-12 * np.ptp(cop))  # fmt: skip
    # the first system again with other gains, under the first key: its draws are reused
    variant = _systems([dict(CONFIGS[0], k=750.0, kp=50.0)], derivative_n=derivative_n)
    again = simulate_batch(variant, taus[:1], keys=keys[:1], differentiator=None, rates=False,
                           covariances=False, example_systems=[0], example_window=6.0,
                           example_quantities=["com"], **kwargs)  # fmt: skip
    theta_v, _ = record_batch(variant, taus[:1], amplitudes[:1], keys=keys[:1], **kwargs)
    com_v = amplitudes[0] @ again.examples[0][0]
    np.testing.assert_allclose(theta_v[0] * CONFIGS[0]["h"], com_v, rtol=0,
                               atol=1e-12 * np.ptp(com_v))  # fmt: skip
    assert np.abs(theta_v[0] - theta[0]).max() > 1e-3 * np.ptp(theta[0])  # other gains


@pytest.mark.parametrize("derivative_n", [np.inf, 100.0], ids=["ideal-D", "filtered-D"])
def test_a_recordings_rms_matches_the_frequency_domain_prediction(derivative_n):
    """record_batch against the loop's exact closed-loop responses (not a simulation):
    the sources are independent, so a recording's variance is sum_i a_i^2 times each unit
    source's, integrated over its spectrum with the window's mean removal."""
    cfg, copies, duration = CONFIGS[0], 40, 150.0
    amplitudes = np.array([0.004, 3.0, 0.5])
    theta, torque = record_batch(_systems([cfg], copies, derivative_n), np.tile(TAUS, (copies, 1)),
                                 np.tile(amplitudes, (copies, 1)),
                                 keys=[(7, i) for i in range(copies)], stream="masani2014_sim",
                                 seed=5, dt=0.001, duration=duration, transient=20.0)  # fmt: skip
    recorded = {"com": theta * cfg["h"], "cop": torque / (cfg["m"] * 9.81)}
    for quantity, series in recorded.items():
        simulated = series.var(axis=1).mean()
        predicted = sum(
            a**2 * _predicted_variance(cfg, source, quantity, TAUS[i], duration, derivative_n)
            for i, (a, source) in enumerate(zip(amplitudes, SOURCES, strict=True))
        )
        assert np.sqrt(simulated / predicted) == pytest.approx(1.0, abs=0.05), quantity


@pytest.mark.bad_input(
    "library",
    "`record_batch`'s `amplitudes` negative, NaN or not one row of three per system",
    "`ValueError` naming `amplitudes` and the shape or range expected",
)
@pytest.mark.parametrize(
    ("amplitudes", "message"),
    [
        (np.array([[0.004, -3.0, 0.5]]), "amplitudes"),
        (np.array([[0.004, np.nan, 0.5]]), "amplitudes"),
        (np.array([[0.004, 3.0]]), r"amplitudes must have shape \(1, 3\)"),
        (np.array([[0.004, 3.0, 0.5]] * 2), r"amplitudes must have shape \(1, 3\)"),
    ],
    ids=["negative", "nan", "two-sources", "two-rows"],
)
def test_bad_recording_amplitudes_are_refused(amplitudes, message):
    with pytest.raises(ValueError, match=message):
        record_batch(_systems(CONFIGS[:1]), TAUS[None, :], amplitudes, keys=[(0,)], dt=0.001,
                     duration=1.0, transient=0.1)  # fmt: skip


@pytest.mark.bad_input(
    "library",
    "`simulate_batch`'s `example_quantities` as a bare string (`'cop'`), with an unknown, "
    "repeated or no name, or a `covariances` that is not a bool",
    "`ValueError` naming it: `example_quantities must name distinct quantities among […]`, "
    "`covariances must be True or False`",
)
@pytest.mark.parametrize(
    ("given", "message"),
    [
        (dict(example_quantities="cop"), "example_quantities must be a sequence"),
        (dict(example_quantities=["cop", "lean"]), "example_quantities must name distinct"),
        (dict(example_quantities=["cop", "cop"]), "example_quantities must name distinct"),
        (dict(example_quantities=[]), "example_quantities must name distinct"),
        (dict(covariances="no"), "covariances must be True or False"),
    ],
    ids=["bare-string", "unknown", "repeated", "empty", "covariances"],
)
def test_bad_example_quantities_and_covariances_are_refused(given, message):
    with pytest.raises(ValueError, match=message):
        simulate_batch(
            _systems(CONFIGS[:1]),
            TAUS[None],
            keys=[(1,)],
            dt=0.001,
            duration=0.5,
            transient=0.0,
            differentiator=Differentiator(),
            **given,
        )


def test_the_lab_filter_is_scipys_sosfiltfilt_and_sosfilt_bit_for_bit():
    """lab_record's compiled filter against SciPy's, the peer library: every order,
    rate, stride and shape gives SciPy's filtered values at every stride-th step."""
    rng = make_rng(6, "lab")
    for case in range(24):
        dt = (0.001, 0.0005, 0.002)[case % 3]
        stride = int(rng.integers(1, 12))
        fs, order = 1.0 / (dt * stride), int(rng.integers(1, 7))
        cutoff = fs / 2 * rng.uniform(0.05, 0.95)
        n = int(rng.integers(60, 3000))
        shape = ((n,), (3, n), (2, 3, n))[case % 3]
        x = np.cumsum(rng.standard_normal(shape), axis=-1) * 10.0 ** rng.uniform(-6, 3)
        sos = butter(order, cutoff, fs=1.0 / dt, output="sos")
        for zero_phase in (True, False):
            if zero_phase and n <= 3 * (2 * len(sos) + 1):
                continue
            ours = lab_record(x, dt, fs, cutoff_hz=cutoff, order=order, zero_phase=zero_phase)
            theirs = (sosfiltfilt if zero_phase else sosfilt)(sos, x, axis=-1)[..., ::stride]
            assert ours.shape == theirs.shape
            np.testing.assert_array_equal(ours, theirs)


def test_kernel_noise_is_a_stationary_unit_ou_process():
    xi = ou_innovations(make_rng(1, "ou"), 400_000)
    values = ou_from_innovations(xi, np.array([0.05, 0.01, 0.2]), 0.001)
    # unit stationary variance from the first sample on, and autocorrelation exp(-lag/tc)
    assert np.var(values[:, 1]) == pytest.approx(1.0, abs=0.02)
    for s, tc in enumerate((0.05, 0.01, 0.2)):
        for lag in (5, 20):
            r = np.corrcoef(values[:-lag, s], values[lag:, s])[0, 1]
            assert r == pytest.approx(np.exp(-lag * 0.001 / tc), abs=0.02)
    xi = ou_innovations(make_rng(1, "ou"), 2000)
    # driving the kernel with these values (pass-through) equals the seeded run
    systems = _systems(CONFIGS[:1])
    rng_run = simulate_batch(
        systems,
        TAUS[None],
        keys=[(7,)],
        stream="masani2014_sim",
        seed=2,
        dt=0.001,
        duration=1.5,
        transient=0.5,
        differentiator=Differentiator(),
    )
    xi = ou_innovations(make_rng(2, "masani2014_sim", 7), 2000)
    given = simulate_batch(
        systems,
        noise_values=[ou_from_innovations(xi, TAUS, 0.001)],
        dt=0.001,
        duration=1.5,
        transient=0.5,
        differentiator=Differentiator(),
    )
    np.testing.assert_allclose(given.cov, rng_run.cov, rtol=1e-9, atol=1e-30)


def _plan():
    accepted = pd.DataFrame([{**c, "pendulum": f"p{i}"} for i, c in enumerate(CONFIGS)])
    settings = noise_settings({"n1": [5.0], "n2": [5.0], "n3": [0.025]}, "levels")
    return simulation_plan(accepted, settings)


@pytest.fixture(scope="module")
def example_run():
    """One 10 s simulation of CONFIGS[0] with its full series (covariances, series)."""
    return run_plan(
        _plan().iloc[:1],
        g=9.81,
        b=5.0,
        tau=0.08,
        derivative_n=np.inf,
        seed=1,
        stream="masani2014_sim",
        dt=0.001,
        duration=10.0,
        transient=2.0,
        differentiator=Differentiator(),
        example_sim_ids=[0],
        example_window=10.0,
    )


def test_torque_derivative_decomposes_into_the_terms_of_eq_4prime(example_run):
    _, ex = example_run
    # with the sensory noise n1 alone, dTQ/dt = Kp + Ki + Kd + K + B terms exactly
    terms = sum(ex[f"{t}_term__n1"] for t in ("kp", "ki", "kd", "k", "b"))
    np.testing.assert_allclose(terms, ex["torque_deriv__n1"], rtol=1e-7, atol=1e-9)


def test_kernel_derivatives_are_the_shared_differentiator(example_run):
    _, ex = example_run
    d = Differentiator()
    settled = slice(1000, None)  # the offline filter starts at the window; the kernel's
    # started 2 s earlier: compare after its start-up has died away (1 s)
    for rate, level in (("cop_vel", "cop"), ("com_vel", "com")):
        for src in SOURCES:
            offline = d(ex[f"{level}__{src}"].to_numpy(), 1000.0)
            np.testing.assert_allclose(
                ex[f"{rate}__{src}"].to_numpy()[settled],
                offline[settled],
                rtol=1e-6,
                atol=1e-6 * np.abs(offline).max(),
            )


def test_mixed_rms_equals_the_rms_of_the_mixed_series(example_run):
    cov, ex = example_run
    sd = [0.004, 3.0, 0.5]
    rms = mix_rms(cov, sd).iloc[0]
    series = sum(s * ex[f"cop_vel__{src}"] for s, src in zip(sd, SOURCES, strict=True))
    assert rms["cop_vel_rms_mm_s"] == pytest.approx(1e3 * series.std(ddof=0), rel=1e-9)
    series = sum(s * ex[f"com__{src}"] for s, src in zip(sd, SOURCES, strict=True))
    assert rms["com_disp_rms_mm"] == pytest.approx(1e3 * series.std(ddof=0), rel=1e-9)


def test_plan_and_noise_designs():
    tcs = {"n1": [5.0, 100.0, 200.0], "n2": [5.0, 100.0, 200.0], "n3": [0.025, 0.25, 0.5]}
    assert noise_settings(tcs, "levels").shape == (3, 3)
    assert noise_settings(tcs, "factorial").shape == (27, 3)
    with pytest.raises(ValueError, match="levels"):
        noise_settings({"n1": [1.0], "n2": [1.0, 2.0], "n3": [1.0]}, "levels")
    plan = _plan()
    assert list(plan["sim_id"]) == [0, 1, 2]


def test_bad_time_step_is_refused():
    with pytest.raises(ValueError, match="tau / dt"):
        simulate_batch(
            _systems(CONFIGS[:1]),
            TAUS[None],
            keys=[(1,)],
            stream="masani2014_sim",
            dt=0.003,
            duration=1.0,
            transient=0.0,
            differentiator=Differentiator(),
        )
