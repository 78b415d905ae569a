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


validate_config(config)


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
