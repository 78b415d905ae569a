"""Code quality gates as tests: Snakemake lint, snakefmt, ruff; config against schema."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import jsonschema
import pytest
import yaml

REPO = Path(__file__).resolve().parents[1]
SCHEMA = yaml.safe_load((REPO / "workflow/schemas/config.schema.yaml").read_text())


def run(*cmd: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", *cmd], cwd=REPO, capture_output=True, text=True)


def test_snakemake_lint_is_clean():
    proc = run("snakemake", "--lint")
    out = proc.stdout + proc.stderr
    assert proc.returncode == 0, out
    assert "Congratulations, your workflow is in a good condition" in out, out


def test_snakefmt_check():
    proc = run("snakefmt", "--check", ".")
    assert proc.returncode == 0, proc.stdout + proc.stderr


@pytest.mark.parametrize("args", [("check", "."), ("format", "--check", ".")])
def test_ruff(args):
    proc = run("ruff", *args)
    assert proc.returncode == 0, proc.stdout + proc.stderr


@pytest.mark.parametrize("name", ["config/config.yaml", "tests/data/small_config.yaml"])
def test_configs_validate(name):
    jsonschema.Draft202012Validator(SCHEMA).validate(yaml.safe_load((REPO / name).read_text()))


def _walk(schema: dict, config, path: str):
    """Yield (path, schema node, config value) for every leaf key of the config."""
    for key, node in schema.get("properties", {}).items():
        sub = f"{path}.{key}" if path else key
        value = config[key]
        if node.get("type") == "object":
            yield from _walk(node, value, sub)
        else:
            yield sub, node, value


def test_every_key_is_described_and_its_default_is_the_full_reproduction():
    config = yaml.safe_load((REPO / "config/config.yaml").read_text())
    leaves = list(_walk(SCHEMA, config, ""))
    assert len(leaves) > 10
    for path, node, value in leaves:
        assert len(node.get("description", "")) > 20, f"{path} lacks a description"
        assert "default" in node, f"{path} lacks a default"
        assert node["default"] == value, f"{path}: schema default differs from config.yaml"
