"""The workflow's configuration: schema errors, cross-key checks and plain params.

Studies layer: knows the shape of ``config/config.yaml`` (every study's block); imports
the tools and jsonschema. The Snakefile calls :func:`validate` before any job runs, so
a wrong value stops the run with a message that names the key (and, for a constraint
between keys, both keys). JSON Schema checks each key on its own; the checks here are
those it cannot express.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from .config_checks import CHECKS

__all__ = [
    "MOVED_KEYS",
    "MOVE_REASONS",
    "ConfigError",
    "check_config",
    "moved_keys",
    "plain",
    "schema_errors",
    "validate",
]

MOVED_KEYS: dict[str, str] = {
    "masani2014.simulation.g": "loop.g",
    "masani2014.simulation.b": "loop.b",
    "masani2014.simulation.tau": "loop.tau",
    "masani2014.simulation.derivative": "loop.derivative",
    "masani2014.simulation.screening": "loop.screening",
    "identification.method1": "identification.model1",
    "identification.method2": "identification.model2",
}
"""Keys that moved or were renamed (old key -> new key), named when an old config is used.

Two kinds of change, each named with its reason (:data:`MOVE_REASONS`):

- moved to a shared block: the loop's constants drive four studies (the Masani
  simulation and experiment, the real-data COM validation, the identification), so they
  live in one top-level ``loop`` block; each study's ``plot.dpi`` became one top-level
  ``plot.dpi`` that a study's own ``plot`` block may still override (so an old study
  ``plot.dpi`` is valid as an override and needs no move, but the top-level block must
  exist);
- renamed in place: the identification's ``method1`` and ``method2`` are its two models
  (model 1, Lee et al.'s delay-free fit; model 2, Masani et al.'s delayed PID with the
  NMS filter), and OLS, CR and IV are the estimators, so the blocks are ``model1`` and
  ``model2``.
"""

MOVE_REASONS: dict[str, str] = {
    "loop.": "one block shared by every study of the loop",
    "identification.model": (
        "renamed: the identification's two models are model 1 (Lee et al.'s delay-free "
        "fit) and model 2 (Masani et al.'s delayed PID)"
    ),
}
"""Why a key of :data:`MOVED_KEYS` changed, by the start of its new key."""


class ConfigError(ValueError):
    """An invalid configuration; the message names the key(s) and what was expected.

    Parameters
    ----------
    problems : list of str
        One message per problem, each naming its key(s).

    Examples
    --------
    >>> print(ConfigError(["config key 'a.b': -1 is below 0"]))
    Invalid configuration (see workflow/schemas/config.schema.yaml):
      - config key 'a.b': -1 is below 0
    """

    def __init__(self, problems: list[str]) -> None:
        """Join the problems into one message."""
        self.problems = list(problems)
        super().__init__(
            "Invalid configuration (see workflow/schemas/config.schema.yaml):\n"
            + "\n".join(f"  - {p}" for p in self.problems)
        )


def schema_errors(config: Mapping[str, Any], schema: Mapping[str, Any]) -> list[str]:
    """List every violation of the JSON schema, each naming its key.

    Parameters
    ----------
    config : mapping
        The configuration.
    schema : mapping
        The JSON Schema (draft 2020-12).

    Returns
    -------
    list of str
        ``"config key 'a.b.c': <message>"`` per violation, sorted by key; empty if valid.

    Examples
    --------
    >>> schema = {"type": "object", "properties": {"n": {"type": "integer", "minimum": 1}}}
    >>> schema_errors({"n": 0}, schema)
    ["config key 'n': 0 is less than the minimum of 1"]
    >>> schema_errors({"n": float("inf")}, {"properties": {"n": {"maximum": 10}}})
    ["config key 'n': inf is not finite: every number must be finite"]
    """
    import jsonschema

    errors = sorted(
        jsonschema.Draft202012Validator(schema).iter_errors(config),
        key=lambda e: [str(p) for p in e.absolute_path],
    )
    return [
        f"config key '{'.'.join(str(p) for p in e.absolute_path) or '<top level>'}': "
        + (
            f"{e.instance} is not finite: every number must be finite"
            if isinstance(e.instance, float) and not math.isfinite(e.instance)
            else e.message
        )
        for e in errors
    ]


def check_config(config: Mapping[str, Any], workdir: str | Path | None = None) -> list[str]:
    """Run every check the schema cannot express; return the problems (empty if none).

    The checks (:mod:`.config_checks`): every number finite; no repeated level or grid
    value; every constraint between keys (a delay of whole steps, discard against
    trial length, inertia against m h^2, examples in the grid, cohort distributions
    within their bounds...); and no input folder that is, contains or lies inside an
    output folder of ``workdir``. The config must already satisfy the schema
    (:func:`schema_errors`).

    Parameters
    ----------
    config : mapping
        The whole configuration.
    workdir : str or Path, optional
        The workflow's working directory (its ``results/``, ``logs/``, ``benchmarks/``
        and ``.snakemake/`` are outputs); the current directory by default.

    Returns
    -------
    list of str
        One message per problem, each naming the keys involved.

    Examples
    --------
    >>> import pathlib, yaml, quietstance
    >>> repo = pathlib.Path(quietstance.__file__).parents[2]  # a source checkout
    >>> cfg = yaml.safe_load((repo / "config/config.yaml").read_text())
    >>> check_config(cfg)
    []
    >>> cfg["masani2014"]["simulation"]["run"]["dt"] = 0.003
    >>> check_config(cfg)[0].startswith("config key 'masani2014.simulation.run.dt'")
    True
    """
    workdir = Path.cwd() if workdir is None else Path(workdir)
    problems: list[str] = []
    for check in CHECKS:
        problems.extend(check(config, workdir))
        if problems and check is CHECKS[0]:  # non-finite numbers: the others would choke
            break
    return problems


def moved_keys(config: Mapping[str, Any]) -> list[str]:
    """Name every key of an old configuration that has moved or been renamed, and its new name.

    Parameters
    ----------
    config : mapping
        The whole configuration.

    Returns
    -------
    list of str
        One message per moved key found (see :data:`MOVED_KEYS`), and one if the
        top-level ``plot`` block is missing from a whole configuration; empty for a
        current one.

    Examples
    --------
    >>> old = {"loop": {}, "plot": {}, "masani2014": {"simulation": {"tau": 0.08}}}
    >>> print(moved_keys(old)[0])
    config key 'masani2014.simulation.tau' has moved to 'loop.tau' (one block shared by
    every study of the loop): move it there
    >>> old = {"loop": {}, "plot": {}, "identification": {"method1": {"m": 10}}}
    >>> print(moved_keys(old)[0])
    config key 'identification.method1' has moved to 'identification.model1' (renamed:
    the identification's two models are model 1 (Lee et al.'s delay-free fit) and model 2
    (Masani et al.'s delayed PID)): move it there
    """
    problems = []
    for old, new in MOVED_KEYS.items():
        node: Any = config
        for part in old.split("."):
            node = node.get(part, _MISSING) if isinstance(node, Mapping) else _MISSING
        if node is not _MISSING:
            why = next(r for start, r in MOVE_REASONS.items() if new.startswith(start))
            problems.append(f"config key '{old}' has moved to '{new}' ({why}): move it there")
    if "plot" not in config and "masani2014" in config:  # a whole config of before
        problems.append(
            "config key 'plot' is missing: the figures' dpi is now one top-level block, "
            "plot: {dpi: 200}, which a study's own plot.dpi may override"
        )
    return problems


_MISSING = object()


def validate(
    config: Mapping[str, Any], schema: Mapping[str, Any], workdir: str | Path | None = None
) -> None:
    """Validate a configuration against the schema, then the checks of :func:`check_config`.

    Parameters
    ----------
    config : mapping
        The whole configuration.
    schema : mapping
        The JSON Schema.
    workdir : str or Path, optional
        The workflow's working directory (see :func:`check_config`).

    Raises
    ------
    ConfigError
        Listing every problem, each naming its key.

    Examples
    --------
    >>> try:
    ...     validate({"n": 0}, {"type": "object", "properties": {"n": {"minimum": 1}}})
    ... except ConfigError as exc:
    ...     print(exc.problems)
    ["config key 'n': 0 is less than the minimum of 1"]
    """
    problems = moved_keys(config)
    if problems:
        raise ConfigError(problems)
    problems = schema_errors(config, schema)
    if problems:
        raise ConfigError(problems)
    problems = check_config(config, workdir)
    if problems:
        raise ConfigError(problems)


def plain(value: Any) -> Any:
    """Return ``value`` as plain builtins, every mapping's keys sorted (recursively).

    Snakemake compares a rule's params by their representation; sorting keys makes a
    reordered but equal config change nothing, and converting NumPy scalars keeps
    params comparable at all.

    Parameters
    ----------
    value : any
        Mappings, sequences, numbers, strings, booleans and None, nested.

    Returns
    -------
    any
        dicts with sorted keys, lists, and builtin scalars.

    Examples
    --------
    >>> plain({"b": [1, {"d": 2, "c": 3}], "a": 1.5})
    {'a': 1.5, 'b': [1, {'c': 3, 'd': 2}]}
    """
    import numbers

    if isinstance(value, Mapping):
        return {str(k): plain(value[k]) for k in sorted(value, key=str)}
    if isinstance(value, (list, tuple)):
        return [plain(v) for v in value]
    if isinstance(value, bool) or value is None or isinstance(value, str):
        return value
    if isinstance(value, numbers.Integral):
        return int(value)
    if isinstance(value, numbers.Real):
        return float(value)
    raise TypeError(f"cannot make {type(value).__name__} {value!r} a plain param")
