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
    "coerce_overrides",
    "duplicate_keys",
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


def _subschema(schema: Mapping[str, Any], root: Mapping[str, Any]) -> Mapping[str, Any]:
    """Follow a local ``$ref`` (``#/$defs/name``) to the schema it names."""
    while "$ref" in schema:
        node: Any = root
        for part in str(schema["$ref"]).lstrip("#/").split("/"):
            node = node[part]
        schema = node
    return schema


def _child(schema: Mapping[str, Any], key: str | int, root: Mapping[str, Any]) -> Any:
    """Return the subschema of a mapping key or a list index (None if it has none)."""
    schema = _subschema(schema, root)
    if isinstance(key, int):
        prefix = schema.get("prefixItems", [])
        sub = prefix[key] if key < len(prefix) else schema.get("items")
    else:
        sub = schema.get("properties", {}).get(key, schema.get("additionalProperties"))
    return sub if isinstance(sub, Mapping) else None


def _parse_text(text: str, kinds: set[str]) -> Any:
    """Parse ``text`` exactly as one of the JSON Schema ``kinds``, else return it unchanged."""
    stripped = text.strip()
    if "boolean" in kinds and stripped.lower() in ("true", "false"):
        return stripped.lower() == "true"
    if kinds & {"integer", "number"}:
        try:
            return int(stripped)
        except ValueError:
            pass
    if "number" in kinds:
        try:
            value = float(stripped)
        except ValueError:
            return text
        if stripped.lower().lstrip("+-") not in ("nan", "inf", "infinity"):
            return value
    return text


def coerce_overrides(
    config: dict[str, Any],
    overrides: Mapping[str, Any],
    schema: Mapping[str, Any],
) -> list[str]:
    """Turn back into numbers and booleans the nested ``--config`` values Snakemake left as text.

    Snakemake parses ``--config key=value`` as a number when the whole value is one, but
    reads a nested value (``masani2014={"experiment": {"protocol": {"fs": 1000.0}}}``)
    with YAML's BaseLoader, which keeps every scalar as a string. Each string of
    ``overrides`` whose place in the schema expects a number, an integer or a boolean
    (and not a string) is parsed exactly (``int``, then ``float``; ``true``/``false``)
    and written back into ``config`` (in place), so that the schema then judges the
    number itself. A string that parses as none of them is named, as given with
    ``--config``. Values from the YAML file are not touched: there a quoted number is the
    user's own text.

    Parameters
    ----------
    config : dict
        The whole configuration, ``overrides`` already merged into it (edited in place).
    overrides : mapping
        The values given with ``--config`` (Snakemake's parsed ``config_settings.config``).
    schema : mapping
        The JSON Schema.

    Returns
    -------
    list of str
        One message per ``--config`` string that the schema wants as a number or a
        boolean but that is not one; empty if every value could be read.

    Examples
    --------
    >>> schema = {"type": "object", "properties": {"a": {"type": "object", "properties": {
    ...     "fs": {"type": "number"}, "n": {"type": "integer"}, "name": {"type": "string"}}}}}
    >>> cfg = {"a": {"fs": "1000.0", "n": "5", "name": "5"}}
    >>> coerce_overrides(cfg, {"a": {"fs": "1000.0", "n": "5", "name": "5"}}, schema)
    []
    >>> cfg
    {'a': {'fs': 1000.0, 'n': 5, 'name': '5'}}
    >>> coerce_overrides({"a": {"fs": "1e3Hz"}}, {"a": {"fs": "1e3Hz"}}, schema)[0]
    "config key 'a.fs' is '1e3Hz' (given with --config): expected a number"
    """
    problems: list[str] = []

    def walk(target: Any, given: Any, sub: Any, path: list[str | int]) -> Any:
        if sub is None:
            return target
        sub = _subschema(sub, schema)
        if isinstance(given, Mapping) and isinstance(target, dict):
            for key in given:
                if key in target:
                    target[key] = walk(
                        target[key], given[key], _child(sub, key, schema), [*path, key]
                    )
            return target
        if isinstance(given, list) and isinstance(target, list) and len(given) == len(target):
            for i in range(len(target)):
                target[i] = walk(target[i], given[i], _child(sub, i, schema), [*path, i])
            return target
        if not isinstance(target, str):
            return target
        kinds = sub.get("type", [])
        kinds = {kinds} if isinstance(kinds, str) else set(kinds)
        if "string" in kinds or not kinds & {"number", "integer", "boolean"}:
            return target
        value = _parse_text(target, kinds)
        if isinstance(value, str):
            expected = " or ".join(
                {"number": "a number", "integer": "an integer", "boolean": "true or false"}[k]
                for k in ("number", "integer", "boolean")
                if k in kinds and not (k == "integer" and "number" in kinds)
            )
            problems.append(
                f"config key '{'.'.join(str(p) for p in path)}' is {target!r} (given with "
                f"--config): expected {expected}"
            )
        elif "integer" in kinds and "number" not in kinds and isinstance(value, float):
            problems.append(
                f"config key '{'.'.join(str(p) for p in path)}' is {target!r} (given with "
                "--config): expected an integer"
            )
            return target
        return value

    walk(config, overrides, schema, [])
    return problems


def duplicate_keys(path: str | Path) -> list[str]:
    r"""Name every key that a YAML file gives twice in one mapping, with both lines.

    PyYAML keeps the last of two equal keys silently, so a block pasted twice, or a key
    edited in one copy, would run with whichever comes last. This reads the file with a
    :class:`yaml.SafeLoader` subclass whose ``construct_mapping`` checks each key
    against those before it (``node.start_mark.line + 1``), naming the full dotted key.

    Parameters
    ----------
    path : str or Path
        The YAML file (a configuration file).

    Returns
    -------
    list of str
        One message per repeated key, naming the file, the key and both line numbers;
        empty if no mapping repeats a key.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> f = pathlib.Path(tempfile.mkdtemp()) / "config.yaml"
    >>> _ = f.write_text("loop:\n  tau: 0.08\n  b: 5.0\n  tau: 0.8\n")
    >>> print(duplicate_keys(f)[0].split(": ", 1)[1])
    key 'loop.tau' appears twice, on lines 2 and 4 (YAML would keep the last silently): keep one
    >>> _ = f.write_text("loop: {tau: 0.08}\n")
    >>> duplicate_keys(f)
    []
    """
    import yaml

    problems: list[str] = []

    class DuplicateKeyLoader(yaml.SafeLoader):
        """A SafeLoader that records every key a mapping gives twice."""

        def construct_mapping(self, node: Any, deep: bool = False) -> dict[Any, Any]:
            seen: dict[Any, int] = {}
            for key_node, _ in node.value:
                key = self.construct_object(key_node, deep=True)
                line = key_node.start_mark.line + 1
                try:
                    first = seen.get(key)
                except TypeError:  # an unhashable key: the loader itself refuses it
                    continue
                if first is not None:
                    where = ".".join([*paths.get(id(node), []), str(key)])
                    problems.append(
                        f"config file '{path}': key '{where}' appears twice, on lines "
                        f"{first} and {line} (YAML would keep the last silently): keep one"
                    )
                else:
                    seen[key] = line
            return super().construct_mapping(node, deep=deep)

    paths: dict[int, list[str]] = {}

    def name_paths(node: Any, prefix: list[str]) -> None:
        """Record each mapping node's dotted path (construct_mapping sees only the node)."""
        if isinstance(node, yaml.MappingNode):
            paths[id(node)] = prefix
            for key_node, value_node in node.value:
                name_paths(value_node, [*prefix, str(getattr(key_node, "value", key_node))])
        elif isinstance(node, yaml.SequenceNode):
            for i, value_node in enumerate(node.value):
                name_paths(value_node, [*prefix, str(i)])

    text = Path(path).read_text()
    loader = DuplicateKeyLoader(text)
    try:
        root = loader.get_single_node()
        if root is not None:
            name_paths(root, [])
            loader.construct_document(root)
    finally:
        loader.dispose()
    return problems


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
