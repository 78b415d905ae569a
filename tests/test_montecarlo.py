"""The Monte Carlo layer: chunk independence, table shape, summaries, nested trials."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from quietstance import montecarlo as mc
from quietstance.estimators import scalar_autocorrelation, scalar_cr_estimate
from quietstance.rng import make_rng
from quietstance.stochastic import draw_scalar_noise, scalar_response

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
    assert set(table["method"]) == {"OLS", "CR(1)", "CR(3)"}
    assert table.loc[table["method"] == "OLS", "m"].isna().all()
    assert set(table.loc[table["method"] == "CR(3)", "m"]) == {3}
    np.testing.assert_allclose(table["error"], table["a_hat"] - table["a"])
    np.testing.assert_allclose(table["sigma_v"], table["sigma_r"] * table["sigma_w"])


def test_fig1_estimates_are_those_of_the_library_on_the_same_draws():
    # recompute one iteration by hand from the documented seeding
    table = _fig1(2)
    noise = draw_scalar_noise(make_rng(3, "lee2021_scalar_fig1", 4), (2, len(A)), 2, 300)
    z = scalar_response(np.array(A)[None, :], noise, sigma_v=np.array([0.0, 1.0])[:, None]).z
    cr3 = scalar_cr_estimate(scalar_autocorrelation(z, 4), 3)
    got = table[(table["method"] == "CR(3)") & (table["iteration"] == 4)]
    got = got.sort_values(["sigma_r", "a"])["a_hat"].to_numpy().reshape(2, len(A))
    np.testing.assert_array_equal(got, cr3)


def test_fig2_panel_b_at_the_largest_n_t_uses_all_trials():
    table = _fig2(2)
    noise = draw_scalar_noise(make_rng(3, "lee2021_scalar_fig2", "B", 0), (len(A),), 3, 300)
    z = scalar_response(np.array(A), noise, sigma_v=1.0).z
    ref = scalar_cr_estimate(scalar_autocorrelation(z, 3), 2)
    got = table[(table["panel"] == "B") & (table["n_trials"] == 3) & (table["iteration"] == 0)]
    np.testing.assert_allclose(got.sort_values("a")["a_hat"].to_numpy(), ref, rtol=1e-12)
    # and n_T = 1 uses the first trial only
    ref1 = scalar_cr_estimate(scalar_autocorrelation(z[:, :1], 3), 2)
    got1 = table[(table["panel"] == "B") & (table["n_trials"] == 1) & (table["iteration"] == 0)]
    np.testing.assert_allclose(got1.sort_values("a")["a_hat"].to_numpy(), ref1, rtol=1e-12)


def test_summarise_matches_pandas_by_hand():
    table = _fig1(2)
    summary = mc.summarise_method_comparison(table)
    row = summary[
        (summary["method"] == "OLS") & (summary["sigma_r"] == 1.0) & (summary["a"] == 0.7)
    ].iloc[0]
    sel = table[(table["method"] == "OLS") & (table["sigma_r"] == 1.0) & (table["a"] == 0.7)]
    assert row["mean_error"] == pytest.approx(sel["error"].mean())
    assert row["sd_error"] == pytest.approx(np.std(sel["error"], ddof=1))
    assert row["n_iterations"] == 5
    assert row["eq17_error"] == pytest.approx(0.7 / (1 + (1 - 0.49)) - 0.7)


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
