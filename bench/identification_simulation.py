"""Benchmark: one identification subject's simulation, this checkout beside a baseline.

Times ``quietstance.studies.identification.synthetic.simulate_subject`` for one subject
under both process-noise designs (white, cohort) at the study's default recording: 5
trials of 20 + 300 s simulated at 1 ms and recorded through the HBEDB's 10 Hz zero-phase
Butterworth at 100 Hz. Each side runs in its own subprocess, alternately, so that both
see the same machine at the same moments (this virtual machine's speed drifts, and other
jobs share its two cores); the baseline's code is imported from a git worktree of the
baseline commit put first on ``sys.path`` (``PYTHONPATH``), with this checkout's
environment. Every subprocess first runs a short simulation (Numba's compile or cache
load is not timed), and BLAS runs single-threaded, as in a ``threads: 1`` rule.

The first subprocess of each side also writes every output that must not change, and
the two sets are compared with ``np.array_equal`` (NaN equal to NaN) and byte for byte
(which also tells -0.0 from 0.0):

* the identification's trials (``cop_ap``, ``laser_d``) of the timed subject, both
  designs, lab recording (the timed run itself), the ``sampled`` recording (simulated
  at 1/fs) and a causal lab filter at another step and order;
* the Masani experiment's ``record_subject`` (1 kHz, sensor noise, ``truth``), and one
  subject with its own damping, the filtered derivative, a silent source and a filter;
* the Masani simulation's ``run_plan`` (rates, covariances and example series, both
  derivative forms) and ``simulate_batch`` without rates, with a subset of sources,
  a stride, and given noise.

Reports each side's wall and CPU seconds per subject (both designs), their medians over
the runs, the ratio baseline / this checkout, and the bitwise comparison.

Usage:  python bench/identification_simulation.py [--baseline REF] [--runs 3]
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]

SUBJECT = {"id": "Y01", "group": "young", "mass": 62.0, "height": 1.7, "true_m": 60.0,
           "true_h": 0.87, "true_inertia": 61.0, "kp": 100.0, "ki": 100.0, "kd": 200.0,
           "k": 600.0, "inv_omega_n": 0.1, "laser_height": 0.99, "sd_n1": 0.005,
           "sd_n2": 4.5, "sd_n3": 0.2}  # fmt: skip
LOOP = {"b": 5.0, "tau": 0.08, "g": 9.81, "derivative_n": float("inf")}
STUDY = dict(n_trials=5, duration=300.0, transient=20.0, fs=100.0, loop=LOOP,
             noise_taus=[100.0, 100.0, 0.25], white_sd_n3=15.0, seed=20210301)  # fmt: skip
LAB = {"design": "lab", "dt": 0.001, "lowpass": {"cutoff_hz": 10.0, "order": 4, "zero_phase": True}}
DESIGNS = ("white", "cohort")


# ------------------------------------------------------------------ the subprocess


def _trials(out: dict, key: str, trials: list) -> None:
    for i, table in enumerate(trials):
        for column in table.columns:
            out[f"{key}/{i}/{column}"] = table[column].to_numpy()


def _checked_outputs(timed: dict[str, list]) -> dict[str, np.ndarray]:
    """Every output that must stay bit for bit (module doc)."""
    import pandas as pd

    from quietstance.posturography import Differentiator
    from quietstance.simulation import BatchSystems, run_plan, simulate_batch
    from quietstance.studies.identification.synthetic import simulate_subject
    from quietstance.studies.masani2014.experiment.cohort import record_subject

    out: dict[str, np.ndarray] = {}
    for design, trials in timed.items():
        _trials(out, f"identification/lab/{design}", trials)
    causal = {"design": "lab", "dt": 0.0005,
              "lowpass": {"cutoff_hz": 12.0, "order": 2, "zero_phase": False}}  # fmt: skip
    for name, recording, kw in (
        ("sampled", {"design": "sampled"}, STUDY),
        ("causal", causal, STUDY | {"n_trials": 2, "duration": 40.0}),
    ):
        for design in DESIGNS:
            trials = simulate_subject(SUBJECT, design, recording=recording, **kw)
            _trials(out, f"identification/{name}/{design}", trials)
    sensors = {"cop_ap": 5e-5, "f_ap": 0.02, "laser_d": 1e-5}
    for sid, truth in (("E03", True), ("Y02", False)):
        trials = record_subject(
            SUBJECT | {"id": sid}, n_trials=2, duration=30.0, transient=5.0, fs=1000.0,
            b=5.0, tau=0.08, noise_taus=[100.0, 100.0, 0.25], sensor_sd=sensors,
            seed=20140201, truth=truth,
        )  # fmt: skip
        _trials(out, f"experiment/{sid}", trials)
    trials = record_subject(
        SUBJECT | {"id": "E07", "b": 55.0, "sd_n2": 0.0}, n_trials=2, duration=20.0,
        transient=2.0, fs=100.0, b=5.0, tau=0.08, noise_taus=[5.0, 100.0, 0.25],
        derivative_n=40.0, sensor_sd=sensors | {"f_ap": 0.0}, seed=3, dt=0.001,
        lowpass={"cutoff_hz": 10.0, "order": 4, "zero_phase": True},
    )  # fmt: skip
    _trials(out, "experiment/E07", trials)
    plan = pd.DataFrame({
        "sim_id": [0, 1, 2, 3], "pendulum": ["average"] * 4,
        "h": [0.846, 0.896, 0.797, 0.846], "m": [59.2, 68.8, 49.6, 59.2],
        "inertia": [55.2, 69.0, 41.3, 55.2], "kp": [100.0, 0.0, 100.0, 300.0],
        "ki": [100.0, 0.0, 300.0, 0.0], "kd": [200.0, 300.0, 200.0, 100.0],
        "k": [600.0, 900.0, 400.0, 500.0], "inv_omega_n": [0.1, 0.1, 0.15, 0.2],
        "noise_setting": [1, 1, 2, 3], "tau_n1": [5.0, 100.0, 200.0, 5.0],
        "tau_n2": [5.0, 100.0, 200.0, 100.0], "tau_n3": [0.025, 0.25, 0.5, 0.25],
    })  # fmt: skip
    for dn in (np.inf, 40.0):
        cov, ex = run_plan(
            plan, g=9.81, b=5.0, tau=0.08, derivative_n=dn, seed=20140101,
            stream="masani2014_sim", dt=0.001, duration=30.0, transient=20.0,
            differentiator=Differentiator(), example_sim_ids=[0, 2], example_window=20.0,
            example_stride=5,
        )  # fmt: skip
        out[f"simulation/plan/{dn}/cov"] = cov["cov"].to_numpy()
        for column in ex.columns:
            out[f"simulation/plan/{dn}/examples/{column}"] = ex[column].to_numpy()
    two = lambda v: np.full(2, v)  # noqa: E731
    systems = BatchSystems(
        h=two(0.85), m=two(60.0), inertia=two(55.0), kp=np.array([100.0, 300.0]),
        ki=two(100.0), kd=two(200.0), k=two(600.0), b=two(5.0), tau=np.array([0.08, 0.05]),
        inv_omega_n=np.array([0.1, 0.2]), derivative_n=two(np.inf),
    )  # fmt: skip
    taus = np.array([[5.0, 5.0, 0.25], [100.0, 100.0, 0.025]])
    common = dict(keys=[(0,), (1,)], seed=5, dt=0.001, duration=6.0, transient=1.0,
                  example_systems=[1], example_window=4.0)  # fmt: skip
    for name, extra in (
        ("rates", dict(differentiator=Differentiator())),
        ("raw", dict(differentiator=None, rates=False)),
        ("sources", dict(differentiator=Differentiator(), sources=[False, True, True])),
        ("stride", dict(differentiator=Differentiator(), example_stride=7, example_window=3.3)),
    ):
        result = simulate_batch(systems, taus, **(common | extra))
        out[f"simulation/batch/{name}/cov"] = result.cov
        out[f"simulation/batch/{name}/examples"] = result.examples[1]
    rng = np.random.default_rng(4)
    given = simulate_batch(
        systems, noise_values=[rng.standard_normal((7001, 3)) for _ in range(2)], dt=0.001,
        duration=6.0, transient=1.0, differentiator=Differentiator(), example_systems=[0],
        example_window=2.0,
    )  # fmt: skip
    out["simulation/batch/given/cov"] = given.cov
    out["simulation/batch/given/examples"] = given.examples[0]
    return out


def worker(outputs: str | None) -> None:
    """Time one subject's simulation (both designs); print JSON; optionally save outputs."""
    import quietstance
    from quietstance.studies.identification.synthetic import simulate_subject

    simulate_subject(SUBJECT, "white", **(STUDY | {"n_trials": 1, "duration": 2.0}))  # warm
    times, timed = {}, {}
    for design in DESIGNS:
        wall, cpu = time.perf_counter(), time.process_time()
        timed[design] = simulate_subject(SUBJECT, design, recording=LAB, **STUDY)
        times[design] = (time.perf_counter() - wall, time.process_time() - cpu)
    if outputs:
        np.savez(outputs, **_checked_outputs(timed))
    print(json.dumps({"package": quietstance.__file__, "times": times}))


# ------------------------------------------------------------------ the comparison


def run_side(src: Path, outputs: Path | None) -> dict:
    """Run one worker subprocess with ``src`` first on the path; return its report."""
    env = os.environ | {"PYTHONPATH": str(src), "OPENBLAS_NUM_THREADS": "1",
                        "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}  # fmt: skip
    command = [sys.executable, __file__, "--worker"]
    if outputs is not None:
        command += ["--outputs", str(outputs)]
    done = subprocess.run(command, env=env, capture_output=True, text=True, check=False)
    if done.returncode != 0:
        sys.exit(f"the worker failed ({src}):\n{done.stdout[-2000:]}{done.stderr[-3000:]}")
    report = json.loads(done.stdout.strip().splitlines()[-1])
    if not report["package"].startswith(str(src)):
        sys.exit(f"the worker imported {report['package']}, not the code under {src}")
    return report


def compare(baseline: Path, ours: Path) -> bool:
    """Print the bitwise comparison of the two output sets; return True if all equal."""
    a, b = np.load(baseline), np.load(ours)
    if sorted(a.files) != sorted(b.files):
        print(f"  the output sets differ in their arrays: {sorted(set(a.files) ^ set(b.files))}")
        return False
    groups: dict[str, list[str]] = {}
    for key in a.files:
        groups.setdefault("/".join(key.split("/")[:2]), []).append(key)
    same_all = True
    for group, keys in groups.items():
        differ = []
        for key in keys:
            x, y = a[key], b[key]
            equal = x.shape == y.shape and np.array_equal(x, y, equal_nan=True)
            if not equal or x.dtype != y.dtype or x.tobytes() != y.tobytes():
                size = np.nanmax(np.abs(x - y)) if x.shape == y.shape else "shapes"
                differ.append(f"{key} (max |difference| {size}, np.array_equal {equal})")
        same_all &= not differ
        values = sum(a[key].size for key in keys)
        verdict = "bit for bit identical" if not differ else f"DIFFER: {differ[:5]}"
        print(f"  {group:<28} {len(keys):>3} arrays, {values:>9} values: {verdict}")
    return same_all


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--baseline", default="fa7d3e1", help="git commit to compare with")
    parser.add_argument("--runs", type=int, default=3, help="timed runs of each side")
    parser.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    parser.add_argument("--outputs", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.worker:
        worker(args.outputs)
        return 0
    if not 1 <= args.runs <= 50:
        sys.exit(f"--runs must lie in 1..50; got {args.runs}")
    scratch = Path(tempfile.mkdtemp(prefix="identification_simulation_"))
    worktree = scratch / "tree"
    subprocess.run(
        ["git", "worktree", "add", "--detach", str(worktree), args.baseline],
        cwd=REPO, check=True, capture_output=True,
    )  # fmt: skip
    sides = {"baseline": worktree / "src", "this checkout": REPO / "src"}
    try:
        times: dict[str, list[dict]] = {name: [] for name in sides}
        for i in range(args.runs):
            for name, src in sides.items():
                outputs = scratch / f"{name.replace(' ', '_')}.npz" if i == 0 else None
                times[name].append(run_side(src, outputs)["times"])
                per = ", ".join(f"{d} {t[0]:.2f} s" for d, t in times[name][-1].items())
                print(f"run {i + 1} ({name}): {per}", flush=True)
        print("\none subject, both designs (5 x 320 s at 1 ms, recorded at 100 Hz):")
        medians = {}
        for name, runs in times.items():
            wall = [sum(t[0] for t in r.values()) for r in runs]
            cpu = [sum(t[1] for t in r.values()) for r in runs]
            medians[name] = (statistics.median(wall), statistics.median(cpu))
            print(
                f"{name:>14}: wall median {medians[name][0]:.2f} s "
                f"(range {min(wall):.2f}-{max(wall):.2f}), CPU median {medians[name][1]:.2f} s"
            )
        ratio = [medians["baseline"][k] / medians["this checkout"][k] for k in (0, 1)]
        print(f"baseline / this checkout: {ratio[0]:.2f}x wall, {ratio[1]:.2f}x CPU (medians)")
        print("\nthe outputs, baseline against this checkout (np.array_equal and bytes):")
        same = compare(scratch / "baseline.npz", scratch / "this_checkout.npz")
        print("every output bit for bit identical" if same else "SOME OUTPUTS DIFFER")
    finally:
        subprocess.run(["git", "worktree", "remove", "--force", str(worktree)], cwd=REPO)
        shutil.rmtree(scratch, ignore_errors=True)
    return 0 if same else 1


if __name__ == "__main__":
    raise SystemExit(main())
