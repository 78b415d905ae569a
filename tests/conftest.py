"""Shared fixtures: one local run of the small config per test session."""

from __future__ import annotations

import os
import shutil
from pathlib import Path

import pytest
from _pytest.nodeid import NodeId
from snakemake_runs import make_workdir, snakemake


@pytest.fixture(scope="session")
def small_run(tmp_path_factory) -> Path:
    """The small config run locally at -j2 (the reference for every workflow test).

    For development only, ``QUIETSTANCE_SMALL_RUN=<a built small tree>`` copies that
    tree (mtimes kept) instead of building one; CI never sets it.
    """
    workdir = tmp_path_factory.mktemp("j2")
    prebuilt = os.environ.get("QUIETSTANCE_SMALL_RUN")
    if prebuilt:
        shutil.rmtree(workdir)
        shutil.copytree(prebuilt, workdir, symlinks=True)
        return workdir
    make_workdir(workdir)
    snakemake(workdir, "-j2")
    return workdir


@pytest.hookimpl(tryfirst=True)
def pytest_collection_modifyitems(config, items):
    """Keep every test that runs the workflow on one xdist worker (``--dist loadgroup``):
    they share the session's small run, built once, while the other worker takes the
    unit tests."""
    for item in items:
        uses_workflow = "small_run" in getattr(item, "fixturenames", ()) or any(
            item.get_closest_marker(name) for name in ("workflow", "slurm")
        )
        if uses_workflow:
            item.add_marker(pytest.mark.xdist_group("workflow"))
            # xdist 3.8 names the group by suffixing item._nodeid, which pytest 9.2 no
            # longer reads (a node's id is item._id): suffix it here, in each worker
            if hasattr(config, "workerinput") and not item.nodeid.endswith("@workflow"):
                item._id = NodeId.parse(f"{item.nodeid}@workflow")
