"""The configuration checks JSON Schema cannot express, one function per rule.

Studies layer: knows the shape of ``config/config.yaml``; imports only the standard library. Each
check takes the whole configuration and the working directory and yields one message
per problem, naming the key (and, for a constraint between keys, both keys) and what
was expected. :func:`quietstance.studies.config.check_config` runs them all
(:data:`CHECKS`), in order, before any job runs. The checks of Masani et al.'s
simulation and cohort are in :mod:`.masani_config_checks`.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator, Mapping
from pathlib import Path
from typing import Any

from .masani_config_checks import MASANI_SIMULATION_CHECKS

__all__ = ["CHECKS", "COM_VALIDATION_MIN_S", "OUTPUT_FOLDERS", "input_folders"]

Check = Callable[[Mapping[str, Any], Path], Iterator[str]]
CHECKS: list[Check] = []
"""Every check, in the order they run."""

OUTPUT_FOLDERS = ("results", "logs", "benchmarks", ".snakemake")
"""The workflow's output folders, relative to its working directory."""


COM_VALIDATION_MIN_S = 12.0
"""Shortest COM-validation trial (s): the 1 s discarded at each end (the filters' edges,
``validate_com_estimators``' ``discard``) and the 10 s compared
(:data:`quietstance.studies.realdata.com_validation.MIN_COMPARED_S`)."""

MAX_PASSIVE_DAMPING = 500.0
"""Largest mean passive damping a cohort variant may draw (N m s/rad): five times the
largest intrinsic ankle damping reported for standing (about 100)."""


def _check(func: Check) -> Check:
    """Register a check."""
    CHECKS.append(func)
    return func


def _walk(node: Any, path: str = "") -> Iterator[tuple[str, Any]]:
    """Yield (dotted key, value) of every leaf of a nested config."""
    if isinstance(node, Mapping):
        for key, value in node.items():
            yield from _walk(value, f"{path}.{key}" if path else str(key))
    elif isinstance(node, list):
        for i, value in enumerate(node):
            yield from _walk(value, f"{path}.{i}")
    else:
        yield path, node


@_check
def _finite_numbers(cfg: Mapping[str, Any], workdir: Path) -> Iterator[str]:
    """Check that every number is finite (YAML's .nan and .inf pass the schema)."""
    for key, value in _walk(cfg):
        if isinstance(value, float) and not math.isfinite(value):
            yield f"config key '{key}' is {value}, but every number must be finite"


def _repeats(values: list[Any]) -> list[Any]:
    """Return the values that occur more than once (numbers compared as floats)."""
    seen, repeated = set(), []
    for v in values:
        key = float(v) if isinstance(v, (int, float)) and not isinstance(v, bool) else repr(v)
        if key in seen and v not in repeated:
            repeated.append(v)
        seen.add(key)
    return repeated


@_check
def _no_repeated_levels(cfg: Mapping[str, Any], workdir: Path) -> Iterator[str]:
    """Check that level and grid lists repeat no value (a repeat would count twice)."""
    sim = cfg["masani2014"]["simulation"]
    lists = {
        "lee2021.scalar.a_values": cfg["lee2021"]["scalar"]["a_values"],
        "lee2021.scalar.fig1.sigma_r": cfg["lee2021"]["scalar"]["fig1"]["sigma_r"],
        "lee2021.scalar.fig1.m_values": cfg["lee2021"]["scalar"]["fig1"]["m_values"],
        "lee2021.scalar.fig2.m_values": cfg["lee2021"]["scalar"]["fig2"]["m_values"],
        "lee2021.scalar.fig2.n_trials_values": cfg["lee2021"]["scalar"]["fig2"]["n_trials_values"],
        "lee2021.dip.sigma_e": cfg["lee2021"]["dip"]["sigma_e"],
        "lee2021.dip.sigma_v": cfg["lee2021"]["dip"]["sigma_v"],
        "masani2014.simulation.sensitivity.scales": sim["sensitivity"]["scales"],
        **{f"masani2014.simulation.grid.{k}": v for k, v in sim["grid"].items()},
    }
    for key, values in lists.items():
        repeated = _repeats(list(values))
        if repeated:
            yield f"config key '{key}' repeats {repeated}: each level must appear once"
    tcs = sim["noise"]["time_constants"]
    design = sim["noise"]["design"]
    for source in ("n1", "n2", "n3"):  # as the plan refuses them, in either design
        repeated = _repeats(list(tcs[source]))
        if repeated:
            twice = (
                "the factorial design would simulate those settings twice"
                if design == "factorial"
                else "each level of a noise must appear once (in the 'levels' design too)"
            )
            yield (
                f"config key 'masani2014.simulation.noise.time_constants.{source}' repeats "
                f"{repeated}: {twice}"
            )
    bodies = [(p["h"], p["m"], p["inertia"]) for p in sim["pendulums"]]
    if _repeats(bodies):
        yield (
            "config key 'masani2014.simulation.pendulums' lists the same body (h, m, inertia) "
            f"twice: {_repeats(bodies)}"
        )
    examples = [tuple(sorted(e.items())) for e in sim["examples"]["configurations"]]
    if _repeats(examples):
        yield "config key 'masani2014.simulation.examples.configurations' repeats a configuration"


@_check
def _lee_scalar_lags(cfg: Mapping[str, Any], workdir: Path) -> Iterator[str]:
    """Check that CR(m) with the largest m has its lags (up to m + 1 < n_samples)."""
    scalar = cfg["lee2021"]["scalar"]
    longest_lag = (
        max(
            max(scalar["fig1"]["m_values"]),
            max(scalar["fig2"]["m_values"]),
            scalar["fig2"]["m_fixed"],
        )
        + 1
    )
    if scalar["n_samples"] <= longest_lag + 1:
        yield (
            f"config key 'lee2021.scalar.n_samples' is {scalar['n_samples']}, but CR(m) with "
            f"the largest m (lee2021.scalar.fig1.m_values, fig2.m_values, fig2.m_fixed) needs "
            f"lags up to {longest_lag}: n_samples must be at least {longest_lag + 2}"
        )


@_check
def _lee_dip(cfg: Mapping[str, Any], workdir: Path) -> Iterator[str]:
    """Check that each DIP figure names a case and the trials hold CR(m)'s lags."""
    dip = cfg["lee2021"]["dip"]
    for fig, case in dip["figures"].items():
        if case not in dip["cases"]:
            yield (
                f"config key 'lee2021.dip.figures.{fig}' is {case!r}, not one of the cases "
                f"{sorted(dip['cases'])} of 'lee2021.dip.cases'"
            )
    n_steps = round(dip["duration"] / dip["dt"])
    need = max(dip["m"], dip["yw_max_order"]) + 3
    if n_steps < need:
        yield (
            f"config key 'lee2021.dip.duration' / 'lee2021.dip.dt' gives {n_steps} samples per "
            f"trial, fewer than the {need} that CR(m) ('lee2021.dip.m') and the Yule-Walker "
            "orders ('lee2021.dip.yw_max_order') need"
        )


CHECKS.extend(MASANI_SIMULATION_CHECKS)  # in their place among the checks


@_check
def _differentiator_below_nyquist(cfg: Mapping[str, Any], workdir: Path) -> Iterator[str]:
    """Check that the differentiator's cut-off lies below every Nyquist frequency it meets."""
    cutoff = cfg["posturography"]["differentiator"]["cutoff_hz"]
    rates = {
        "masani2014.simulation.run.dt": 1.0 / cfg["masani2014"]["simulation"]["run"]["dt"],
        "masani2014.experiment.protocol.fs": cfg["masani2014"]["experiment"]["protocol"]["fs"],
    }
    for key, fs in rates.items():
        if not cutoff < fs / 2:
            yield (
                f"config key 'posturography.differentiator.cutoff_hz' is {cutoff} Hz, not below "
                f"the Nyquist frequency {fs / 2:g} Hz of '{key}'"
            )


@_check
def _screen_grid_reaches_far_enough(cfg: Mapping[str, Any], workdir: Path) -> Iterator[str]:
    """Check that the screen's grid ends where |L| < 0.5 for the grid's strongest loop."""
    sim, loop = cfg["masani2014"]["simulation"], cfg["loop"]
    w = loop["screening"]["omega_max"]
    grid = sim["grid"]
    n = loop["derivative"]["filter_n"] if loop["derivative"]["form"] == "filtered" else w
    num = max(grid["kp"]) + max(grid["ki"]) / w + max(grid["kd"]) * min(w, n)
    num += max(grid["k"]) + loop["b"] * w
    for i, p in enumerate(sim["pendulums"]):
        den = p["inertia"] * w**2 - p["m"] * loop["g"] * p["h"]
        if den <= 0 or num / den >= 0.5:
            yield (
                f"config key 'loop.screening.omega_max' is {w} rad/s, where the "
                f"loop gain of the strongest gains of 'masani2014.simulation.grid' on pendulum "
                f"{i} may still exceed 0.5: raise omega_max"
            )
            break


@_check
def _com_validation_rates(cfg: Mapping[str, Any], workdir: Path) -> Iterator[str]:
    """Check that every validation rate is the lab's rate divided by a whole number."""
    fs = cfg["masani2014"]["experiment"]["protocol"]["fs"]
    for rate in cfg["realdata"]["com_validation"]["rates"]:
        step = fs / rate
        if abs(step - round(step)) > 1e-9 or round(step) < 1 or rate <= 20:
            yield (
                f"config key 'realdata.com_validation.rates' has {rate} Hz, which is not "
                f"'masani2014.experiment.protocol.fs' = {fs} Hz divided by a whole number "
                "(and above the 10 Hz low-pass's 20 Hz)"
            )


@_check
def _com_validation_duration(cfg: Mapping[str, Any], workdir: Path) -> Iterator[str]:
    """Check that the COM validation's trials leave the estimators something to compare."""
    duration = cfg["realdata"]["com_validation"]["duration"]
    if duration < COM_VALIDATION_MIN_S:
        yield (
            f"config key 'realdata.com_validation.duration' is {duration} s, too short for "
            f"the COM estimators: 1 s is discarded at each end (the filters' edges) and "
            f"10 s are compared; give at least {COM_VALIDATION_MIN_S:g} s"
        )


@_check
def _bounds_are_ordered(cfg: Mapping[str, Any], workdir: Path) -> Iterator[str]:
    """Check that every (low, high) plausibility bound has low < high."""
    blocks = {
        "masani2014.experiment.plausibility": cfg["masani2014"]["experiment"]["plausibility"],
        "realdata.hbedb.plausibility": cfg["realdata"]["hbedb"]["plausibility"],
    }
    for where, block in blocks.items():
        for key, value in block.items():
            if isinstance(value, list) and not value[0] < value[1]:
                yield f"config key '{where}.{key}' is {value}: the low bound must be below the high"


@_check
def _identification(cfg: Mapping[str, Any], workdir: Path) -> Iterator[str]:
    """Check the identification study against the cohort and its own grids."""
    ident = cfg.get("identification")
    if not ident:
        return
    where = "identification"
    for key in ("laser_d", "cop_ap"):
        value = ident["default_sensors"][key]
        if not any(
            math.isclose(value, v, rel_tol=1e-12, abs_tol=0.0) for v in ident["sensors"][key]
        ):
            yield (
                f"config key '{where}.default_sensors.{key}' is {value}, which is not a value of "
                f"'{where}.sensors.{key}' {ident['sensors'][key]}"
            )
    tau = cfg["loop"]["tau"]
    steps = tau * ident["fs"]
    if abs(steps - round(steps)) > 1e-6 or round(steps) < 2:
        yield (
            f"config key '{where}.fs' is {ident['fs']} Hz: the delay "
            f"'loop.tau' ({tau} s) must be a whole number (>= 2) of samples"
        )
    lags = ident["model2"]["torque_lags"]
    foh = ident["model2"].get("hold", "foh") == "foh"  # lean lags 3..tau fs (- 1: FOH)
    n_instruments = max(int(round(steps)) - 2 - foh, 0) + len(lags)
    if n_instruments < 5:
        last = "tau fs - 1" if foh else "tau fs"
        yield (
            f"config key '{where}.model2.torque_lags' ({lags}) and '{where}.fs' "
            f"({ident['fs']} Hz) give model 2's instrumental estimator {n_instruments} "
            f"instruments (the lean at lags 3..{last}, the torque at these lags) for its 5 "
            "gains: give more torque lags or a higher rate"
        )
    recording = ident.get("recording", {})
    fs_ok = abs(steps - round(steps)) <= 1e-6 and round(steps) >= 2  # else said above
    if recording.get("design") == "lab" and fs_ok:
        dt, fs = recording["dt"], ident["fs"]
        for what, value, key in (("1/fs", 1.0 / fs, f"{where}.fs"), ("the delay", tau, "loop.tau")):
            ratio = value / dt
            if abs(ratio - round(ratio)) > 1e-6 or round(ratio) < 1:
                yield (
                    f"config key '{where}.recording.dt' is {dt} s: {what} ('{key}', "
                    f"{value:g} s) must be a whole number of simulation steps"
                )
        cutoff = recording["lowpass"]["cutoff_hz"]
        if cutoff >= fs / 2:
            yield (
                f"config key '{where}.recording.lowpass.cutoff_hz' is {cutoff} Hz: the "
                f"lab's low-pass must lie below fs / 2 ({fs / 2:g} Hz)"
            )
    for group, gains in ident["variant"].items():
        mean_b = gains.get("b", [0.0])[0]
        if not 0.0 <= mean_b <= MAX_PASSIVE_DAMPING:
            yield (
                f"config key '{where}.variant.{group}.b' has mean {mean_b}: a passive damping "
                f"must lie in 0..{MAX_PASSIVE_DAMPING} N m s/rad (intrinsic ankle damping is "
                "reported between about 1 and 100 N m s/rad; is it in other units?)"
            )
    groups = cfg["masani2014"]["experiment"]["groups"]
    for group in ident["variant"]:
        if group not in groups:
            yield (
                f"config key '{where}.variant.{group}' names no group of "
                f"'masani2014.experiment.groups' ({', '.join(groups)})"
            )
    grid = ident["model2"]["inv_omega_n_grid"]
    if grid["n"] > 1 and not grid["min"] < grid["max"]:
        yield (
            f"config key '{where}.model2.inv_omega_n_grid' has min {grid['min']} and max "
            f"{grid['max']}: min must be below max"
        )
    yield from _identification_ml(ident)
    need = (
        ident["model2"]["discard_s"]
        + tau
        + (max(ident["model2"]["torque_lags"]) + ident["model1"]["m"] + 20) / ident["fs"]
    )
    short = min(ident["durations"])
    if short <= 2 * need:
        yield (
            f"config key '{where}.durations' has a {short}-s trial, too short: the discarded "
            f"start, the delay and the lags take {need:.2f} s of it (give at least "
            f"{2 * need:.1f} s)"
        )


def _identification_ml(ident: Mapping[str, Any]) -> Iterator[str]:
    """Check the ML fits against the trials the identification simulates."""
    where = "identification.ml"
    ml = ident.get("ml")
    if not ml:
        return
    names = [fit["name"] for fit in ml["fits"]]
    repeated = _repeats(names)
    if repeated:
        yield f"config key '{where}.fits' repeats the fit names {repeated}: each names one fit"
    longest = max(ident["durations"])
    for i, fit in enumerate(ml["fits"]):
        if fit["n_trials"] > ident["n_trials"]:
            yield (
                f"config key '{where}.fits.{i}.n_trials' is {fit['n_trials']}, but "
                f"'identification.n_trials' simulates only {ident['n_trials']} trials"
            )
        if fit["duration"] > longest:
            yield (
                f"config key '{where}.fits.{i}.duration' is {fit['duration']} s, longer than the "
                f"trials 'identification.durations' simulates (at most {longest} s)"
            )
    low, high = ml["targets"]["coverage"]
    if not low < high:
        yield (
            f"config key '{where}.targets.coverage' is {[low, high]}: the low bound must be "
            "below the high"
        )


def input_folders(cfg: Mapping[str, Any]) -> list[tuple[str, str]]:
    """List the configuration's input folders as (key, path): the user's data.

    Parameters
    ----------
    cfg : mapping
        The whole configuration.

    Returns
    -------
    list of (str, str)
        Each data folder's config key and its path as written.

    Examples
    --------
    >>> input_folders({"masani2014": {"experiment": {"source": "/data/lab"}}})
    [('masani2014.experiment.source', '/data/lab')]
    >>> input_folders({"masani2014": {"experiment": {"source": "synthetic"}},
    ...                "realdata": {"hbedb": {"source": "data/hbedb_sample"}}})
    [('realdata.hbedb.source', 'data/hbedb_sample')]
    """
    out = []
    source = cfg["masani2014"]["experiment"]["source"]
    if source != "synthetic":
        out.append(("masani2014.experiment.source", source))
    hbedb = cfg.get("realdata", {}).get("hbedb")
    if hbedb:
        out.append(("realdata.hbedb.source", hbedb["source"]))
    return out


@_check
def _inputs_are_not_outputs(cfg: Mapping[str, Any], workdir: Path) -> Iterator[str]:
    """Check that no data folder is, contains or lies inside an output folder."""
    outputs = [(workdir / name).resolve() for name in OUTPUT_FOLDERS]
    for key, raw in input_folders(cfg):
        folder = (workdir / Path(raw).expanduser()).resolve()
        for out in outputs:
            if folder == out or out in folder.parents or folder in out.parents:
                relation = (
                    "is"
                    if folder == out
                    else ("lies inside" if out in folder.parents else "contains")
                )
                yield (
                    f"config key '{key}' is {raw!r}, which {relation} the output folder "
                    f"{out}: a rerun (-F, --delete-all-output) could delete or overwrite your "
                    "data; keep recordings outside results/, logs/, benchmarks/ and "
                    ".snakemake/ (for the synthetic cohort, write source: synthetic)"
                )
                break
        else:
            if not folder.is_dir():
                yield f"config key '{key}' is {raw!r}, which is not a folder ({folder})"


# --- (ours) the HBEDB by spectral maximum likelihood (identification.realdata_ml)
@_check
def _identification_realdata_ml(cfg: Mapping[str, Any], workdir: Path) -> Iterator[str]:
    """Check that the readings fitted per trial are among the pooled fits' readings."""
    ml = cfg.get("identification", {}).get("realdata_ml")
    if not ml:
        return
    where = "identification.realdata_ml"
    extra = [r for r in ml["trial_readings"] if r not in ml["readings"]]
    if extra:
        yield (
            f"config key '{where}.trial_readings' has {extra}, not in '{where}.readings' "
            f"{ml['readings']}: a trial's fit starts from its pooled fit of the same reading"
        )
