"""The workflow end to end on the small config, in temporary directories
(helpers in snakemake_runs.py, the shared local run in conftest.py)."""

from __future__ import annotations

import os
import re
import shutil
import signal
import subprocess
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml
from snakemake_runs import (
    MASANI,
    REPO,
    SCALAR,
    copy_run,
    declared_rules,
    load_rule_resources,
    make_workdir,
    planned_rules,
    small_config,
    snakemake,
    snakemake_cmd,
    table_hashes,
)

pytestmark = pytest.mark.workflow


def test_outputs_exist_and_are_sane(small_run):
    for fig in ("fig1", "fig2"):
        png = (small_run / SCALAR / "figures" / f"{fig}.png").read_bytes()
        pdf = (small_run / SCALAR / "figures" / f"{fig}.pdf").read_bytes()
        assert png.startswith(b"\x89PNG") and len(png) > 10_000
        assert pdf.startswith(b"%PDF")
    cfg = small_config()["lee2021"]["scalar"]
    summary = pd.read_csv(small_run / SCALAR / "tables" / "fig1_error_summary.csv")
    n_methods = 1 + len(cfg["fig1"]["m_values"])
    assert len(summary) == n_methods * len(cfg["fig1"]["sigma_r"]) * len(cfg["a_values"])
    assert (summary["n_iterations"] == cfg["fig1"]["iterations"]).all()
    ols = summary[(summary["estimator"] == "OLS") & (summary["sigma_r"] == 1.0)].set_index("a")
    cr = summary[(summary["estimator"] == "CR(4)") & (summary["sigma_r"] == 1.0)].set_index("a")
    # Eq. (17): OLS shrinks a towards 0 under measurement noise; CR does not
    assert ols.loc[0.8, "mean_error"] < -0.1 and ols.loc[-0.8, "mean_error"] > 0.1
    assert abs(cr.loc[0.8, "mean_error"]) < abs(ols.loc[0.8, "mean_error"]) / 3
    # the summary rule summarises the estimates rule's table
    fig2 = pd.read_csv(small_run / SCALAR / "tables" / "fig2_abs_error_summary.csv")
    est2 = pd.read_csv(small_run / SCALAR / "tables" / "fig2_estimates.csv")
    assert set(fig2["panel"]) == {"A", "B"}
    means = est2.groupby(["panel", "m", "n_trials", "a"])["abs_error"].mean()
    got = fig2.set_index(["panel", "m", "n_trials", "a"])["mean_abs_error"]
    pd.testing.assert_series_equal(got.sort_index(), means.sort_index(), check_names=False)
    log = (small_run / "logs/lee2021/scalar/simulate_fig1.log").read_text()
    assert re.search(r"\d+/\d+ iterations", log), "no progress in the simulation log"
    for rule in ("simulate_fig1", "simulate_fig2"):
        assert (small_run / f"benchmarks/lee2021/scalar/{rule}.tsv").exists()


def test_masani_outputs_exist_and_are_sane(small_run):
    for fig in ("fig4", "fig5", "screening", "sway", "sensitivity", "noise_map"):
        assert (small_run / MASANI / "figures" / f"{fig}.png").read_bytes().startswith(b"\x89PNG")
    screening = pd.read_csv(small_run / MASANI / "tables" / "screening.csv")
    cfg = small_config()["masani2014"]["simulation"]
    grid = cfg["grid"]
    n_grid = len(cfg["pendulums"]) * np.prod([len(v) for v in grid.values()])
    assert len(screening) == n_grid
    plan = pd.read_csv(small_run / MASANI / "tables" / "simulation_plan.csv")
    sims = pd.read_csv(small_run / MASANI / "tables" / "simulations.csv")
    assert len(plan) == screening["accepted_upper"].sum() * 2  # two noise settings
    assert list(sims["sim_id"]) == list(plan["sim_id"])
    assert (sims["com_disp_rms_mm"] > 0).all()
    fig4 = pd.read_csv(small_run / MASANI / "tables" / "fig4_correlations.csv")
    assert len(fig4) == 3 and fig4["r"].between(-1, 1).all()
    sens = pd.read_csv(small_run / MASANI / "tables" / "sensitivity.csv")
    assert len(sens) == len(cfg["sensitivity"]["scales"]) ** 3
    log = (small_run / "logs/masani2014/simulation/simulate_1-of-2.log").read_text()
    assert re.search(r"\d+/\d+ systems", log), "no progress in the simulation log"


def test_dip_outputs_exist_and_are_sane(small_run):
    dip_dir = small_run / "results/lee2021/dip"
    for fig in ("fig4", "fig5"):
        assert (dip_dir / "figures" / f"{fig}.png").read_bytes().startswith(b"\x89PNG")
    summary = pd.read_csv(dip_dir / "tables" / "summary.csv")
    assert set(summary["case"]) == {"case1", "case2"}
    assert set(summary["estimator"]) == {"OLS", "CR(5)", "YW-AIC"}
    errors = pd.read_csv(dip_dir / "tables" / "errors_case1.csv")
    assert len(errors) == 2 * 2 * 2 * 3  # sigma_e x sigma_v x iterations x methods
    assert (errors["e_A"] > 0).all()


def test_experiment_outputs_exist_and_are_sane(small_run):
    exp = small_run / "results/masani2014/experiment"
    for fig in ("fig2", "fig3"):
        assert (exp / "figures" / f"{fig}.png").read_bytes().startswith(b"\x89PNG")
    ttests = pd.read_csv(exp / "tables" / "fig2_ttests.csv")
    assert len(ttests) == 6 and ttests["p_student"].between(0, 1).all()
    subjects = pd.read_csv(exp / "tables" / "subject_rms.csv")
    assert len(subjects) == 6
    assert len(list((exp / "recordings").glob("*_trial*.csv"))) == 12


def test_realdata_outputs_exist_and_are_sane(small_run):
    real = small_run / "results/realdata/hbedb"
    for fig in ("fig2", "com_validation"):
        assert (real / "figures" / f"{fig}.png").read_bytes().startswith(b"\x89PNG")
    trials = pd.read_csv(real / "tables/trials.csv", dtype={"subject": str})
    assert len(trials) == 15 and trials["trial"].is_unique
    expected = {"trial", "subject", "vision", "surface", "cop_speed_mean_cm_s", "cop_area95_cm2"}
    assert expected <= set(trials.columns)
    assert set(trials["vision"]) == {"Open"} and set(trials["surface"]) == {"Firm"}
    ttests = pd.read_csv(real / "tables/fig2_ttests.csv")
    assert ttests["p_student"].str.startswith("too few subjects (Young 4, Old 1").all()
    claim = pd.read_csv(real / "tables/central_claim.csv")
    assert list(claim["level"]) == ["subjects", "trials"]
    summary = pd.read_csv(real / "tables/com_validation_summary.csv")
    assert len(summary) == 4 and summary["most_accurate"].sum() == 2
    claims = pd.read_csv(small_run / "results/claims.csv")
    assert (claims["paper"] == "Masani et al. on real data (HBEDB)").sum() == 6
    log = (small_run / "logs/realdata/hbedb/measure_1-of-2.log").read_text()
    assert "60 trial files for 60 metadata rows (0 trials not downloaded); 15 selected" in log


def _real_dataset(small_run, folder, damage=None):
    """A folder in the real-recording format, built from the small run's recordings."""
    source = small_run / "results/masani2014/experiment/recordings"
    shutil.copytree(source, folder)
    if damage:
        path = folder / "Y01_trial2.csv"
        damage(pd.read_csv(path)).to_csv(path, index=False)
    return folder


EXPERIMENT_TARGETS = [
    "results/masani2014/experiment/tables/fig2_ttests.csv",
    "results/masani2014/experiment/figures/fig3.png",
]


def test_identification_outputs_exist_and_are_sane(small_run):
    ident = small_run / "results/identification"
    for fig in (
        "heatmaps",
        "heatmaps_short",
        "scatter",
        "groups",
        "hbedb",
        "ml_errors",
        "coverage",
    ):
        assert (ident / "figures" / f"{fig}.png").read_bytes().startswith(b"\x89PNG")
    cfg = small_config()["identification"]
    summary = pd.read_csv(ident / "tables/error_summary.csv")
    n_cells = len(cfg["sensors"]["laser_d"]) * len(cfg["sensors"]["cop_ap"])
    # 2 designs x 2 lengths x cells x (2 + 7 quantities) x 2 estimators
    assert len(summary) == 2 * 2 * n_cells * 9 * 2
    n_subjects = sum(g["n"] for g in small_config()["masani2014"]["experiment"]["groups"].values())
    assert (summary["n_subjects"] <= n_subjects).all()  # gains drawn at 0 have no % error
    assert (summary.groupby("quantity")["n_subjects"].max() == n_subjects).sum() >= 7
    # white torque noise, no sensor noise: model 2's OLS finds K + Kp (consistent)
    best = summary[
        (summary["design"] == "white")
        & (summary["model"] == 2)
        & (summary["estimator"] == "OLS")
        & (summary["quantity"] == "k_plus_kp")
        & (summary["laser_sd_m"] == 0)
        & (summary["cop_sd_m"] == 0)
    ]
    assert (best["median_abs_error_pct"] < 15).all(), best
    groups = pd.read_csv(ident / "tables/group_tests.csv")
    assert {"truth", "OLS", "CR"} <= set(groups["estimator"])
    assert set(groups["cohort"]) == {"default", "variant"}
    hbedb = pd.read_csv(ident / "tables/hbedb.csv", dtype={"subject": str})
    assert hbedb["subject"].nunique() == 5 and hbedb["normalised"].notna().all()
    log = (small_run / "logs/identification/identify_1-of-2.log").read_text()
    assert re.search(r"\d+/\d+ subjects identified", log), "no progress in the log"
    # the ML fits: every subject, design and fit; its summary beside OLS and IV
    ml = pd.read_csv(ident / "tables/ml_estimates.csv", dtype={"id": str})
    fits = [f["name"] for f in cfg["ml"]["fits"]]
    assert ml.groupby(["id", "design", "fit"]).ngroups == n_subjects * 2 * len(fits)
    assert set(ml["status"]) <= {"identified", "not identifiable"}
    ml_summary = pd.read_csv(ident / "tables/ml_summary.csv")
    assert set(ml_summary["fit"]) == set(fits) and set(ml_summary["design"]) == {"white", "cohort"}
    k = ml_summary[(ml_summary["quantity"] == "k_plus_kp") & (ml_summary["design"] == "white")]
    assert (k["ml_median_abs_error_pct"] < 15).all() and k["ols_median_abs_error_pct"].notna().all()
    targets = pd.read_csv(ident / "tables/ml_targets.csv")
    assert {"k_plus_kp_error", "coverage"} <= set(targets["target"])


# --- (ours) the HBEDB by ML
def test_hbedb_ml_outputs_exist_and_are_sane(small_run):
    """The small config's three subjects, eyes open and closed on the firm surface, the
    torque reading: each unit pooled and per trial; ICCs, vision tests, the note."""
    ident = small_run / "results/identification"
    assert (ident / "figures/hbedb_ml.png").read_bytes().startswith(b"\x89PNG")
    cfg = small_config()["identification"]["realdata_ml"]
    fits = pd.read_csv(ident / "tables/hbedb_ml.csv", dtype={"subject": str})
    units = fits.groupby(["subject", "vision", "surface"]).ngroups
    assert units == len(cfg["subjects"]) * len(cfg["vision"]) * len(cfg["surface"])
    assert set(fits["subject"]) == set(cfg["subjects"]) and set(fits["signal"]) == {"torque"}
    per_unit = fits.groupby(["subject", "vision", "surface", "fit"])["trial"].nunique()
    assert (per_unit.xs("pooled", level="fit") == 1).all()
    assert (per_unit.xs("trial", level="fit") == 3).all()
    bare = fits[fits["status"] != "identified"]
    assert bare[["ci_low", "ci_high"]].isna().all().all()
    assert bare.loc[bare["status"] == "not identifiable", "estimate"].isna().all()
    icc = pd.read_csv(ident / "tables/hbedb_ml_icc.csv")
    assert set(icc["kind"]) == {"ICC(1,1)"} and (icc["status"] == "computed").any()
    tests = pd.read_csv(ident / "tables/hbedb_ml_vision_tests.csv")
    assert {"t", "p", "p_holm", "n_subjects"} <= set(tests.columns)
    note = (ident / "tables/hbedb_ml_identifiable.md").read_text()
    assert "## torque, population reading" in note and "| k+kp |" in note


def test_the_analysis_runs_on_real_recordings_through_snakemake(small_run, tmp_path):
    data = _real_dataset(small_run, tmp_path / "lab_data")
    cfg = small_config()
    cfg["masani2014"]["experiment"]["source"] = str(data)
    workdir = make_workdir(tmp_path / "run", cfg)
    snakemake(workdir, "-j2", *EXPERIMENT_TARGETS)
    ours = pd.read_csv(workdir / EXPERIMENT_TARGETS[0])
    ref = pd.read_csv(small_run / EXPERIMENT_TARGETS[0])
    pd.testing.assert_frame_equal(ours, ref)  # the same data give the same analysis
    assert not (workdir / "results/masani2014/experiment/recordings").exists()


@pytest.mark.bad_input(
    "recordings",
    "Any of these in a run of the workflow (a trial without `laser_d`)",
    "the analysis job stops naming the file and the column (`Y01_trial2.csv`, `laser_d`) "
    "and writes no table",
)
def test_bad_recordings_stop_the_analysis_naming_file_and_column(small_run, tmp_path):
    data = _real_dataset(
        small_run, tmp_path / "lab_data", damage=lambda t: t.drop(columns="laser_d")
    )
    cfg = small_config()
    cfg["masani2014"]["experiment"]["source"] = str(data)
    workdir = make_workdir(tmp_path / "run", cfg)
    proc = snakemake(workdir, "-j1", *EXPERIMENT_TARGETS, check=False)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0
    assert "Y01_trial2.csv" in out and "laser_d" in out, out
    assert not (workdir / "results/masani2014/experiment/tables/subject_rms.csv").exists()


def _tree_hash(folder: Path) -> dict[str, str]:
    import hashlib

    return {
        str(p.relative_to(folder)): hashlib.sha256(p.read_bytes()).hexdigest()
        for p in sorted(folder.rglob("*"))
        if p.is_file()
    }


@pytest.mark.bad_input(
    "workflow",
    "Trial files added, removed or changed in your recordings folder; `-F`, `--forceall` "
    "or `--delete-all-output`",
    "the analysis reruns when the folder changes, and only then; no rule writes into the "
    "folder, and `--delete-all-output` does not list it",
)
def test_a_users_folder_is_tracked_file_by_file_and_never_written(small_run, tmp_path):
    data = _real_dataset(small_run, tmp_path / "lab_data")
    cfg = small_config()
    cfg["masani2014"]["experiment"]["source"] = str(data)
    workdir = make_workdir(tmp_path / "run", cfg)
    snakemake(workdir, "-j2", *EXPERIMENT_TARGETS)
    before = _tree_hash(data)

    def planned() -> set[str]:
        return planned_rules(snakemake(workdir, "-n", *EXPERIMENT_TARGETS))

    assert planned() == set()
    # -F and --delete-all-output never plan the synthetic recorder nor list the folder
    assert "masani2014_experiment_record" not in planned_rules(
        snakemake(workdir, "-n", "-F", *EXPERIMENT_TARGETS)
    )
    proc = snakemake(workdir, "--delete-all-output", "--dry-run", *EXPERIMENT_TARGETS)
    assert str(data) not in proc.stdout + proc.stderr
    assert "masani2014_experiment_measure" in planned_rules(
        snakemake(workdir, "-n", "--forceall", *EXPERIMENT_TARGETS)
    )
    # an added trial, a changed one and a removed one each rerun the analysis
    shutil.copy(data / "Y01_trial2.csv", data / "Y01_trial3.csv")
    assert "masani2014_experiment_measure" in planned()
    (data / "Y01_trial3.csv").unlink()
    snakemake(workdir, "-j2", *EXPERIMENT_TARGETS)  # back to the original files
    assert planned() == set()
    trial = pd.read_csv(data / "Y01_trial2.csv")
    trial.iloc[::-1].assign(time=trial["time"].to_numpy()).to_csv(
        data / "Y01_trial2.csv", index=False
    )
    assert "masani2014_experiment_measure" in planned()
    assert _tree_hash(data).keys() == before.keys()  # nothing of ours was written there


@pytest.mark.bad_input(
    "recordings",
    "Fewer than `masani2014.experiment.analysis.min_group_size` (3) subjects in a group",
    "the t-test table says `too few subjects (young 1, elderly 3; a t-test needs at least "
    "3)`, never a p value; the figures are still drawn",
)
def test_too_few_subjects_per_group_say_so_instead_of_a_p_value(small_run, tmp_path):
    data = _real_dataset(small_run, tmp_path / "lab_data")
    subjects = pd.read_csv(data / "subjects.csv")
    for sid in ("Y02", "Y03"):
        for path in data.glob(f"{sid}_trial*"):
            path.unlink()
    subjects[~subjects["id"].isin(["Y02", "Y03"])].to_csv(data / "subjects.csv", index=False)
    cfg = small_config()
    cfg["masani2014"]["experiment"]["source"] = str(data)
    workdir = make_workdir(tmp_path / "run", cfg)
    snakemake(workdir, "-j2", *EXPERIMENT_TARGETS)
    ttests = pd.read_csv(workdir / EXPERIMENT_TARGETS[0])
    assert ttests["p_student"].str.startswith("too few subjects (young 1, elderly 3").all()
    assert (workdir / EXPERIMENT_TARGETS[1]).exists()  # the figures are still drawn


@pytest.mark.bad_input(
    "workflow",
    "A grid where no loop passes the screen",
    "the screen job stops: `no configuration of the grid passes the screen` … `(4 "
    "configurations, 0 stable; accepted upper: 0, both: 0)`, and no screening table is "
    "written",
)
def test_an_unstable_only_grid_stops_at_the_screen_naming_the_counts(tmp_path):
    cfg = small_config()
    grid = cfg["masani2014"]["simulation"]["grid"]
    grid.update(kp=[0], ki=[0], kd=[0], k=[0, 100])
    cfg["masani2014"]["simulation"]["examples"]["configurations"] = [
        {"pendulum": "average", "kp": 0, "ki": 0, "kd": 0, "k": 0, "inv_omega_n": 0.1,
         "noise_setting": 0}
    ]  # fmt: skip
    workdir = make_workdir(tmp_path, cfg)
    target = "results/masani2014/simulation/tables/simulation_plan.csv"
    proc = snakemake(workdir, "-j1", target, check=False)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0
    assert "no configuration of the grid passes the screen" in out, out
    assert "4 configurations, 0 stable; accepted upper: 0, both: 0" in out, out
    assert not (workdir / "results/masani2014/simulation/tables/screening.csv").exists()


def _reordered(node):
    """The same config with every mapping's keys in reverse order (but the groups')."""
    if isinstance(node, dict):
        keys = list(node) if set(node) == {"young", "elderly"} else list(reversed(node))
        return {k: _reordered(node[k]) for k in keys}
    if isinstance(node, list):
        return [_reordered(v) for v in node]
    return node


def test_the_same_config_in_another_key_order_reruns_nothing(small_run, tmp_path):
    workdir = tmp_path / "reordered"
    copy_run(small_run, workdir)
    reordered = _reordered(small_config())
    assert list(reordered) != list(small_config())
    make_workdir(workdir, reordered)
    proc = snakemake(workdir, "-n")
    assert planned_rules(proc) == set(), proc.stdout


def test_a_scatter_count_below_one_is_refused(tmp_path):
    workdir = make_workdir(tmp_path)
    proc = snakemake(workdir, "-n", "--set-scatter", "masani2014_grid=0", check=False)
    assert proc.returncode != 0
    assert "'masani2014.simulation.run.chunks'" in proc.stdout + proc.stderr
    assert "must be at least 1" in proc.stdout + proc.stderr


def test_claims_are_judged(small_run):
    claims = pd.read_csv(small_run / "results" / "claims.csv")
    spec = yaml.safe_load((REPO / "workflow/claims/claims.yaml").read_text())
    assert list(claims["id"]) == [e["id"] for e in spec]
    assert set(claims["verdict"]) <= {"reproduced", "differs", "not built", "not computed"}
    assert (small_run / "results" / "claims.md").read_text().startswith("# Claims")


def test_masani_tables_do_not_depend_on_the_number_of_chunks(small_run, tmp_path):
    workdir = tmp_path / "three"
    copy_run(small_run, workdir)
    cfg = small_config()
    cfg["masani2014"]["simulation"]["run"]["chunks"] = 3
    make_workdir(workdir, cfg)
    proc = snakemake(workdir, "-n")
    assert "masani2014_simulation_screen" not in planned_rules(proc)
    # the simulation really is run again, in three chunks
    assert {"masani2014_simulation_simulate", "masani2014_simulation_gather"} <= planned_rules(proc)
    chunks = set(re.findall(r"chunks/covariances_(\d-of-3)\.csv", proc.stdout + proc.stderr))
    assert chunks == {"1-of-3", "2-of-3", "3-of-3"}, proc.stdout
    snakemake(workdir, "-j2")
    assert table_hashes(workdir) == table_hashes(small_run)


def test_excluding_impossible_sway_reruns_only_the_figures_and_their_tables(small_run, tmp_path):
    workdir = tmp_path / "plausible"
    copy_run(small_run, workdir)
    cfg = small_config()
    cfg["masani2014"]["simulation"]["plausibility"].update(exclude=True, max_excursion_m=0.05)
    make_workdir(workdir, cfg)
    proc = snakemake(workdir, "-j2")
    assert "masani2014_simulation_simulate" not in planned_rules(proc)
    sims = pd.read_csv(workdir / MASANI / "tables" / "simulations.csv")
    assert 3 <= sims["plausible"].sum() < len(sims)  # the tighter bound excludes some
    fig4 = pd.read_csv(workdir / MASANI / "tables" / "fig4_correlations.csv")
    assert (fig4["n"] == sims["plausible"].sum()).all()
    settings = pd.read_csv(workdir / MASANI / "tables" / "sway_settings.csv")
    assert settings["n_sims"].tolist() == [len(sims), sims["plausible"].sum()]
    claims = pd.read_csv(workdir / "results/claims.csv").set_index("id")
    assert (
        claims.loc["masani_fig4_r_disp", "ours"]
        == claims.loc["masani_fig4_r_disp_plausible", "ours"]
    )


def test_nothing_to_do_after_a_full_run(small_run):
    proc = snakemake(small_run, "-n")
    assert "Nothing to be done" in proc.stdout + proc.stderr
    assert planned_rules(proc) == set()


@pytest.mark.parametrize(
    ("edit", "expected"),
    [
        (
            lambda c: c["lee2021"]["scalar"]["fig2"].update(m_values=[1, 2, 3]),
            {
                "lee2021_scalar_simulate_fig2",
                "lee2021_scalar_summarise_fig2",
                "lee2021_scalar_plot_fig2",
                "claims_judge",
                "all",
            },
        ),
        (
            lambda c: c["lee2021"]["scalar"]["fig1"].update(sigma_r=[0.0, 2.0]),
            {
                "lee2021_scalar_simulate_fig1",
                "lee2021_scalar_summarise_fig1",
                "lee2021_scalar_plot_fig1",
                "claims_judge",
                "all",
            },
        ),
        (
            lambda c: c["lee2021"]["scalar"].setdefault("plot", {}).update(dpi=72),
            {"lee2021_scalar_plot_fig1", "lee2021_scalar_plot_fig2", "all"},
        ),
        (
            lambda c: c["lee2021"]["scalar"]["plot"].update(fig1_clip_quantile=0.8),
            {"lee2021_scalar_plot_fig1", "all"},
        ),
        (
            lambda c: c["lee2021"]["scalar"].update(chunk_iterations=1),
            set(),
        ),
        (
            lambda c: c["masani2014"]["simulation"]["noise"]["sd"].update(n3=0.4),
            {
                "masani2014_simulation_measure",
                "claims_judge",
                "masani2014_simulation_summarise",
                "masani2014_simulation_summarise_noise",
                "masani2014_simulation_plot_fig4",
                "masani2014_simulation_plot_fig5",
                "masani2014_simulation_plot_sway",
                "masani2014_simulation_plot_sensitivity",
                "masani2014_simulation_plot_noise_map",
                "all",
            },
        ),
        (
            lambda c: c["lee2021"]["dip"].setdefault("plot", {}).update(dpi=72),
            {"lee2021_dip_plot_fig4", "lee2021_dip_plot_fig5", "all"},
        ),
        (
            lambda c: c["identification"].update(white_sd_n3=10.0),
            {
                "identification_synthetic_identify",
                "identification_synthetic_gather",
                "identification_synthetic_summarise",
                "identification_synthetic_plot_heatmaps",
                "identification_synthetic_plot_scatter",
                "identification_synthetic_plot_groups",
                "identification_synthetic_ml_summarise",
                "identification_synthetic_ml_targets",
                "identification_synthetic_plot_ml_errors",
                "identification_synthetic_plot_coverage",
                "claims_judge",  # it judges the ML fit's targets
                "all",
            },
        ),
        (
            lambda c: c["masani2014"]["simulation"].setdefault("plot", {}).update(dpi=72),
            {
                "masani2014_simulation_plot_fig4",
                "masani2014_simulation_plot_fig5",
                "masani2014_simulation_plot_sway",
                "masani2014_simulation_plot_sensitivity",
                "masani2014_simulation_plot_screening",
                "masani2014_simulation_plot_noise_map",
                "all",
            },
        ),
        (
            lambda c: c["masani2014"]["experiment"].setdefault("plot", {}).update(dpi=72),
            {"masani2014_experiment_plot_fig2", "masani2014_experiment_plot_fig3", "all"},
        ),
        (
            lambda c: c["masani2014"]["experiment"]["analysis"].update(discard_s=1.0),
            {
                "masani2014_experiment_measure",
                "masani2014_experiment_summarise",
                "masani2014_experiment_plot_fig2",
                "masani2014_experiment_plot_fig3",
                "claims_judge",
                "all",
            },
        ),
        (
            lambda c: c["lee2021"]["dip"].update(seed=4),
            {
                "lee2021_dip_identify",
                "lee2021_dip_summarise",
                "lee2021_dip_plot_fig4",
                "lee2021_dip_plot_fig5",
                "claims_judge",
                "all",
            },
        ),
    ],
    ids=[
        "fig2-m-list",
        "fig1-sigma-r",
        "dpi",
        "fig1-clip",
        "chunk-size",
        "masani-noise-sd",
        "dip-dpi",
        "identification-white-noise",
        "masani-dpi",
        "experiment-dpi",
        "experiment-analysis",
        "dip-seed",
    ],
)
def test_a_config_edit_reruns_only_what_it_feeds(small_run, tmp_path, edit, expected):
    workdir = tmp_path / "edited"
    copy_run(small_run, workdir)
    cfg = small_config()
    edit(cfg)
    make_workdir(workdir, cfg)
    proc = snakemake(workdir, "-n")
    assert planned_rules(proc) == expected


def result_mtimes(workdir: Path) -> dict[str, int]:
    """Modification time (ns) of every file under results/."""
    return {
        str(p.relative_to(workdir)): p.stat().st_mtime_ns
        for p in (workdir / "results").rglob("*")
        if p.is_file()
    }


@pytest.mark.parametrize(
    ("edit", "expected_rules", "may_change"),
    [
        (
            lambda c: c["lee2021"]["scalar"]["fig2"].update(m_values=[1, 2, 3]),
            {
                "lee2021_scalar_simulate_fig2",
                "lee2021_scalar_summarise_fig2",
                "lee2021_scalar_plot_fig2",
                "claims_judge",
                "all",
            },
            re.compile(r"results/(lee2021/scalar/(tables/fig2_|figures/fig2\.)|claims\.)"),
        ),
        (
            lambda c: c["masani2014"]["experiment"].setdefault("plot", {}).update(dpi=72),
            {"masani2014_experiment_plot_fig2", "masani2014_experiment_plot_fig3", "all"},
            re.compile(r"results/masani2014/experiment/figures/[^/]+\.(png|pdf)$"),
        ),
    ],
    ids=["lee-scalar-fig2-data", "experiment-plot-only"],
)
def test_an_edit_run_rewrites_only_its_own_outputs(
    small_run, tmp_path, edit, expected_rules, may_change
):
    """Run (not only plan) after an edit: every output outside the edited rules'
    keeps its modification time, and the edited rules' outputs are rewritten."""
    workdir = tmp_path / "edited"
    copy_run(small_run, workdir)
    before = result_mtimes(workdir)
    cfg = small_config()
    edit(cfg)
    make_workdir(workdir, cfg)
    proc = snakemake(workdir, "-j2")
    assert planned_rules(proc) == expected_rules
    after = result_mtimes(workdir)
    assert set(after) == set(before)
    changed = {path for path in before if after[path] != before[path]}
    untouched_outside = {path for path in before if not may_change.match(path)}
    assert changed, "the edit rewrote nothing"
    assert not changed & untouched_outside, sorted(changed & untouched_outside)
    assert changed == set(before) - untouched_outside


def _bad(path: str, value=None, delete: bool = False) -> dict:
    cfg = small_config()
    *parents, leaf = path.split(".")
    node = cfg
    for key in parents:
        node = node[int(key)] if key.isdigit() else node[key]
    if delete:
        del node[leaf]
    else:
        node[leaf] = value
    return cfg


@pytest.mark.bad_input(
    "config",
    "Any bad config value in a run (`snakemake -j1`): a count below its minimum, a wrong "
    "type, a missing or unknown key, NaN, a source inside `results/`, an example off the "
    "grid",
    "Snakemake stops before any job with the message naming the key; no `results/` or "
    "`logs/` folder is created",
)
@pytest.mark.parametrize(
    ("cfg", "key", "words"),
    [
        (_bad("lee2021.scalar.n_samples", -100), "lee2021.scalar.n_samples", "minimum"),
        (_bad("lee2021.scalar.a_values", [0.5, 1.0]), "lee2021.scalar.a_values.1", "maximum"),
        (_bad("lee2021.scalar.a_values", [-1.5]), "lee2021.scalar.a_values.0", "minimum"),
        (_bad("lee2021.scalar.fig1.m_values", [0, 1]), "lee2021.scalar.fig1.m_values.0", "minimum"),
        (_bad("lee2021.scalar.fig2.m_fixed", 0), "lee2021.scalar.fig2.m_fixed", "minimum"),
        (
            _bad("lee2021.scalar.fig1.iterations", delete=True),
            "lee2021.scalar.fig1",
            "'iterations' is a required property",
        ),
        (
            _bad("lee2021.scalar.fig1.n_trials", "five"),
            "lee2021.scalar.fig1.n_trials",
            "not of type 'integer'",
        ),
        (
            _bad("lee2021.scalar.fig1.sigma_rr", [1.0]),
            "lee2021.scalar.fig1",
            "Additional properties",
        ),
        (_bad("lee2021.scalar.n_samples", 5), "lee2021.scalar.n_samples", "at least"),
        (
            _bad("masani2014.simulation.run.dt", 0.003),
            "masani2014.simulation.run.dt",
            "whole number",
        ),
        (
            _bad("masani2014.simulation.examples.configurations.0.kd", 150),
            "masani2014.simulation.examples.configurations.0.kd",
            "not in the grid",
        ),
        (
            _bad("masani2014.simulation.noise.design", "random"),
            "masani2014.simulation.noise.design",
            "is not one of",
        ),
        (
            _bad(
                "masani2014.experiment.groups",
                {**small_config()["masani2014"]["experiment"]["groups"], "middle": None},
            ),
            "masani2014.experiment.groups",
            "too many properties",
        ),
        (
            _bad("masani2014.simulation.noise.sd.n1", float("nan")),
            "masani2014.simulation.noise.sd.n1",
            "finite",
        ),
        (
            _bad("masani2014.experiment.source", "results/masani2014/experiment/recordings"),
            "masani2014.experiment.source",
            "lies inside the output folder",
        ),
        (
            _bad("masani2014.experiment.groups.young.height_cm", [1.68, 0.09]),
            "masani2014.experiment.groups.young.height_cm",
            "bounds",
        ),
        (
            _bad("masani2014.simulation.pendulums.0.inertia", 20.0),
            "masani2014.simulation.pendulums.0.inertia",
            "below m h^2",
        ),
        (
            _bad("masani2014.experiment.analysis.discard_s", 5.0),
            "masani2014.experiment.analysis.discard_s",
            "leaves nothing",
        ),
    ],
    ids=[
        "negative-N",
        "a-above-1",
        "a-below-minus-1",
        "m-zero",
        "m-fixed-zero",
        "missing-key",
        "wrong-type",
        "unknown-key",
        "N-too-short",
        "dt-not-dividing-tau",
        "example-off-grid",
        "bad-enum",
        "three-groups",
        "nan",
        "source-inside-results",
        "height-in-metres",
        "impossible-pendulum",
        "discard-too-long",
    ],
)
def test_bad_config_stops_before_any_job_naming_the_key(tmp_path, cfg, key, words):
    workdir = make_workdir(tmp_path, cfg)
    proc = snakemake(workdir, "-j1", check=False)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0
    assert f"'{key}'" in out, out
    assert words in out, out
    assert not (workdir / "results").exists()
    assert not (workdir / "logs").exists()


def test_the_html_report_builds_without_docutils_warnings(small_run, tmp_path):
    report = tmp_path / "report.zip"
    # on a copy: the report takes Snakemake's lock, and other tests dry-run the shared run
    proc = snakemake(copy_run(small_run, tmp_path / "work"), "--report", str(report))
    assert report.stat().st_size > 10_000
    out = proc.stdout + proc.stderr
    assert "(WARNING/" not in out and "(ERROR/" not in out, out
    import zipfile

    with zipfile.ZipFile(report) as archive:
        html = archive.read("report/report.html").decode()
    assert "a reproduction of two papers on human quiet standing" in html  # the front page


# the tables of the three scattered studies, whose jobs -j runs side by side and whose
# gathers could see their parts in another order (every other rule is one job per
# output, which no -j reorders): the Masani simulation, the identification study and
# the HBEDB analysis
TABLE_TARGETS = (
    "masani2014_simulation_summarise",
    "identification_synthetic_summarise",
    "realdata_hbedb_summarise",
)


def test_at_j1_killed_mid_simulation_the_rerun_gives_the_j2_tables(small_run, tmp_path):
    """Two checks in one run: the tables of the scattered studies at -j1 equal those at
    -j2, and a run killed mid-simulation, unlocked and rerun, ends with the same tables
    and no temporaries. The run builds those studies' tables, not their figures."""
    workdir = make_workdir(tmp_path / "killed")
    cmd = snakemake_cmd(workdir, "-j1", *TABLE_TARGETS)
    proc = subprocess.Popen(
        cmd,
        cwd=workdir,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        start_new_session=True,
    )
    marker = workdir / "logs/masani2014/simulation/simulate_1-of-2.log"
    deadline = time.monotonic() + 120
    while not marker.exists() and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.05)
    assert proc.poll() is None, "the workflow finished before it could be killed"
    os.killpg(proc.pid, signal.SIGKILL)  # the whole process group, jobs included
    proc.wait()
    assert not (workdir / MASANI / "tables" / "simulation_covariances.csv").exists()
    snakemake(workdir, "--unlock")
    snakemake(workdir, "-j1", *TABLE_TARGETS)
    tables, local = table_hashes(workdir), table_hashes(small_run)
    for study in ("masani2014/simulation", "identification", "realdata/hbedb"):
        assert sum(f"results/{study}/tables/" in path for path in tables) >= 3, study
    assert tables == {path: local[path] for path in tables}  # each table, the same bits
    # a job killed inside a write left a temporary file; its rerun removed it
    hidden = (workdir / "results").rglob(".*")
    assert not [p for p in hidden if p.name != ".snakemake_timestamp"], "temporaries left"


def test_every_rule_leaves_its_own_benchmark_file(small_run):
    """bench/rule_resources.py (the docs' per-rule table) sees every rule, each
    benchmark file matched by exactly one rule's pattern.

    Snakemake samples memory at a job's start and every 0.5 s, so a job shorter than
    that has no measured memory (``NA``, or the launching shell's); only rules whose
    largest job ran for a second must have a peak RSS."""
    module = load_rule_resources()
    patterns = module.rule_patterns(REPO)
    declared = declared_rules()
    assert set(patterns) == declared
    table = module.rule_table(small_run, patterns)
    assert set(table["rule"]) == declared
    assert (table["wall_s_total"] > 0).all()
    assert table["peak_rss_mb"].notna().any(), "no rule's memory was read"
    long_running = table[table["wall_s_max_job"] >= 1.0]
    assert (long_running["peak_rss_mb"] > 0).all(), long_running
