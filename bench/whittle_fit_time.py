"""Benchmark: one subject's Whittle fit from 5 x 300 s at 100 Hz, beside a baseline commit.

The trials come from the fine-step RK4 oracle of the tests (``tests/continuous_body.py``:
Masani's average loop, exact delay, simulated at 0.5 ms and recorded through the HBEDB's
10 Hz zero-phase Butterworth), plus 20 urad white sensor noise; their simulation is not
timed. Both sides fit the same trials: this checkout's ``fit_whittle`` and a baseline
commit's (default ``fa7d3e1``, the fit before its closed-form gradient), imported from a
``git worktree`` of it (``PYTHONPATH`` before this checkout's editable install) in a
worker process of this script. The sides alternate, ``--rounds`` times, so both see the
machine at the same moments; each worker times ``--runs`` fits after one untimed fit
(NumPy's and SciPy's first-call costs). Reports each side's median and range, the ratio
of the medians, and how far apart the two optima are: the largest difference of any
free parameter or combination in units of the baseline's SE, and of the
log-likelihoods.

Designs: ``white`` (white torque noise, tau and 1/wn known: five gains, sd_n3 and the
sensor noise free) and ``coloured`` (motor noise of 100 s and torque noise of 0.25 s, tau
and 1/wn known, every gain and amplitude free).

BLAS runs single-threaded, as in a Snakemake rule of ``threads: 1`` (which sets
OMP/OPENBLAS/MKL_NUM_THREADS): L-BFGS-B's small BLAS calls cost milliseconds each when
OpenBLAS wakes its threads, which doubles the fit's time on this 2-core machine. Set
``OPENBLAS_NUM_THREADS`` yourself to measure otherwise.

Usage:  python bench/whittle_fit_time.py [--baseline fa7d3e1] [--rounds 3] [--runs 3]
                                          [--starts 4] [--design white]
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
from pathlib import Path

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")  # before NumPy loads its BLAS

import numpy as np  # noqa: E402

REPO = Path(__file__).resolve().parents[1]
FS, H = 100.0, 5e-4
BODY = {"m": 59.2, "h": 0.846, "inertia": 55.2}  # tests/continuous_body.AVERAGE
LOWPASS = {"cutoff_hz": 10.0, "order": 4, "zero_phase": True}
START = dict(k=400.0, b=20.0, kp=300.0, ki=50.0, kd=150.0)
DESIGNS = {
    "white": dict(sim=dict(disturbance_psd=2.25), taus=[0.0, 0.0, 0.0],
                  fixed=dict(tau=0.08, inv_omega_n=0.1, sd_n1=0.0, sd_n2=0.0)),
    "coloured": dict(sim=dict(disturbance_psd=0.0, ou_motor=(4.5, 100.0),
                              ou_torque=(0.2, 0.25)), taus=[100.0, 100.0, 0.25],
                     fixed=dict(tau=0.08, inv_omega_n=0.1, sd_n1=0.0)),
}  # fmt: skip


def worker(data: Path, design: str, starts: int, runs: int) -> None:
    """Fit the saved trials ``runs`` times with whichever quietstance is first on the path."""
    import time

    import quietstance
    from quietstance.identification.whittle import fit_whittle

    d = DESIGNS[design]
    trials = list(np.load(data))
    kw = dict(noise_taus=d["taus"], fixed=d["fixed"], start=START, n_starts=starts,
              lowpass=LOWPASS, filter_rate=1 / H)  # fmt: skip
    fit_whittle(trials, FS, BODY, **dict(kw, n_starts=1))  # untimed: first-call costs
    times = []
    for _ in range(runs):
        t0 = time.perf_counter()
        fit = fit_whittle(trials, FS, BODY, **kw)
        times.append(time.perf_counter() - t0)
    print(json.dumps({
        "module": quietstance.__file__, "times": times, "estimates": fit.estimates,
        "se": fit.bound.se, "log_likelihood": fit.log_likelihood,
        "starts": [s["log_likelihood"] for s in fit.starts],
        "table": fit.table().to_string(index=False, float_format=lambda v: f"{v:.4g}"),
    }))  # fmt: skip


def run_side(src: Path, data: Path, design: str, starts: int, runs: int) -> dict:
    """One worker process importing quietstance from ``src``; its JSON report."""
    env = os.environ | {"PYTHONPATH": str(src)}
    cmd = [sys.executable, __file__, "--worker", str(data), "--design", design,
           "--starts", str(starts), "--runs", str(runs)]  # fmt: skip
    done = subprocess.run(cmd, env=env, capture_output=True, text=True, check=False)
    if done.returncode != 0:
        sys.exit(f"the worker on {src} failed:\n{done.stderr[-3000:]}")
    out = json.loads(done.stdout.strip().splitlines()[-1])
    if not Path(out["module"]).resolve().is_relative_to(src.resolve()):
        sys.exit(f"the worker on {src} imported {out['module']}")
    return out


def main() -> None:
    """Simulate each design's trials once, then time both sides' fits, alternately."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--baseline", default="fa7d3e1", help="git commit to compare with")
    ap.add_argument("--rounds", type=int, default=3, help="alternations of the two sides")
    ap.add_argument("--runs", type=int, default=3, help="timed fits per side and round")
    ap.add_argument("--starts", type=int, default=4)
    ap.add_argument("--design", choices=[*DESIGNS, "all"], default="all")
    ap.add_argument("--worker", type=Path, help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.worker is not None:
        return worker(args.worker, args.design, args.starts, args.runs)
    sys.path.insert(0, str(REPO / "tests"))
    from continuous_body import simulate_lab

    tmp = Path(tempfile.mkdtemp(prefix="whittle_fit_time_"))
    tree = tmp / "baseline"
    subprocess.run(["git", "worktree", "add", "--detach", str(tree), args.baseline],
                   cwd=REPO, check=True, capture_output=True)  # fmt: skip
    sides = {"baseline": tree / "src", "this checkout": REPO / "src"}
    try:
        rng = np.random.default_rng(0)
        for name in DESIGNS if args.design == "all" else [args.design]:
            d = DESIGNS[name]
            trials = [
                simulate_lab(300.0, fs=FS, h=H, seed=100 + i, **d["sim"])[0]
                + 2e-5 * rng.standard_normal(30_000)
                for i in range(5)
            ]
            data = tmp / f"{name}.npy"
            np.save(data, np.array(trials))
            times: dict[str, list[float]] = {side: [] for side in sides}
            last = {}
            for _ in range(args.rounds):
                for side, src in sides.items():
                    last[side] = run_side(src, data, name, args.starts, args.runs)
                    times[side] += last[side]["times"]
            blas = os.environ["OPENBLAS_NUM_THREADS"]
            print(f"== {name}: BLAS threads {blas}, {args.starts} starts, "
                  f"{args.rounds} x {args.runs} fits per side")  # fmt: skip
            for side, values in times.items():
                print(f"{side:>14}: median {statistics.median(values):.3f} s "
                      f"(range {min(values):.3f}-{max(values):.3f} s)")  # fmt: skip
            ratio = statistics.median(times["baseline"]) / statistics.median(
                times["this checkout"])  # fmt: skip
            print(f"baseline / this checkout: {ratio:.2f}x (medians)")
            base, new = last["baseline"], last["this checkout"]
            diff = {q: (new["estimates"][q] - base["estimates"][q]) / s
                    for q, s in base["se"].items()}  # fmt: skip
            worst = max(diff, key=lambda q: abs(diff[q]))
            print(
                f"largest difference of the optima: {diff[worst]:+.2e} SE ({worst}); "
                f"log-likelihood {new['log_likelihood'] - base['log_likelihood']:+.2e}"
            )
            rel = {q: new["se"][q] / base["se"][q] - 1 for q in base["se"]}
            worst_se = max(rel, key=lambda q: abs(rel[q]))
            print(f"largest relative difference of the SEs: {rel[worst_se]:+.2e} ({worst_se})")
            for side in sides:
                print(f"{side}'s starts' log-likelihoods:",
                      [round(v, 1) for v in last[side]["starts"]])  # fmt: skip
            print(new["table"])
    finally:
        subprocess.run(["git", "worktree", "remove", "--force", str(tree)], cwd=REPO,
                       check=False, capture_output=True)  # fmt: skip
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    main()
