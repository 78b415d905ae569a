# Shared helpers: config validation and the pinned software environment.
import os

import yaml
from snakemake.exceptions import WorkflowError
from snakemake.utils import validate

QUIETSTANCE_ENV = "../../envs/quietstance.yaml"


def validate_config(cfg):
    """Validate the config against the schema; stop, naming the key, if it is wrong."""
    import jsonschema

    try:
        validate(cfg, schema="../schemas/config.schema.yaml", set_default=False)
    except Exception as exc:
        schema_path = os.path.join(
            workflow.basedir, "workflow/schemas/config.schema.yaml"
        )
        with open(schema_path) as fh:
            schema = yaml.safe_load(fh)
        errors = sorted(
            jsonschema.Draft202012Validator(schema).iter_errors(cfg),
            key=lambda e: list(e.absolute_path),
        )
        lines = [
            f"  - config key '{'.'.join(str(p) for p in e.absolute_path) or '<top level>'}': "
            f"{e.message}"
            for e in errors
        ] or [f"  - {exc}"]
        raise WorkflowError(
            "Invalid configuration (see workflow/schemas/config.schema.yaml):\n"
            + "\n".join(lines)
        ) from None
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
        raise WorkflowError(
            "Invalid configuration: config key 'lee2021.scalar.n_samples' is "
            f"{scalar['n_samples']}, but CR(m) with the largest m needs lags up to "
            f"{longest_lag}: n_samples must be at least {longest_lag + 2}."
        )


def check_masani(cfg):
    """Checks the schema cannot express; each names the key."""
    sim = cfg["masani2014"]["simulation"]
    run = sim["run"]
    ratio = sim["tau"] / run["dt"]
    if abs(ratio - round(ratio)) > 1e-9 or round(ratio) < 1:
        raise WorkflowError(
            "Invalid configuration: config key 'masani2014.simulation.run.dt' is "
            f"{run['dt']} s, but the delay tau = {sim['tau']} s must be a whole number of "
            "steps."
        )
    tcs = sim["noise"]["time_constants"]
    if sim["noise"]["design"] == "levels" and not len(tcs["n1"]) == len(
        tcs["n2"]
    ) == len(tcs["n3"]):
        raise WorkflowError(
            "Invalid configuration: config key 'masani2014.simulation.noise.design' is "
            "'levels', which needs as many time constants for n1, n2 and n3."
        )
    names = [p["name"] for p in sim["pendulums"]]
    if len(set(names)) != len(names):
        raise WorkflowError(
            "Invalid configuration: config key 'masani2014.simulation.pendulums' has "
            "repeated names."
        )
    ex_cfg = sim["examples"]
    n_settings = (
        len(tcs["n1"])
        if sim["noise"]["design"] == "levels"
        else len(tcs["n1"]) * len(tcs["n2"]) * len(tcs["n3"])
    )
    for i, ex in enumerate(ex_cfg["configurations"]):
        where = f"masani2014.simulation.examples.configurations.{i}"
        if ex["pendulum"] not in names:
            raise WorkflowError(
                f"Invalid configuration: config key '{where}.pendulum' is "
                f"{ex['pendulum']!r}, not one of the pendulums {names}."
            )
        for key in ("kp", "ki", "kd", "k", "inv_omega_n"):
            if not any(abs(ex[key] - v) < 1e-12 for v in sim["grid"][key]):
                raise WorkflowError(
                    f"Invalid configuration: config key '{where}.{key}' is {ex[key]}, "
                    f"which is not in the grid {sim['grid'][key]}."
                )
        if ex["noise_setting"] >= n_settings:
            raise WorkflowError(
                f"Invalid configuration: config key '{where}.noise_setting' is "
                f"{ex['noise_setting']}, but there are only {n_settings} noise settings."
            )
    if ex_cfg["window"] > run["duration"]:
        raise WorkflowError(
            "Invalid configuration: config key 'masani2014.simulation.examples.window' "
            "exceeds run.duration."
        )


validate_config(config)
check_masani(config)


LEE_SCALAR = config["lee2021"]["scalar"]


def lee_scalar_common():
    """The keys shared by both scalar experiments, as plain Python values.

    chunk_iterations is not among them: it bounds memory only, so it reaches the
    simulate rules as a resource, which (unlike params) triggers no rerun.
    """
    return {
        "seed": int(LEE_SCALAR["seed"]),
        "a_values": [float(a) for a in LEE_SCALAR["a_values"]],
        "g": float(LEE_SCALAR["g"]),
        "h": float(LEE_SCALAR["h"]),
        "n_samples": int(LEE_SCALAR["n_samples"]),
    }


MASANI_SIM = config["masani2014"]["simulation"]
DIFFERENTIATOR = config["posturography"]["differentiator"]


def masani_controller_params():
    """The loop constants (g, b, tau, derivative) shared by the Masani simulation and
    the synthetic cohort's subjects (plain values; quietstance.simulate.loop_constants).
    """
    return {
        "g": float(MASANI_SIM["g"]),
        "b": float(MASANI_SIM["b"]),
        "tau": float(MASANI_SIM["tau"]),
        "derivative": dict(MASANI_SIM["derivative"]),
    }


def masani_loop_params():
    """The pendulums and loop constants of the Masani simulation rules (plain values)."""
    return {
        "pendulums": [dict(p) for p in MASANI_SIM["pendulums"]]
    } | masani_controller_params()


def masani_run_params():
    """Seed, run lengths and the differentiator of the Masani simulations."""
    return {
        "seed": int(MASANI_SIM["seed"]),
        "dt": float(MASANI_SIM["run"]["dt"]),
        "duration": float(MASANI_SIM["run"]["duration"]),
        "transient": float(MASANI_SIM["run"]["transient"]),
        "differentiator": dict(DIFFERENTIATOR),
    }


def masani_noise_sd():
    """The noise SDs (n1 rad, n2 N m, n3 N m) as a plain list."""
    sd = MASANI_SIM["noise"]["sd"]
    return [float(sd["n1"]), float(sd["n2"]), float(sd["n3"])]


def masani_screen_params():
    """The screening keys that change its result (not the reading, which only selects)."""
    scr = MASANI_SIM["screening"]
    return {
        key: float(scr[key])
        for key in ("phase_margin_deg", "gain_margin_db", "omega_min", "omega_max")
    } | {"points_per_decade": int(scr["points_per_decade"])}


CLAIMS_SPEC = "workflow/claims/claims.yaml"


def claims_tables(wildcards):
    """The result tables that the claims spec reads."""
    with open(os.path.join(workflow.basedir, CLAIMS_SPEC)) as fh:
        spec = yaml.safe_load(fh)
    return sorted({entry["ours"]["table"] for entry in spec if entry.get("ours")})


def lee_dip_params(case):
    """The DIP keys of one LQR case as plain values."""
    dip = config["lee2021"]["dip"]
    return {
        "case": case,
        "seed": int(dip["seed"]),
        "body": {k: float(v) for k, v in dip["body"].items()},
        "q_diag": [float(v) for v in dip["cases"][case]["q_diag"]],
        "r_diag": [float(v) for v in dip["cases"][case]["r_diag"]],
        "sigma_e": [float(v) for v in dip["sigma_e"]],
        "sigma_eta": float(dip["sigma_eta"]),
        "sigma_v": [float(v) for v in dip["sigma_v"]],
        "n_trials": int(dip["n_trials"]),
        "duration": float(dip["duration"]),
        "dt": float(dip["dt"]),
        "iterations": int(dip["iterations"]),
        "m": int(dip["m"]),
        "yw_max_order": int(dip["yw_max_order"]),
    }
