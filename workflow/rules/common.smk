# Shared helpers: config validation, typed settings as plain params, the software env.
#
# The checks and the settings live in the library (quietstance.studies.config and the
# studies' settings modules), where they have their own unit tests; this file only
# calls them. Rule names follow <study>_<part>_<verb>[_<what>], one verb per kind of
# step: screen, plan, simulate, gather, measure, summarise, plot, draw, record,
# identify, judge.
import hashlib
import os
import sys

import yaml
from snakemake.exceptions import WorkflowError

# the library of this checkout (also what the installed, editable package points at)
sys.path.insert(0, os.path.join(workflow.basedir, "src"))

from quietstance.recordings import Plausibility, RecordingError, trial_files
from quietstance.recordings.hbedb import open_hbedb
from quietstance.studies.config import ConfigError, plain, validate
from quietstance.studies.config_sources import coerce_overrides, duplicate_keys
from quietstance.studies.realdata.hbedb import empty_selection
from quietstance.studies.lee2021.settings import DipCaseSettings, ScalarSettings
from quietstance.studies.masani2014.simulation.map_claims import (
    MAP_CLAIMS as NOISE_MAP_CLAIM_IDS,
)
from quietstance.studies.masani2014.settings import (
    LoopSettings,
    RunSettings,
    ScreenSettings,
    noise_sd,
)

QUIETSTANCE_ENV = "../../envs/quietstance.yaml"
# LibYAML's parser where PyYAML has it (the schema and the claims spec in 0.1 s, not 1 s)
SAFE_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
SCHEMA = os.path.join(workflow.basedir, "workflow/schemas/config.schema.yaml")


def config_files_used():
    """The config files this run read (every --configfile, then config/config.yaml of
    the working directory, the Snakefile's configfile:), each once."""
    seen = {}
    for f in map(str, workflow.configfiles):
        if os.path.isfile(f):
            seen.setdefault(os.path.abspath(f), f)
    return list(seen.values())


def validate_config(cfg):
    """Validate the config (duplicate keys of its files, the --config values Snakemake
    left as text, the schema, then cross-key checks); stop, naming the key."""
    with open(SCHEMA) as fh:
        schema = yaml.load(fh, Loader=SAFE_LOADER)
    problems = [p for f in config_files_used() for p in duplicate_keys(f)]
    problems += coerce_overrides(cfg, workflow.config_settings.config or {}, schema)
    try:
        if problems:
            raise ConfigError(problems)
        validate(cfg, schema, workdir=os.getcwd())  # the -d working directory
    except ConfigError as exc:
        raise WorkflowError(str(exc)) from None


validate_config(config)

# The loop shared by four studies (config key `loop`), as plain params.
LOOP = LoopSettings.from_config(config["loop"])
SCREEN = ScreenSettings.from_config(config["loop"]["screening"])
GAIN_MARGIN_READING = config["loop"]["screening"]["gain_margin_reading"]

LEE_SCALAR = config["lee2021"]["scalar"]
LEE_SCALAR_SETTINGS = ScalarSettings.from_config(LEE_SCALAR)
MASANI_SIM = config["masani2014"]["simulation"]
MASANI_RUN = RunSettings.from_config(
    MASANI_SIM, config["posturography"]["differentiator"]
)
MASANI_NOISE_SD = noise_sd(MASANI_SIM["noise"])
DIFFERENTIATOR = plain(config["posturography"]["differentiator"])


def dpi(block):
    """A study's figure resolution: its own plot.dpi, else the top-level plot.dpi."""
    return int(block.get("plot", {}).get("dpi", config["plot"]["dpi"]))


# The claims spec, read once at parse time. Rules receive the entries they judge as
# params (not the file as an input: an input path outside the working directory would
# be absolute and a moved checkout would rerun them); editing an entry reruns exactly
# the rules that judge it.
with open(os.path.join(workflow.basedir, "workflow/claims/claims.yaml")) as fh:
    CLAIMS = plain(yaml.load(fh, Loader=SAFE_LOADER))
MAP_CLAIMS = [c for c in CLAIMS if c["id"] in NOISE_MAP_CLAIM_IDS]


def claims_tables(wildcards):
    """The result tables that the claims spec reads."""
    return sorted({entry["ours"]["table"] for entry in CLAIMS if entry.get("ours")})


# The Masani experiment's recordings: the synthetic recorder's folder, or the user's.
MASANI_EXP = config["masani2014"]["experiment"]
MASANI_EXP_DIR = "results/masani2014/experiment"
MASANI_SYNTHETIC = MASANI_EXP["source"] == "synthetic"
MASANI_RECORDINGS = (
    f"{MASANI_EXP_DIR}/recordings"
    if MASANI_SYNTHETIC
    else os.path.expanduser(MASANI_EXP["source"])
)


def masani_cohort_table(wildcards):
    """The synthetic cohort's table (its noise mixes are marked on the noise map), or
    nothing when the experiment runs on real recordings."""
    return [f"{MASANI_EXP_DIR}/tables/cohort.csv"] if MASANI_SYNTHETIC else []


def masani_recording_files(wildcards):
    """The measure rule's inputs: the synthetic recorder's folder, or every data file of
    the user's folder (so that an added, removed or changed trial reruns the analysis).
    """
    if MASANI_SYNTHETIC:
        return [MASANI_RECORDINGS]
    return [str(p) for p in trial_files(MASANI_RECORDINGS)]


def file_contents(paths, folder):
    """Name (relative to `folder`), size and SHA-256 of each file, as a param: a rerun
    when any of them changes, even when a file is replaced with its mtime kept."""
    out = []
    for path in paths:
        with open(path, "rb") as fh:
            digest = hashlib.file_digest(fh, "sha256").hexdigest()
        out.append([os.path.relpath(path, folder), os.path.getsize(path), digest])
    return out


def masani_recording_contents():
    """Name, size and content hash of every file of the user's folder."""
    if MASANI_SYNTHETIC:
        return []
    return file_contents(trial_files(MASANI_RECORDINGS), MASANI_RECORDINGS)


# The real-data study's HBEDB folder: its metadata and the selected trial files.
REALDATA = config["realdata"]
HBEDB = REALDATA["hbedb"]
HBEDB_SOURCE = os.path.expanduser(HBEDB["source"])


def hbedb_selection(conditions=HBEDB, where="realdata.hbedb"):
    """The HBEDB folder opened at parse time (a bad folder stops the run before any job),
    with the vision and surface of `conditions` (the config block at key `where`)."""
    try:
        db = open_hbedb(
            HBEDB_SOURCE,
            vision=conditions["vision"],
            surface=conditions["surface"],
            group_column=HBEDB["group_column"],
            groups=HBEDB["groups"],
            plausibility=Plausibility(**plain(HBEDB["plausibility"])),
        )
    except (RecordingError, ValueError) as exc:
        # a selection the data refuse names its own key; anything else, the folder's
        key = getattr(exc, "argument", "source")
        block = where if key in ("vision", "surface") else "realdata.hbedb"
        raise WorkflowError(f"config key '{block}.{key}': {exc}") from None
    empty = empty_selection(db, HBEDB["group_column"])
    if empty:
        raise WorkflowError(
            f"Invalid configuration: config keys '{where}.vision' "
            f"{conditions['vision']} and '{where}.surface' {conditions['surface']} select "
            f"nothing in 'realdata.hbedb.source' ({HBEDB_SOURCE}): {empty}"
        )
    return db


HBEDB_DB = hbedb_selection()
HBEDB_FILES = [
    os.path.join(HBEDB_SOURCE, "BDSinfo.txt"),
    *map(str, HBEDB_DB.trials["path"]),
]
# what the HBEDB rules read, by content (their inputs' mtimes alone miss a file
# replaced with its mtime kept): the metadata's, then each selected trial's
HBEDB_CONTENTS = file_contents(HBEDB_FILES, HBEDB_SOURCE)


def check_scatter(name, key, n_items=None, items="items"):
    """Stop before any job unless the scatter `name` (config key `key`, or --set-scatter
    name=N) has 1..n_items chunks: an empty chunk would have nothing to measure."""
    n = len(getattr(scatter, name)("{scatteritem}"))
    where = f"config key '{key}' (or --set-scatter {name}=N)"
    if n < 1:
        raise WorkflowError(
            f"Invalid configuration: {where} is {n}; it must be at least 1"
        )
    if n_items is not None and n > n_items:
        raise WorkflowError(
            f"Invalid configuration: {where} is {n}, more chunks than the {n_items} "
            f"{items} to split: give 1..{n_items}"
        )
