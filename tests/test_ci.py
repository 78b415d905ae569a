"""CI's steps are code: every `run:` step of .github/workflows/ci.yml runs here,
verbatim, in a fresh clone of the working tree.

Where a step is too slow for the suite it runs on the small config instead of the full
one (the clone's config/config.yaml is the small config, and its results/ start from
the small run's, less the claims, so the reproduction step has real work to do but not
all of it), and the tests job's `pytest` collects the suite instead of running it (this
test is part of it). The install job's step is the README's install command, which
`.ci/run` runs for real on every submission: here the clone's `.venv` is this venv, with
the clone's `src/` first on the path as its editable install would put it.
"""

from __future__ import annotations

import glob
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml
from snakemake_runs import REPO, SMALL, copy_checkout, copy_run

CI = yaml.safe_load((REPO / ".github/workflows/ci.yml").read_text())
JOBS = CI["jobs"]


def run_steps(job: str) -> list[dict]:
    return [s for s in JOBS[job]["steps"] if "run" in s]


def uses(job: str, action: str) -> list[dict]:
    return [s for s in JOBS[job]["steps"] if s.get("uses", "").startswith(action)]


def readme_install() -> str:
    text = (REPO / "README.md").read_text()
    section = text.split("## The two commands", 1)[1].split("\n## ", 1)[0]
    test_command = section.split("```bash")[2].split("```", 1)[0].strip()
    return test_command.rsplit(" && ", 1)[0]


def test_jobs_install_once_and_reproduce_needs_only_the_install():
    assert list(JOBS) == ["install", "tests", "reproduce"]
    assert JOBS["tests"]["needs"] == "install" and JOBS["reproduce"]["needs"] == "install"
    assert CI["concurrency"]["cancel-in-progress"] is True
    (install,) = run_steps("install")
    assert install["run"] == readme_install()  # the README's command, cached by its pins
    (cache,) = uses("install", "actions/cache@")
    for job in ("tests", "reproduce"):
        (restore,) = uses(job, "actions/cache/restore@")
        assert restore["with"]["key"] == cache["with"]["key"]
        assert restore["with"]["fail-on-cache-miss"] is True
        assert not any("pip install" in s["run"] for s in run_steps(job))
    lint = ("snakefmt", "ruff", "snakemake --lint", "actionlint")
    every_step = "\n".join(s["run"] for job in JOBS for s in run_steps(job))
    assert not any(tool in every_step for tool in lint), "lint runs in pytest, once"


def test_the_reproduction_uploads_everything_a_reader_needs_even_after_a_failure():
    steps = JOBS["reproduce"]["steps"]
    (upload,) = uses("reproduce", "actions/upload-artifact@")
    assert upload["if"] == "always()"
    paths = upload["with"]["path"].split()
    for needed in (
        "results/**/figures/*.png",
        "results/**/figures/*.pdf",
        "results/**/tables/*.csv",
        "results/claims.md",
        "results/claims.csv",
        "results/report.html",
        "results/rule_resources.md",
        "results/docs/",
    ):
        assert needed in paths, needed
    # the full config: the reproduction runs the README's command 1, on config/config.yaml
    (first, *after) = run_steps("reproduce")
    assert first["run"] == ".venv/bin/snakemake -j2"
    assert all(s.get("if") == "always()" for s in after)
    assert steps.index(upload) == len(steps) - 1
    assert not any("small" in s["run"] for s in run_steps("reproduce"))


def _bash(script: str, cwd: Path) -> subprocess.CompletedProcess[str]:
    # the clone's own library first, as its editable install would be in CI
    env = {k: v for k, v in os.environ.items() if k != "SNAKEMAKE_PROFILE"} | {
        "CI": "true",
        "PYTHONPATH": str(cwd / "src"),
    }
    return subprocess.run(
        ["bash", "-eo", "pipefail", "-c", script],
        cwd=cwd,
        env=env,
        capture_output=True,
        text=True,
        timeout=900,
    )


@pytest.mark.workflow
def test_every_ci_step_runs_verbatim_in_a_fresh_clone(small_run, tmp_path):
    clone = copy_checkout(tmp_path / "clone")
    (clone / ".venv").symlink_to(Path(sys.prefix), target_is_directory=True)
    shutil.copy(SMALL, clone / "config/config.yaml")
    for folder in ("results", "logs", "benchmarks", ".snakemake"):
        copy_run(small_run / folder, clone / folder)
    for name in ("claims.md", "claims.csv"):
        (clone / "results" / name).unlink()
    # the tests job: its pytest collects (this test is one of them)
    (step,) = run_steps("tests")
    assert step["run"] == ".venv/bin/pytest"
    proc = _bash(step["run"] + " --collect-only -q -n 0", clone)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    assert " tests collected" in proc.stdout
    # the reproduce job: every step verbatim (the browser step needs a browser: a machine
    # without one runs every other step and then skips, as tests/test_docs.py does)
    browser = any(map(shutil.which, ("chromium", "chromium-browser", "google-chrome")))
    for step in run_steps("reproduce"):
        if "check_site.py" in step["run"] and not browser:
            continue
        proc = _bash(step["run"], clone)
        assert proc.returncode == 0, (
            f"{step['name']}:\n{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}"
        )
    assert (clone / "results/claims.md").exists()  # the reproduction step did rerun it
    (upload,) = uses("reproduce", "actions/upload-artifact@")
    for pattern in upload["with"]["path"].split():
        found = glob.glob(str(clone / pattern), recursive=True)
        assert found, f"the artifact path {pattern} matches nothing"
    table = (clone / "results/rule_resources.md").read_text()
    assert "| rule |" in table and "masani2014_simulation_simulate" in table
    assert "<html" in (clone / "results/report.html").read_text()[:2000].lower()
    assert (clone / "results/docs/index.html").exists()
    if not browser:
        pytest.skip("Chromium is not installed (apt-get install chromium): every CI step "
                    "but the browser check ran")  # fmt: skip
