"""The configuration checks and the typed settings, directly (no Snakemake)."""

from __future__ import annotations

import copy

import numpy as np
import pytest
import yaml
from snakemake_runs import REPO, make_workdir, small_config, snakemake

from quietstance.studies.config import (
    ConfigError,
    check_config,
    plain,
    schema_errors,
    validate,
)
from quietstance.studies.config_sources import coerce_overrides, duplicate_keys, yaml_syntax_error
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


@pytest.mark.bad_input(
    "config",
    "Keys of the simulation's run and examples, the figures, the noise map and the "
    "identification that contradict each other: `run.dt` not dividing τ, an example off "
    "the grid, a Fig. 4 case not in `lee2021.dip.cases`, too few samples for CR(m), a "
    "noise-map axis with min above max, `identification.fs` not holding τ in whole "
    "samples, a damping in mN m s/rad, an ML fit of more trials or longer ones than the "
    "identification simulates",
    "one message naming both keys, e.g. `config key 'masani2014.simulation.run.dt' is "
    "0.003 s, but the delay 'loop.tau' = 0.08 s must be a whole number of steps`",
)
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
        (
            "identification.ml.fits.1.n_trials",
            6,
            ["identification.ml.fits.1.n_trials", "identification.n_trials"],
        ),
        (
            "identification.ml.fits.0.duration",
            600.0,
            ["identification.ml.fits.0.duration", "identification.durations"],
        ),
        ("identification.ml.fits.3.name", "5x300_free", ["identification.ml.fits", "5x300_free"]),
        ("identification.ml.targets.coverage", [0.98, 0.9], ["identification.ml.targets.coverage"]),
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
        "ml-more-trials",
        "ml-longer-trials",
        "ml-fit-names",
        "ml-coverage-reversed",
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


@pytest.mark.bad_input(
    "config",
    "A value of the wrong type, a typo in a key, an empty list, a value out of range or "
    "not among the choices",
    "`config key '…': <what is wrong>`, e.g. `config key 'lee2021.scalar.fig1.n_trials': "
    "'five' is not of type 'integer'`, `config key 'lee2021.scalar.fig1': Additional "
    "properties are not allowed ('n_trial' was unexpected)`",
)
@pytest.mark.parametrize(
    ("path", "value", "message"),
    [
        ("lee2021.scalar.n_samples", -3, "-3 is less than the minimum of 1"),
        ("lee2021.scalar.fig1.n_trials", "five", "'five' is not of type 'integer'"),
        (
            "lee2021.scalar.fig1.n_trial",
            5,
            "Additional properties are not allowed ('n_trial' was unexpected)",
        ),
        ("lee2021.dip.sigma_e", [], "[] should be non-empty"),
        ("masani2014.simulation.noise.design", "random", "'random' is not one of"),
    ],
    ids=["out-of-range", "wrong-type", "typo-in-a-key", "empty-list", "not-a-choice"],
)
def test_each_kind_of_schema_error_names_the_key(path, value, message):
    key = path.rsplit(".", 1)[0] if "Additional" in message else path
    errors = schema_errors(_edit(path, value), SCHEMA)
    assert len(errors) == 1 and errors[0].startswith(f"config key '{key}': {message}"), errors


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


# ------------------------------------------------ class 4: --config values, duplicate keys


def _merged(overrides: dict) -> dict:
    """FULL with ``overrides`` merged in, as Snakemake's update_config does."""
    cfg = copy.deepcopy(FULL)

    def merge(into, given):
        for key, value in given.items():
            if isinstance(value, dict) and isinstance(into.get(key), dict):
                merge(into[key], value)
            else:
                into[key] = copy.deepcopy(value)

    merge(cfg, overrides)
    return cfg


@pytest.mark.bad_input(
    "config",
    "A nested value given with `--config`, which Snakemake delivers as text (`'1000.0'`, "
    "`'3'`, `'8e-2'`, `'true'`, a list of `'0.01'`)",
    "read as the number, integer, boolean or list the schema expects, then validated",
)
@pytest.mark.parametrize(
    ("overrides", "path", "value"),
    [
        (
            {"masani2014": {"experiment": {"protocol": {"fs": "1000.0"}}}},
            "masani2014.experiment.protocol.fs",
            1000.0,
        ),
        ({"masani2014": {"experiment": {"protocol": {"n_trials": "3"}}}}, "", None),
        (
            {"masani2014": {"simulation": {"plausibility": {"exclude": "true"}}}},
            "masani2014.simulation.plausibility.exclude",
            True,
        ),
        ({"loop": {"tau": "8e-2"}}, "loop.tau", 0.08),
        ({"lee2021": {"dip": {"sigma_e": ["0.01", "0.02"]}}}, "lee2021.dip.sigma_e", [0.01, 0.02]),
    ],
    ids=["fs", "n_trials", "boolean", "exponent", "list"],
)
def test_class4_nested_config_numbers_are_read_as_numbers(overrides, path, value):
    """Snakemake leaves nested --config values as text: they are numbers again, then valid."""
    cfg = _merged(overrides)
    assert coerce_overrides(cfg, overrides, SCHEMA) == []
    validate(cfg, SCHEMA)
    if path:
        node = cfg
        for key in path.split("."):
            node = node[key]
        assert node == value and type(node) is type(value)
    else:
        assert cfg["masani2014"]["experiment"]["protocol"]["n_trials"] == 3


@pytest.mark.bad_input(
    "config",
    "A `--config` value that is no number where one is expected (`fs: '1000 Hz'`, "
    "`n_trials: '2.5'`, `exclude: 'yes'`)",
    "`config key 'masani2014.experiment.protocol.fs' is '1000 Hz' (given with --config): "
    "expected a number` (`an integer`, `true or false`), quoting what you typed",
)
@pytest.mark.parametrize(
    ("overrides", "message"),
    [
        (
            {"masani2014": {"experiment": {"protocol": {"fs": "1000 Hz"}}}},
            "config key 'masani2014.experiment.protocol.fs' is '1000 Hz' (given with --config): "
            "expected a number",
        ),
        (
            {"masani2014": {"experiment": {"protocol": {"n_trials": "2.5"}}}},
            "config key 'masani2014.experiment.protocol.n_trials' is '2.5' (given with "
            "--config): expected an integer",
        ),
        (
            {"masani2014": {"simulation": {"plausibility": {"exclude": "yes"}}}},
            "config key 'masani2014.simulation.plausibility.exclude' is 'yes' (given with "
            "--config): expected true or false",
        ),
    ],
    ids=["unit", "fraction", "boolean"],
)
def test_class4_a_config_string_that_is_no_number_is_named_as_given(overrides, message):
    cfg = _merged(overrides)
    assert coerce_overrides(cfg, overrides, SCHEMA) == [message]


@pytest.mark.bad_input(
    "config",
    "Digits given with `--config` for a key that holds text (`source: '123'`), or a "
    'number written in quotes in the config file (`tau: "0.08"`)',
    "the digits stay text (a folder named `123`); the file's string is refused by the "
    "schema (`config key 'loop.tau': …`): only `--config` values are converted",
)
def test_class4_strings_of_the_config_file_and_string_keys_are_left_alone():
    overrides = {"masani2014": {"experiment": {"source": "123"}}}
    cfg = _merged(overrides)
    assert coerce_overrides(cfg, overrides, SCHEMA) == []
    assert cfg["masani2014"]["experiment"]["source"] == "123"  # a folder name stays text
    cfg = _merged({"loop": {"tau": "0.08"}})  # from the file itself, not --config
    coerce_overrides(cfg, {}, SCHEMA)
    assert any("'loop.tau'" in p for p in schema_errors(cfg, SCHEMA))


@pytest.mark.bad_input(
    "config",
    "A key written twice in one block of a config file (`tau: 0.08`, then `tau: 0.8`, "
    "under `loop:`)",
    "`config file '…': key 'loop.tau' appears twice, on lines … and … (YAML would keep "
    "the last silently): keep one`",
)
def test_class4_a_duplicated_key_is_named_with_both_lines(tmp_path):
    path = tmp_path / "config.yaml"
    text = (REPO / "config/config.yaml").read_text()
    path.write_text(text.replace("  tau: 0.08", "  tau: 0.08\n  tau: 0.8", 1))
    line = text.splitlines().index(next(t for t in text.splitlines() if t.startswith("  tau:")))
    assert duplicate_keys(path) == [
        f"config file '{path}': key 'loop.tau' appears twice, on lines {line + 1} and "
        f"{line + 2} (YAML would keep the last silently): keep one"
    ]


@pytest.mark.bad_input(
    "config",
    "A top-level block written twice (a second `plot:` pasted at the end of the file)",
    "`config file '…': key 'plot' appears twice, on lines … and …`, as for a key",
)
def test_class4_a_duplicated_top_level_block_is_named_with_both_lines(tmp_path):
    path = tmp_path / "config.yaml"
    text = (REPO / "config/config.yaml").read_text()
    lines = text.splitlines()
    path.write_text(text + "plot:\n  dpi: 100\n")
    first = lines.index("plot:") + 1
    problems = duplicate_keys(path)
    assert problems == [
        f"config file '{path}': key 'plot' appears twice, on lines {first} and "
        f"{len(lines) + 1} (YAML would keep the last silently): keep one"
    ]
    assert duplicate_keys(REPO / "config/config.yaml") == []
    assert duplicate_keys(REPO / "tests/data/small_config.yaml") == []


@pytest.mark.bad_input(
    "config",
    'A nested `--config` on the command line: `--config \'masani2014={"experiment": '
    '{"protocol": {"fs": 1000.0}}}\'`',
    "the run is planned as usual (never `'1000.0' is not of type 'number'`); `\"fs\": "
    "\"1kHz\"` stops it before any job with `… is '1kHz' (given with --config): expected a "
    "number`",
)
@pytest.mark.workflow
def test_class4_a_nested_config_override_runs_in_a_dry_run(tmp_path):
    workdir = make_workdir(tmp_path)
    proc = snakemake(
        workdir,
        "-n",
        "--config",
        'masani2014={"experiment": {"protocol": {"fs": 1000.0}}}',
    )
    assert "is not of type" not in proc.stdout + proc.stderr
    bad = snakemake(
        workdir,
        "-n",
        "--config",
        'masani2014={"experiment": {"protocol": {"fs": "1kHz"}}}',
        check=False,
    )
    assert bad.returncode != 0
    assert (
        "config key 'masani2014.experiment.protocol.fs' is '1kHz' (given with --config): "
        "expected a number" in bad.stdout + bad.stderr
    )


@pytest.mark.bad_input(
    "config",
    "A duplicated key in `config/config.yaml` or in a file given with `--configfile`",
    "Snakemake stops before any job, naming each file, the key and both lines (`config "
    "file '…': key 'loop.tau' appears twice, on lines 2 and 3`)",
)
@pytest.mark.workflow
def test_class4_duplicated_keys_of_the_config_files_stop_a_dry_run(tmp_path):
    workdir = make_workdir(tmp_path)
    config = workdir / "config" / "config.yaml"
    config.write_text(config.read_text() + "plot:\n  dpi: 100\n")
    extra = tmp_path / "extra.yaml"
    extra.write_text("loop:\n  tau: 0.08\n  tau: 0.09\n")
    proc = snakemake(workdir, "-n", "--configfile", str(extra), check=False)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0
    assert "config file 'config/config.yaml': key 'plot' appears twice" in out, out
    assert f"config file '{extra}': key 'loop.tau' appears twice, on lines 2 and 3" in out, out


@pytest.mark.bad_input(
    "config",
    "A `realdata.hbedb.vision` or `surface` for which the folder has no trial files "
    "(`vision: [Closed]` on a folder of the sample's eyes-open firm trials only)",
    "stops before any job: `config keys 'realdata.hbedb.vision' ['Closed'] and "
    "'realdata.hbedb.surface' …`, with what the metadata lists (`Closed/Firm (15), "
    "Closed/Foam (15)`) and what the folder's trial files are (`Open/Firm (15)`)",
)
@pytest.mark.workflow
def test_class3_a_vision_without_trial_files_stops_a_dry_run_naming_what_the_folder_has(tmp_path):
    import shutil

    import pandas as pd

    # the shipped sample's metadata and its 15 eyes-open firm trials (a partial download)
    sample, folder = REPO / "data/hbedb_sample", tmp_path / "open_firm"
    (folder / "data").mkdir(parents=True)
    shutil.copy(sample / "BDSinfo.txt", folder)
    info = pd.read_csv(sample / "BDSinfo.txt", sep="\t", encoding="latin-1")
    for trial in info.loc[(info["Vision"] == "Open") & (info["Surface"] == "Firm"), "Trial"]:
        shutil.copy(sample / f"data/{trial}.txt.gz", folder / "data")
    config = small_config()
    config["realdata"]["hbedb"].update(vision=["Closed"], source=str(folder))
    proc = snakemake(make_workdir(tmp_path, config), "-n", check=False)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0
    assert "config keys 'realdata.hbedb.vision' ['Closed'] and 'realdata.hbedb.surface'" in out
    assert "the metadata lists Closed/Firm (15), Closed/Foam (15)" in out, out
    assert "the folder's trial files are Open/Firm (15)" in out, out
    assert "Traceback" not in out


@pytest.mark.bad_input(
    "workflow",
    "`--set-scatter …=0` for any scatter (`masani2014_grid`, `realdata_hbedb`, "
    "`identification_subjects`)",
    "stops before any job, naming the config key: `config key "
    "'masani2014.simulation.run.chunks' (or --set-scatter masani2014_grid=N) is 0; it "
    "must be at least 1`",
)
@pytest.mark.workflow
@pytest.mark.parametrize(
    "scatter, key",
    [
        ("masani2014_grid", "masani2014.simulation.run.chunks"),
        ("realdata_hbedb", "realdata.hbedb.chunks"),
        ("identification_subjects", "identification.chunks"),
        ("identification_hbedb_ml", "identification.realdata_ml.chunks"),
    ],
)
def test_class3_every_scatter_refuses_zero_chunks(tmp_path, scatter, key):
    proc = snakemake(make_workdir(tmp_path), "-n", "--set-scatter", f"{scatter}=0", check=False)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0
    assert f"config key '{key}' (or --set-scatter {scatter}=N) is 0; it must be at least 1" in out
    assert "Traceback" not in out


@pytest.mark.bad_input(
    "workflow",
    "More chunks than HBEDB trials or cohort subjects (`realdata.hbedb.chunks: 16` for 15 "
    "trials), in the config or with `--set-scatter`",
    "stops before any job: `config key 'realdata.hbedb.chunks' (or --set-scatter "
    "realdata_hbedb=N) is 16, more chunks than the 15 selected trials to split: give "
    "1..15`",
)
@pytest.mark.workflow
@pytest.mark.parametrize(
    "path, scatter, n_items",
    [
        (("realdata", "hbedb", "chunks"), "realdata_hbedb", 15),
        (("identification", "chunks"), "identification_subjects", None),
        # the small config's 3 subjects x 2 conditions
        (("identification", "realdata_ml", "chunks"), "identification_hbedb_ml", 6),
    ],
)
def test_class3_more_chunks_than_items_are_refused_naming_the_key(tmp_path, path, scatter, n_items):
    config = small_config()
    if n_items is None:  # the cohort's subjects
        n_items = sum(int(g["n"]) for g in config["masani2014"]["experiment"]["groups"].values())
    block = config
    for k in path[:-1]:
        block = block[k]
    block[path[-1]] = n_items + 1
    workdir = make_workdir(tmp_path, config)
    key = ".".join(path)
    proc = snakemake(workdir, "-n", check=False)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0
    assert f"config key '{key}' (or --set-scatter {scatter}=N) is {n_items + 1}, more" in out, out
    assert f"give 1..{n_items}" in out
    block[path[-1]] = n_items
    workdir = make_workdir(tmp_path, config)
    assert snakemake(workdir, "-n", check=False).returncode == 0
    flag = snakemake(workdir, "-n", "--set-scatter", f"{scatter}={n_items + 1}", check=False)
    assert flag.returncode != 0 and "more chunks than" in flag.stdout + flag.stderr


@pytest.mark.bad_input(
    "config",
    "A config file that is no YAML: a tab in an indentation, an unclosed bracket",
    "stops before any job naming the file, line and column: `config file "
    "'config/config.yaml': not valid YAML at line 27, column 3: found character '\\t' that "
    "cannot start any token (YAML indents with spaces, never tabs)` (Snakemake's own "
    "message names no line)",
)
@pytest.mark.workflow
def test_a_config_file_that_is_no_yaml_is_named_with_its_line(tmp_path):
    workdir = make_workdir(tmp_path / "run")
    config = workdir / "config" / "config.yaml"
    lines = config.read_text().splitlines(keepends=True)
    at = next(i for i, line in enumerate(lines) if line.startswith("  ") and ":" in line)
    config.write_text("".join(lines[:at] + ["\t" + lines[at][2:]] + lines[at + 1 :]))
    proc = snakemake(workdir, "-n", check=False)
    out = proc.stdout + proc.stderr
    assert proc.returncode != 0
    assert f"config file 'config/config.yaml': not valid YAML at line {at + 1}, column 1" in out, (
        out
    )
    assert "never tabs" in out
    assert not (workdir / "results").exists()
    other = tmp_path / "other.yaml"
    other.write_text("loop: {tau: 0.08\n")
    assert "not valid YAML at line 2" in yaml_syntax_error(other)
    assert yaml_syntax_error(tmp_path / "missing.yaml") is None
