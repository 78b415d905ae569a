"""The Monte Carlo layer: chunk independence, table shape, summaries, nested trials."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from quietstance.identification import scalar_autocorrelation, scalar_cr_estimate
from quietstance.models.scalar import ScalarNoise, scalar_response
from quietstance.rng import make_rng, value_key
from quietstance.studies.lee2021 import scalar as mc

A = [-0.5, 0.0, 0.7]


def _fig1(chunk: int) -> pd.DataFrame:
    return mc.scalar_method_comparison(
        A,
        [0.0, 1.0],
        n_trials=2,
        n_samples=300,
        iterations=5,
        m_values=[1, 3],
        seed=3,
        chunk_iterations=chunk,
    )


def _fig2(chunk: int) -> pd.DataFrame:
    return mc.cr_hyperparameter_study(
        A,
        m_values=[1, 2],
        n_trials_fixed=2,
        n_trials_values=[1, 3],
        m_fixed=2,
        n_samples=300,
        iterations=4,
        seed=3,
        chunk_iterations=chunk,
    )


def test_fig1_table_does_not_depend_on_chunking():
    pd.testing.assert_frame_equal(_fig1(1), _fig1(4))


def test_fig2_table_does_not_depend_on_chunking():
    pd.testing.assert_frame_equal(_fig2(1), _fig2(3))


def test_fig1_table_is_tidy_and_complete():
    table = _fig1(2)
    assert len(table) == 3 * len(A) * 2 * 5  # methods x a x sigma_r x iterations
    assert set(table["estimator"]) == {"OLS", "CR(1)", "CR(3)"}
    assert table.loc[table["estimator"] == "OLS", "m"].isna().all()
    assert set(table.loc[table["estimator"] == "CR(3)", "m"]) == {3}
    np.testing.assert_allclose(table["sigma_v"], table["sigma_r"] * table["sigma_w"])


def _trial_draws(experiment, cond, iteration, n_trials, n_samples):
    """The documented seeding, rebuilt by hand: one generator per trial."""
    init, proc, meas = [], [], []
    for j in range(n_trials):
        rng = make_rng(3, experiment, *cond, iteration, j)
        init.append(rng.standard_normal())
        proc.append(rng.standard_normal(n_samples - 1))
        meas.append(rng.standard_normal(n_samples))
    return ScalarNoise(np.array(init), np.array(proc), np.array(meas))


def test_fig1_estimates_are_those_of_the_library_on_the_same_draws():
    table = _fig1(2)
    for sr in (0.0, 1.0):
        for a in A:
            noise = _trial_draws("lee2021_scalar_fig1", (value_key(sr), value_key(a)), 4, 2, 300)
            z = scalar_response(a, noise, sigma_v=sr).z
            ref = scalar_cr_estimate(scalar_autocorrelation(z, 4), 3)
            got = table[
                (table["estimator"] == "CR(3)")
                & (table["iteration"] == 4)
                & (table["sigma_r"] == sr)
                & (table["a"] == a)
            ]["a_hat"]
            assert got.item() == ref


def test_adding_a_grid_value_leaves_the_other_conditions_unchanged():
    base = _fig1(2)
    more = mc.scalar_method_comparison(
        [*A, 0.3],
        [0.0, 1.0],
        n_trials=2,
        n_samples=300,
        iterations=5,
        m_values=[1, 3],
        seed=3,
        chunk_iterations=2,
    )
    more = more[more["a"] != 0.3].reset_index(drop=True)
    pd.testing.assert_frame_equal(base, more)


def test_fig2_panel_b_at_the_largest_n_t_uses_all_trials():
    table = _fig2(2)
    for a in A:
        noise = _trial_draws("lee2021_scalar_fig2/B", (value_key(a),), 0, 3, 300)
        z = scalar_response(a, noise, sigma_v=1.0).z
        rows = table[(table["panel"] == "B") & (table["iteration"] == 0) & (table["a"] == a)]
        ref3 = scalar_cr_estimate(scalar_autocorrelation(z, 3), 2)
        ref1 = scalar_cr_estimate(scalar_autocorrelation(z[:1], 3), 2)
        assert rows[rows["n_trials"] == 3]["a_hat"].item() == pytest.approx(ref3, rel=1e-12)
        assert rows[rows["n_trials"] == 1]["a_hat"].item() == pytest.approx(ref1, rel=1e-12)


def test_summarise_matches_pandas_by_hand():
    table = _fig1(2)
    summary = mc.fig1_tables(table)
    row = summary[
        (summary["estimator"] == "OLS") & (summary["sigma_r"] == 1.0) & (summary["a"] == 0.7)
    ].iloc[0]
    sel = table[(table["estimator"] == "OLS") & (table["sigma_r"] == 1.0) & (table["a"] == 0.7)]
    assert row["mean_error"] == pytest.approx(sel["error"].mean())
    assert row["sd_error"] == pytest.approx(np.std(sel["error"], ddof=1))
    assert row["n_iterations"] == 5
    assert row["ols_expected_error_eq17"] == pytest.approx(0.7 / (1 + (1 - 0.49)) - 0.7)
    assert row["median_error"] == pytest.approx(sel["error"].median())
    cr_rows = summary[summary["estimator"] != "OLS"]
    assert cr_rows["ols_expected_error_eq17"].isna().all()


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"a_values": [0.5, 1.0]}, r"\|a\| < 1"),
        ({"m_values": [0]}, "m_values"),
        ({"iterations": 0}, "iterations"),
        ({"n_samples": 4, "m_values": [5]}, "too short"),
        ({"sigma_w": 0.0}, "sigma_w"),
    ],
)
def test_method_comparison_refuses_bad_arguments(kwargs, message):
    args = (
        dict(
            a_values=A,
            sigma_r_values=[1.0],
            n_trials=1,
            n_samples=100,
            iterations=1,
            m_values=[1],
            seed=0,
        )
        | kwargs
    )
    with pytest.raises(ValueError, match=message):
        mc.scalar_method_comparison(args.pop("a_values"), args.pop("sigma_r_values"), **args)
