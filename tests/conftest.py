"""Shared fixtures: one local run of the small config per test session."""

from __future__ import annotations

from pathlib import Path

import pytest
from snakemake_runs import make_workdir, snakemake


@pytest.fixture(scope="session")
def small_run(tmp_path_factory) -> Path:
    """The small config run locally at -j2 (the reference for every workflow test)."""
    workdir = make_workdir(tmp_path_factory.mktemp("j2"))
    snakemake(workdir, "-j2")
    return workdir
