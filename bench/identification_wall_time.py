"""Benchmark: the identification study's wall and CPU time at -j2, beside baselines.

The study is every rule named ``identification_*`` (the synthetic cohort's
draw_cohort -> identify -> gather -> summaries, targets and plots, and the HBEDB's
realdata_identify, realdata_plot and realdata_ml_fit -> summarise -> plot), as each
side defines it: this script asks each side's Snakefile for its rules
(``snakemake --list-rules``), forces all of them (``-R``) and targets every one without
wildcards, so every job of the study runs and nothing else. Each baseline commit is
checked out in a temporary git worktree; its code is imported from there
(``PYTHONPATH`` before this checkout's editable install), with this checkout's virtual
environment. The sides run one after the other, alternately, in one invocation, so
that they see the same machine at about the same moments (this shared virtual
machine's speed drifts a lot). Each side is first run ``--warmup`` times to build its
Numba caches and inputs; the timed runs follow.

Reported per run: Snakemake's elapsed wall time and the CPU seconds (user + sys) of
the whole run, Snakemake and every job it ran (``getrusage(RUSAGE_CHILDREN)``, exact);
then the medians and the ratios against this checkout; and the per-rule wall seconds
(``s``) and CPU seconds (``cpu_time``) of the last run's benchmark files (summed over a
rule's scattered jobs). Snakemake samples a job's CPU every second for its first 30 s
and every 30 s after, so a long job's ``cpu_time`` may miss up to 30 s; the run's
total is exact.

Usage (from the repository root; a baseline run of the full study takes minutes,
so run it in the background)::

    nohup .venv/bin/python bench/identification_wall_time.py \\
        --baseline fa7d3e1 --baseline 3174584 --runs 1 > bench.log 2>&1 &

``fa7d3e1`` is the study when issue 22 was written (no likelihood fits), ``3174584``
the study with its likelihood fits before its speed-up (the same outputs, byte for
byte, until ``2f9d5e7``, whose one-pass recordings moved them at rounding).
"""

from __future__ import annotations

import argparse
import os
import re
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
SNAKEMAKE = Path(sys.executable).with_name("snakemake")
PREFIX = "identification_"
# the scattered rules: their outputs have wildcards, so they are forced but not targets
SCATTERED = {"identification_synthetic_identify", "identification_realdata_ml_fit"}
# the Snakemake job's threads: one per job, as the rules declare
THREADS = {k: "1" for k in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")}


def study_rules(workdir: Path, env: dict[str, str]) -> list[str]:
    """The ``identification_*`` rules of the Snakefile in ``workdir``."""
    done = subprocess.run(
        [str(SNAKEMAKE), "--list-rules"],
        cwd=workdir,
        env=env,
        capture_output=True,
        text=True,
        check=True,
    )
    return sorted({w for w in done.stdout.split() if w.startswith(PREFIX)})


STARTED: dict[Path, float] = {}  # each side's last run's start (epoch s)


def run_study(workdir: Path, env: dict[str, str], rules: list[str]) -> tuple[float, float]:
    """Run the study once in ``workdir``; return (Snakemake's elapsed s, CPU s of the run)."""
    STARTED[workdir] = time.time()
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    done = subprocess.run(
        [str(SNAKEMAKE), "-j2", "-q", "-R", *rules, "--", *sorted(set(rules) - SCATTERED)],
        cwd=workdir,
        env=env,
        capture_output=True,
        text=True,
        check=False,
    )
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    found = re.search(r"Elapsed time: (\d+):(\d+):([\d.]+)", done.stdout + done.stderr)
    if done.returncode != 0 or not found:
        sys.exit(f"the study failed in {workdir}:\n{done.stdout[-2000:]}{done.stderr[-2000:]}")
    h, m, s = found.groups()
    return 3600 * int(h) + 60 * int(m) + float(s), cpu


def per_rule(workdir: Path, since: float) -> dict[str, tuple[int, float, float]]:
    """Per rule of the benchmark files written since ``since`` (the last run's; older
    files of other scatter counts are left out): (jobs, wall s, CPU s), summed."""
    out: dict[str, tuple[int, float, float]] = {}
    for tsv in sorted((workdir / "benchmarks" / "identification").glob("*.tsv")):
        if tsv.stat().st_mtime < since:
            continue
        header, *rows = tsv.read_text().strip().splitlines()
        last = dict(zip(header.split("\t"), rows[-1].split("\t"), strict=True))
        rule = re.sub(r"_\d+-of-\d+$", "", tsv.stem)
        jobs, wall, cpu = out.get(rule, (0, 0.0, 0.0))
        cpu_s = float(last["cpu_time"]) if last.get("cpu_time", "NA") != "NA" else float("nan")
        out[rule] = (jobs + 1, wall + float(last["s"]), cpu + cpu_s)
    return out


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument(
        "--baseline",
        action="append",
        help="git commit to compare with (repeatable; default fa7d3e1)",
    )
    parser.add_argument("--runs", type=int, default=1, help="timed runs of each side")
    parser.add_argument("--warmup", type=int, default=1, help="untimed first runs of each side")
    args = parser.parse_args()
    if not 1 <= args.runs <= 50:
        sys.exit(f"--runs must lie in 1..50; got {args.runs}")
    if not 0 <= args.warmup <= 5:
        sys.exit(f"--warmup must lie in 0..5; got {args.warmup}")
    baselines = args.baseline or ["fa7d3e1"]
    here = subprocess.run(
        ["git", "rev-parse", "--short", "HEAD"], cwd=REPO, capture_output=True, text=True
    ).stdout.strip()
    root = Path(tempfile.mkdtemp(prefix="identification_baseline_"))
    sides: dict[str, tuple[Path, dict[str, str]]] = {}
    try:
        for ref in baselines:
            tree = root / ref
            subprocess.run(
                ["git", "worktree", "add", "--detach", str(tree), ref],
                cwd=REPO,
                check=True,
                capture_output=True,
            )
            sides[f"baseline {ref}"] = (
                tree,
                os.environ | THREADS | {"PYTHONPATH": str(tree / "src")},
            )
        sides[f"this checkout ({here})"] = (REPO, os.environ | THREADS)
        mine = list(sides)[-1]
        rules = {name: study_rules(w, env) for name, (w, env) in sides.items()}
        for name in sides:
            print(f"{name}: {len(rules[name])} rules: {' '.join(rules[name])}", flush=True)
        for i in range(args.warmup):
            for name, (workdir, env) in sides.items():
                wall, cpu = run_study(workdir, env, rules[name])
                print(f"warm-up {i + 1} ({name}): {wall:.1f} s wall, {cpu:.1f} s CPU", flush=True)
        times: dict[str, list[tuple[float, float]]] = {name: [] for name in sides}
        for i in range(args.runs):
            for name, (workdir, env) in sides.items():
                times[name].append(run_study(workdir, env, rules[name]))
                wall, cpu = times[name][-1]
                print(f"run {i + 1} ({name}): {wall:.1f} s wall, {cpu:.1f} s CPU", flush=True)
        print()
        medians = {}
        for name, values in times.items():
            walls, cpus = [v[0] for v in values], [v[1] for v in values]
            medians[name] = (statistics.median(walls), statistics.median(cpus))
            print(
                f"{name:>32}: wall median {medians[name][0]:.1f} s "
                f"(range {min(walls):.1f}-{max(walls):.1f}), CPU median {medians[name][1]:.1f} s "
                f"over {len(values)} runs"
            )
        for name in sides:
            if name != mine:
                print(
                    f"{name} / this checkout: wall {medians[name][0] / medians[mine][0]:.2f}x, "
                    f"CPU {medians[name][1] / medians[mine][1]:.2f}x (medians)"
                )
        tables = {name: per_rule(workdir, STARTED[workdir]) for name, (workdir, _) in sides.items()}
        print("\nper rule, last run: jobs, wall s / CPU s (summed over a rule's jobs)")
        print(f"  {'rule':<30}" + "".join(f"{n[:24]:>26}" for n in sides))
        for rule in sorted(set().union(*tables.values())):
            cells = []
            for name in sides:
                if rule in tables[name]:
                    n, w, c = tables[name][rule]
                    cells.append(f"{n} x {w:7.1f} / {c:6.1f}")
                else:
                    cells.append("-")
            print(f"  {rule:<30}" + "".join(f"{c:>26}" for c in cells))
    finally:
        for ref in baselines:
            if (root / ref).exists():
                subprocess.run(["git", "worktree", "remove", "--force", str(root / ref)], cwd=REPO)
        subprocess.run(["git", "worktree", "prune"], cwd=REPO)
        shutil.rmtree(root, ignore_errors=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
