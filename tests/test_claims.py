"""The claims evaluator on small tables it can be checked against by hand."""

from __future__ import annotations

import pandas as pd
import pytest
import yaml
from snakemake_runs import REPO

from quietstance.claims import evaluate, to_markdown


@pytest.fixture
def root(tmp_path):
    pd.DataFrame(
        {
            "estimator": ["OLS", "OLS", "CR", "CR"],
            "a": [-0.5, 0.5, -0.5, 0.5],
            "err": [0.2, -0.3, 0.01, -0.02],
            "g": [1, 2, 1, 2],
        }
    ).to_csv(tmp_path / "t.csv", index=False)
    return tmp_path


def claim(ours, paper, criterion):
    return {
        "id": "x",
        "paper": "P",
        "where": "Fig",
        "statement": "s",
        "paper_value": paper,
        "ours": {"table": "t.csv", **ours},
        "criterion": criterion,
        "reason": "why",
    }


@pytest.mark.parametrize(
    ("ours", "paper", "criterion", "value", "verdict"),
    [
        (
            {"select": {"estimator": "OLS"}, "column": "err", "reduce": "max_abs"},
            0.3,
            {"tolerance": 0.0},
            "0.3",
            "reproduced",
        ),
        (
            {
                "select": {"estimator": "CR", "a": {"abs_min": 0.5}},
                "column": "err",
                "reduce": "max_abs",
            },
            "< 0.01",
            {"below": 0.01},
            "0.02",
            "differs",
        ),
        (
            {"select": {"estimator": "CR", "a": 0.5}, "column": "err"},
            -0.02,
            {"tolerance": 1e-12},
            "-0.02",
            "reproduced",
        ),
        ({"reduce": "count"}, 4, {"tolerance": 0}, "4", "reproduced"),
        ({"reduce": "count"}, 6, {"tolerance": 1}, "4", "differs"),
        (
            {"column": "err", "reduce": "top_k", "k": 2, "label": "estimator"},
            "CR, OLS",
            {"equals": "CR, OLS"},
            "CR, OLS",
            "reproduced",
        ),
        (
            {
                "select": {"estimator": "OLS"},
                "column": "err",
                "reduce": "monotonic",
                "by": "g",
                "within": "max_abs",
                "direction": "increasing",
            },
            True,
            {"equals": True},
            "True",
            "reproduced",
        ),
        (
            {"select": {"estimator": "nope"}, "column": "err", "reduce": "max"},
            1.0,
            {"above": 0.0},
            "",
            "not computed",
        ),
    ],
)
def test_reductions_and_criteria(root, ours, paper, criterion, value, verdict):
    out = evaluate([claim(ours, paper, criterion)], root).iloc[0]
    assert out["ours"] == value
    assert out["verdict"] == verdict
    assert (out["reason"] != "") == (verdict != "reproduced")


@pytest.mark.parametrize(
    ("ours", "words"),
    [
        ({"select": {"methd": "CR"}, "column": "err", "reduce": "max"}, "column 'methd'"),
        ({"select": {"a": {"near": 0}}, "column": "err", "reduce": "max"}, "operator 'near'"),
        ({"select": {"estimator": "CR"}, "column": "err"}, "needs one row"),
        ({"column": "err", "reduce": "median"}, "reduction 'median'"),
    ],
    ids=["mistyped-column", "unknown-operator", "value-of-several-rows", "unknown-reduction"],
)
def test_a_mistake_in_the_spec_is_an_error_not_a_missing_value(root, ours, words):
    with pytest.raises((KeyError, ValueError), match=words):
        evaluate([claim(ours, 1.0, {"above": 0.0})], root)


def test_not_built_and_markdown(root):
    spec = [
        claim({"column": "err", "reduce": "max"}, 0.2, {"tolerance": 0.0}),
        {
            "id": "y",
            "paper": "P",
            "where": "Fig",
            "statement": "s|t",
            "paper_value": 1,
            "reason": "not yet",
        },
    ]
    table = evaluate(spec, root)
    assert list(table["verdict"]) == ["reproduced", "not built"]
    md = to_markdown(table)
    assert "1 of 2 reproduced" in md and "s\\|t" in md


def test_the_project_spec_is_well_formed():
    spec = yaml.safe_load((REPO / "workflow/claims/claims.yaml").read_text())
    ids = [e["id"] for e in spec]
    assert len(ids) == len(set(ids))
    for entry in spec:
        assert {"id", "paper", "where", "statement", "paper_value"} <= set(entry)
        if entry.get("ours"):
            assert entry["ours"]["table"].startswith("results/")
            assert len(entry["criterion"]) == 1
        else:
            assert entry.get("reason")
