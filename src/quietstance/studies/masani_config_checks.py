"""The configuration checks of Masani et al.'s simulation and cohort (Section 2, App. 2).

Studies layer: knows the shape of ``config/config.yaml``'s ``masani2014`` block; imports
only the standard library. Each check takes the whole configuration and the working
directory and yields one message per problem, naming the key; :mod:`.config_checks`
runs them in its order (:data:`MASANI_SIMULATION_CHECKS`).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator, Mapping
from pathlib import Path
from typing import Any

__all__ = ["MASANI_SIMULATION_CHECKS"]


def _masani_delay_steps(cfg: Mapping[str, Any], workdir: Path) -> Iterator[str]:
    """Check that the delay is a whole number of simulation steps."""
    sim, tau = cfg["masani2014"]["simulation"], cfg["loop"]["tau"]
    ratio = tau / sim["run"]["dt"]
    if abs(ratio - round(ratio)) > 1e-9 or round(ratio) < 1:
        yield (
            f"config key 'masani2014.simulation.run.dt' is {sim['run']['dt']} s, but the delay "
            f"'loop.tau' = {tau} s must be a whole number of steps"
        )


def _n_settings(sim: Mapping[str, Any]) -> int:
    """Count the noise settings of the simulation's design."""
    tcs = sim["noise"]["time_constants"]
    if sim["noise"]["design"] == "levels":
        return len(tcs["n1"])
    return len(tcs["n1"]) * len(tcs["n2"]) * len(tcs["n3"])


def _masani_noise_design(cfg: Mapping[str, Any], workdir: Path) -> Iterator[str]:
    """Check that the 'levels' design has as many levels for every noise."""
    noise = cfg["masani2014"]["simulation"]["noise"]
    tcs = noise["time_constants"]
    if noise["design"] == "levels" and not len(tcs["n1"]) == len(tcs["n2"]) == len(tcs["n3"]):
        yield (
            "config key 'masani2014.simulation.noise.design' is 'levels', which needs as many "
            "time constants in 'masani2014.simulation.noise.time_constants' for n1, n2 and n3"
        )


def _masani_noise_map(cfg: Mapping[str, Any], workdir: Path) -> Iterator[str]:
    """Check that the noise map's axes run upwards and its overall scale is defined."""
    sim = cfg["masani2014"]["simulation"]
    for axis in ("rho21", "rho32"):
        a = sim["noise_map"][axis]
        if not a["min"] < a["max"]:
            yield (
                f"config key 'masani2014.simulation.noise_map.{axis}' has min {a['min']} and "
                f"max {a['max']}: min must be below max"
            )
    zero = [k for k, v in sim["noise"]["sd"].items() if v <= 0]
    if zero:
        yield (
            f"config key 'masani2014.simulation.noise.sd' has {', '.join(zero)} = 0: the "
            "noise map's ratios sigma2/sigma1 and sigma3/sigma2 and its overall scale need "
            "every configured SD > 0"
        )


def _masani_pendulums(cfg: Mapping[str, Any], workdir: Path) -> Iterator[str]:
    """Check that pendulum names are unique and every body is possible (I >= m h^2)."""
    pendulums = cfg["masani2014"]["simulation"]["pendulums"]
    names = [p["name"] for p in pendulums]
    if len(set(names)) != len(names):
        yield "config key 'masani2014.simulation.pendulums' has repeated names"
    for i, p in enumerate(pendulums):
        point_mass = p["m"] * p["h"] ** 2
        if p["inertia"] < point_mass:
            where = f"masani2014.simulation.pendulums.{i}"
            yield (
                f"config key '{where}.inertia' is {p['inertia']} kg m^2, below m h^2 = "
                f"{point_mass:.4g} kg m^2 of '{where}.m' and '{where}.h': no body has less "
                "inertia about the ankle than its mass concentrated at its COM"
            )


def _masani_examples(cfg: Mapping[str, Any], workdir: Path) -> Iterator[str]:
    """Check that the examples lie in the grid and their window in the run."""
    sim = cfg["masani2014"]["simulation"]
    names = [p["name"] for p in sim["pendulums"]]
    n_settings = _n_settings(sim)
    for i, ex in enumerate(sim["examples"]["configurations"]):
        where = f"masani2014.simulation.examples.configurations.{i}"
        if ex["pendulum"] not in names:
            yield (
                f"config key '{where}.pendulum' is {ex['pendulum']!r}, not one of the "
                f"pendulums {names} of 'masani2014.simulation.pendulums'"
            )
        for key in ("kp", "ki", "kd", "k", "inv_omega_n"):
            if not any(abs(ex[key] - v) < 1e-12 for v in sim["grid"][key]):
                yield (
                    f"config key '{where}.{key}' is {ex[key]}, which is not in the grid "
                    f"'masani2014.simulation.grid.{key}' = {sim['grid'][key]}"
                )
        if ex["noise_setting"] >= n_settings:
            yield (
                f"config key '{where}.noise_setting' is {ex['noise_setting']}, but there are "
                f"only {n_settings} noise settings, numbered 0 to {n_settings - 1}"
            )
    if sim["examples"]["window"] > sim["run"]["duration"]:
        yield (
            "config key 'masani2014.simulation.examples.window' exceeds "
            "'masani2014.simulation.run.duration'"
        )


def _normal_cdf(x: float, mean: float, sd: float) -> float:
    """Return the normal CDF by math.erf (SciPy would add 0.5 s to every Snakemake start)."""
    return 0.5 * (1.0 + math.erf((x - mean) / (sd * math.sqrt(2.0))))


def _masani_cohort(cfg: Mapping[str, Any], workdir: Path) -> Iterator[str]:
    """Check each group's sizes and that its distributions put mass inside the bounds."""
    exp = cfg["masani2014"]["experiment"]
    for group, g in exp["groups"].items():
        where = f"masani2014.experiment.groups.{group}"
        if g["n_female"] > g["n"]:
            yield f"config key '{where}.n_female' is {g['n_female']}, more than '{where}.n'"
        for key in ("age", "height_cm", "weight_kg"):
            mean, sd = g[key]
            low, high = exp["bounds"][key]
            inside = (
                _normal_cdf(high, mean, sd) - _normal_cdf(low, mean, sd)
                if sd > 0
                else (float(low <= mean <= high))
            )
            if inside < 0.05:
                yield (
                    f"config key '{where}.{key}' is [mean {mean}, SD {sd}], which puts "
                    f"{100 * inside:.2g} % of its draws within the bounds [{low}, {high}] of "
                    f"'masani2014.experiment.bounds.{key}': a unit slip? (height in cm, "
                    "weight in kg, age in years)"
                )
        mean, sd = g["gains"]["inv_omega_n"]
        if not 0.05 <= mean <= 0.3:
            yield (
                f"config key '{where}.gains.inv_omega_n' has mean {mean} s, outside the "
                "0.05-0.3 s every drawn 1/wn is clipped to"
            )
    for key, (low, high) in exp["bounds"].items():
        if not low < high:
            yield f"config key 'masani2014.experiment.bounds.{key}' is [{low}, {high}]: low < high"


def _masani_trial_lengths(cfg: Mapping[str, Any], workdir: Path) -> Iterator[str]:
    """Check that the discarded ends leave data of every accepted trial."""
    exp = cfg["masani2014"]["experiment"]
    analysis = exp["analysis"]
    if 2 * analysis["discard_s"] >= analysis["min_duration_s"]:
        yield (
            f"config key 'masani2014.experiment.analysis.discard_s' is {analysis['discard_s']} s "
            f"at each end, which leaves nothing of a trial of "
            f"'masani2014.experiment.analysis.min_duration_s' = {analysis['min_duration_s']} s"
        )
    if exp["source"] == "synthetic" and exp["protocol"]["duration"] < analysis["min_duration_s"]:
        yield (
            f"config key 'masani2014.experiment.protocol.duration' is "
            f"{exp['protocol']['duration']} s, shorter than "
            f"'masani2014.experiment.analysis.min_duration_s' = {analysis['min_duration_s']} s: "
            "the analysis would refuse every synthetic trial"
        )
    elif exp["source"] == "synthetic":
        need = 2 * analysis["discard_s"] + analysis["min_duration_s"]
        if need > exp["protocol"]["duration"]:
            yield (
                f"config key 'masani2014.experiment.analysis.discard_s' is "
                f"{analysis['discard_s']} s at each end: with "
                f"'masani2014.experiment.analysis.min_duration_s' = "
                f"{analysis['min_duration_s']} s, a trial needs {need:g} s, longer than the "
                f"synthetic trials of 'masani2014.experiment.protocol.duration' = "
                f"{exp['protocol']['duration']} s"
            )


def _masani_lab_rate(cfg: Mapping[str, Any], workdir: Path) -> Iterator[str]:
    """Check that the delay is a whole number of the lab's samples."""
    fs, tau = cfg["masani2014"]["experiment"]["protocol"]["fs"], cfg["loop"]["tau"]
    steps = tau * fs
    if abs(steps - round(steps)) > 1e-6 or round(steps) < 1:
        yield (
            f"config key 'masani2014.experiment.protocol.fs' is {fs} Hz, but the delay "
            f"'loop.tau' = {tau} s must be a whole number of its samples (tau fs = "
            f"{steps:.6g}): give a rate that is a multiple of {1 / tau:g} Hz"
        )


HBEDB_TRIAL_S = 60.0
"""Length of every HBEDB trial (s): the database's protocol records 60 s per trial
(Santos & Duarte 2016; the files of the shipped sample)."""


def _hbedb_trial_lengths(cfg: Mapping[str, Any], workdir: Path) -> Iterator[str]:
    """Check that the HBEDB's discarded ends leave min_duration_s of every 60-s trial."""
    hbedb = cfg.get("realdata", {}).get("hbedb")
    if not hbedb:
        return
    analysis = hbedb["analysis"]
    discard, shortest = analysis["discard_s"], analysis["min_duration_s"]
    if 2 * discard + shortest > HBEDB_TRIAL_S:
        yield (
            f"config key 'realdata.hbedb.analysis.discard_s' is {discard} s at each end: "
            f"with 'realdata.hbedb.analysis.min_duration_s' = {shortest} s, a trial needs "
            f"2 x {discard} + {shortest} = {2 * discard + shortest:g} s, longer than the "
            f"HBEDB's {HBEDB_TRIAL_S:g}-s trials (discard_s at most "
            f"{(HBEDB_TRIAL_S - shortest) / 2:g} s)"
        )


MASANI_SIMULATION_CHECKS: list[Callable[[Mapping[str, Any], Path], Iterator[str]]] = [
    _masani_delay_steps,
    _masani_noise_design,
    _masani_noise_map,
    _masani_pendulums,
    _masani_examples,
    _masani_cohort,
    _masani_trial_lengths,
    _masani_lab_rate,
    _hbedb_trial_lengths,
]
"""The checks of this module, in the order they run."""
