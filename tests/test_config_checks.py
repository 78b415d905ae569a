"""The configuration checks and the typed settings, directly (no Snakemake)."""

from __future__ import annotations

import copy

import numpy as np
import pytest
import yaml
from snakemake_runs import REPO, small_config

from quietstance.studies.config import ConfigError, check_config, plain, schema_errors, validate
from quietstance.studies.lee2021.settings import DipCaseSettings, ScalarSettings
from quietstance.studies.masani2014.settings import (
    LoopSettings,
    RunSettings,
    ScreenSettings,
    noise_sd,
)

SCHEMA = yaml.safe_load((REPO / "workflow/schemas/config.schema.yaml").read_text())
FULL = yaml.safe_load((REPO / "config/config.yaml").read_text())
# the shipped HBEDB sample, wherever the test's working directory is
FULL["realdata"]["hbedb"]["source"] = str(REPO / "data/hbedb_sample")


def _edit(path: str, value):
    cfg = copy.deepcopy(FULL)
    *parents, leaf = path.split(".")
    node = cfg
    for key in parents:
        node = node[int(key)] if key.isdigit() else node[key]
    node[leaf] = value
    return cfg


@pytest.mark.parametrize("cfg", [FULL, small_config()], ids=["full", "small"])
def test_the_shipped_configs_pass_every_check(cfg):
    assert schema_errors(cfg, SCHEMA) == []
    assert check_config(cfg) == []
    validate(cfg, SCHEMA)


@pytest.mark.parametrize(
    ("path", "value", "keys"),
    [
        ("lee2021.scalar.n_samples", 12, ["lee2021.scalar.n_samples", "fig1.m_values"]),
        ("masani2014.simulation.run.dt", 0.003, ["run.dt", "loop.tau"]),
        (
            "masani2014.simulation.noise.time_constants.n3",
            [0.025],
            ["noise.design", "noise.time_constants"],
        ),
        (
            "masani2014.simulation.examples.configurations.0.kd",
            150,
            ["configurations.0.kd", "masani2014.simulation.grid.kd"],
        ),
        (
            "masani2014.simulation.examples.configurations.0.pendulum",
            "tallest",
            ["configurations.0.pendulum", "masani2014.simulation.pendulums"],
        ),
        (
            "masani2014.simulation.examples.configurations.0.noise_setting",
            7,
            ["configurations.0.noise_setting"],
        ),
        ("masani2014.simulation.examples.window", 500.0, ["examples.window", "run.duration"]),
        ("lee2021.dip.figures.fig4", "case3", ["lee2021.dip.figures.fig4", "lee2021.dip.cases"]),
        (
            "masani2014.simulation.noise_map.rho21",
            {"min": 1e5, "max": 10.0, "n": 40},
            ["noise_map.rho21", "min must be below max"],
        ),
        (
            "masani2014.simulation.noise.sd.n3",
            0.0,
            ["masani2014.simulation.noise.sd", "n3 = 0", "noise map"],
        ),
        (
            "identification.default_sensors",
            {"laser_d": 2.0e-5, "cop_ap": 5.0e-5},
            ["identification.default_sensors.laser_d", "identification.sensors.laser_d"],
        ),
        ("identification.fs", 120.0, ["identification.fs", "loop.tau"]),
        ("identification.variant", {"old": {"k": [750.0, 100.0]}}, ["identification.variant.old"]),
        (
            "identification.variant",
            {"elderly": {"b": [55000.0, 10000.0]}},  # mN m s/rad for N m s/rad
            ["identification.variant.elderly.b", "other units"],
        ),
        ("identification.durations", [1.0, 300.0], ["identification.durations", "too short"]),
    ],
    ids=[
        "lags",
        "delay-steps",
        "levels",
        "example-off-grid",
        "example-pendulum",
        "noise-setting",
        "window",
        "dip-figure-case",
        "map-axis-reversed",
        "map-zero-sd",
        "ident-default-off-grid",
        "ident-fs-tau",
        "ident-variant-group",
        "ident-variant-damping-units",
        "ident-short-trial",
    ],
)
def test_each_cross_key_check_names_both_keys(path, value, keys):
    cfg = _edit(path, value)
    assert schema_errors(cfg, SCHEMA) == []  # each value is fine on its own
    problems = check_config(cfg)
    assert len(problems) == 1, problems
    for key in keys:
        assert key in problems[0], (key, problems[0])
    with pytest.raises(ConfigError, match="Invalid configuration"):
        validate(cfg, SCHEMA)


def test_too_few_instruments_for_model_2_name_both_keys():
    cfg = _edit("identification.fs", 25.0)  # tau fs = 2: no lean lag in 3..2
    cfg["identification"]["model2"]["torque_lags"] = [1, 2]
    problems = check_config(cfg)
    assert len(problems) == 1, problems
    for key in ("identification.model2.torque_lags", "identification.fs", "2 instruments"):
        assert key in problems[0], (key, problems[0])
    cfg["identification"]["model2"]["torque_lags"] = [1, 2, 3, 5, 8]
    assert check_config(cfg) == []


def test_repeated_pendulum_names_are_refused():
    pendulums = FULL["masani2014"]["simulation"]["pendulums"]
    cfg = _edit("masani2014.simulation.pendulums", [pendulums[0], pendulums[0]])
    assert any("repeated names" in p for p in check_config(cfg))


def test_schema_errors_name_the_key():
    errors = schema_errors(_edit("lee2021.scalar.n_samples", -3), SCHEMA)
    assert errors == ["config key 'lee2021.scalar.n_samples': -3 is less than the minimum of 1"]


def test_plain_sorts_keys_so_that_reordered_configs_are_equal():
    a = {"b": 1, "a": {"y": [1, 2], "x": np.float64(0.5)}}
    b = {"a": {"x": 0.5, "y": [1, 2]}, "b": np.int64(1)}
    assert repr(plain(a)) == repr(plain(b))
    assert type(plain(b)["b"]) is int
    with pytest.raises(TypeError):
        plain({"a": object()})


def test_settings_round_trip_through_plain_params():
    sim = FULL["masani2014"]["simulation"]
    loop = LoopSettings.from_config(FULL["loop"])
    run = RunSettings.from_config(sim, FULL["posturography"]["differentiator"])
    scr = ScreenSettings.from_config(FULL["loop"]["screening"])
    for settings in (loop, run, scr):
        params = settings.params()
        assert list(params) == sorted(params)
        assert repr(plain(params)) == repr(params)  # already plain builtins
        assert type(settings)(**params) == settings
    assert loop.constants() == {"g": 9.81, "b": 5.0, "tau": 0.08, "derivative_n": np.inf}
    kwargs = run.run_plan_kwargs(loop)
    assert kwargs["stream"] == "masani2014_sim" and kwargs["dt"] == 0.001
    assert noise_sd(sim["noise"]) == [0.005, 4.5, 0.2]
    scalar = ScalarSettings.from_config(FULL["lee2021"]["scalar"])
    assert ScalarSettings(**scalar.params()) == scalar
    for case in FULL["lee2021"]["dip"]["cases"]:
        dip = DipCaseSettings.from_config(FULL["lee2021"]["dip"], case)
        assert DipCaseSettings(**dip.params()) == dip
        assert dip.n_steps == 9000


@pytest.mark.parametrize(
    ("build", "message"),
    [
        (lambda: LoopSettings(9.81, 5.0, -0.08, "ideal", 100.0), "tau must be > 0"),
        (lambda: LoopSettings(9.81, 5.0, 0.08, "wobbly", 100.0), "derivative form"),
        (lambda: LoopSettings(float("nan"), 5.0, 0.08, "ideal", 100.0), "g must be a finite"),
        (lambda: RunSettings(1, 0.001, -1.0, 0.0, 10.0, 4), "duration must be > 0"),
        (lambda: RunSettings(1, 0.001, 1.0, 0.0, 10.0, 1.5), "order must be an integer"),
        (lambda: ScreenSettings(5.0, -2.0, 1e-3, 300.0, 500), "gain_margin_db must be >= 0"),
        (lambda: ScreenSettings(5.0, 2.0, 300.0, 1e-3, 500), "must exceed omega_min"),
        (
            lambda: ScalarSettings(seed=1, a_values=[0.5, 1.2], g=1.0, h=1.0, n_samples=10),
            "|a| < 1",
        ),
    ],
)
def test_settings_refuse_impossible_values_naming_them(build, message):
    with pytest.raises((ValueError, TypeError), match=message.replace("|", r"\|")):
        build()


def test_run_settings_refuse_a_step_that_does_not_divide_the_delay():
    loop = LoopSettings(9.81, 5.0, 0.08, "ideal", 100.0)
    with pytest.raises(ValueError, match="whole number of steps"):
        RunSettings(1, 0.003, 1.0, 0.0, 10.0, 4).run_plan_kwargs(loop)
