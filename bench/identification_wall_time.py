"""Benchmark: the identification study's wall time at -j2, side by side with a baseline.

Runs the study alone (its two root rules forced, so every one of its jobs runs and
nothing else) with ``snakemake -j2``, alternately in this checkout and in a git
worktree of a baseline commit, so that both see the same machine at the same moments
(this virtual machine's speed drifts by up to a third over a day). Each side is run
once first to build its Numba caches and inputs; the timed runs follow. Reports each
run's Snakemake elapsed time, the medians, ranges and the ratio, and the study's
per-rule times from the last run's benchmark files.

The baseline's code is imported from its worktree (``PYTHONPATH`` before this
checkout's editable install), with this checkout's virtual environment.

Usage:  python bench/identification_wall_time.py [--baseline REF] [--runs 5]
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
SNAKEMAKE = Path(sys.executable).with_name("snakemake")
ROOTS = ["identification_synthetic_draw_cohort", "identification_realdata_identify"]
FINAL = [
    "results/identification/tables/error_summary.csv",
    "results/identification/tables/group_tests.csv",
    "results/identification/tables/hbedb_summary.csv",
    *(
        f"results/identification/figures/{f}.png"
        for f in ("heatmaps", "scatter", "groups", "hbedb")
    ),
]


def run_study(workdir: Path, env: dict[str, str]) -> float:
    """Run the study once in ``workdir``; return Snakemake's elapsed time (s)."""
    done = subprocess.run(
        [str(SNAKEMAKE), "-j2", "-q", "-R", *ROOTS, "--", *FINAL],
        cwd=workdir,
        env=env,
        capture_output=True,
        text=True,
        check=False,
    )
    found = re.search(r"Elapsed time: (\d+):(\d+):([\d.]+)", done.stdout + done.stderr)
    if done.returncode != 0 or not found:
        sys.exit(f"the study failed in {workdir}:\n{done.stdout[-2000:]}{done.stderr[-2000:]}")
    h, m, s = found.groups()
    return 3600 * int(h) + 60 * int(m) + float(s)


def per_rule(workdir: Path) -> dict[str, float]:
    """Each of the study's benchmark files: wall seconds of the last run."""
    out = {}
    for tsv in sorted((workdir / "benchmarks" / "identification").glob("*.tsv")):
        last = tsv.read_text().strip().splitlines()[-1]
        out[tsv.stem] = float(last.split("\t")[0])
    return out


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--baseline", default="2ad1f15", help="git commit to compare with")
    parser.add_argument("--runs", type=int, default=5, help="timed runs of each side")
    args = parser.parse_args()
    if not 1 <= args.runs <= 50:
        sys.exit(f"--runs must lie in 1..50; got {args.runs}")
    worktree = Path(tempfile.mkdtemp(prefix="identification_baseline_")) / "tree"
    subprocess.run(
        ["git", "worktree", "add", "--detach", str(worktree), args.baseline],
        cwd=REPO,
        check=True,
        capture_output=True,
    )
    sides = {
        "baseline": (worktree, os.environ | {"PYTHONPATH": str(worktree / "src")}),
        "this checkout": (REPO, dict(os.environ)),
    }
    try:
        for name, (workdir, env) in sides.items():
            print(f"warm-up ({name}): {run_study(workdir, env):.1f} s", flush=True)
        times: dict[str, list[float]] = {name: [] for name in sides}
        for i in range(args.runs):
            for name, (workdir, env) in sides.items():
                times[name].append(run_study(workdir, env))
                print(f"run {i + 1} ({name}): {times[name][-1]:.1f} s", flush=True)
        print()
        for name, values in times.items():
            print(
                f"{name:>14}: median {statistics.median(values):.1f} s, "
                f"range {min(values):.1f}-{max(values):.1f} s over {len(values)} runs"
            )
        ratio = statistics.median(times["baseline"]) / statistics.median(times["this checkout"])
        print(f"baseline / this checkout: {ratio:.2f}x (medians)")
        rules = {name: per_rule(workdir) for name, (workdir, _) in sides.items()}
        print("\nper rule (s, last run):  baseline  this checkout")
        for rule in sorted(set(rules["baseline"]) | set(rules["this checkout"])):
            a, b = (str(rules[side].get(rule, "-")) for side in sides)
            print(f"  {rule:<20} {a:>8}  {b:>8}")
    finally:
        subprocess.run(["git", "worktree", "remove", "--force", str(worktree)], cwd=REPO)
        shutil.rmtree(worktree.parent, ignore_errors=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
