"""Calibration of a Whittle fit whose inputs are a population's: exact against uncertain.

Each replicate is one person of a population: Masani's average loop with its own 1/wn
(0.1 s + 0.01 s N(0, 1): the cohort's spread, config masani2014.experiment.groups) and
its own body, off the anthropometric one by the cohort's errors (m 1 %, h 2 %, the shape
I / (m h^2) 5 %: masani2014.experiment.body.deviation_sd). Its lean is drawn from the
model's own spectrum at its truth (random phases and amplitudes, as
``bench/whittle_calibration.py``: this checks the intervals, not the model, which the
tests' fine-step oracle checks), 5 x 300 s at 100 Hz through the HBEDB's 10 Hz filter,
20 urad of sensor noise. The fit is what a lab can do: tau and 1/wn held at the
population's, the anthropometric body. Reported per quantity: the error spread over
the SE, and the coverage of the 95 % intervals, with

* ``exact``: the fit's own intervals (its inputs taken as known);
* ``uncertain``: widened by the inputs' uncertainty
  (:func:`quietstance.identification.whittle_inputs.input_uncertainty`, plug-in).

Measured on 2026-12-22 (``--reps 300``, white design): see the identification study's
docs (docs/studies/identification.md, "Inputs a fit is given").

Usage:  python bench/whittle_input_calibration.py [--design white] [--reps 300]
"""

from __future__ import annotations

import argparse
import os
import time

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")  # before NumPy loads its BLAS

import numpy as np  # noqa: E402

from quietstance.identification.whittle import fit_whittle  # noqa: E402
from quietstance.identification.whittle_inputs import input_uncertainty  # noqa: E402
from quietstance.identification.whittle_spectrum import sway_spectrum  # noqa: E402

BODY = {"m": 59.2, "h": 0.846, "inertia": 55.2}  # the anthropometric body given to the fit
LOOP = dict(k=600.0, b=5.0, kp=100.0, ki=100.0, kd=200.0, tau=0.08, inv_omega_n=0.1)
LOWPASS = {"cutoff_hz": 10.0, "order": 4}
FS, N_TRIALS, N = 100.0, 5, 30_000
INPUT_SD = {"inv_omega_n": 0.01, "m": 0.01, "h": 0.02, "shape": 0.05}
DESIGNS = {
    "white": (dict(LOOP, sd_n1=0.0, sd_n2=0.0, sd_n3=15.0, sd_sensor=2e-5), [0.0, 0.0, 0.0],
              dict(sd_n1=0.0, sd_n2=0.0)),
    "coloured": (dict(LOOP, sd_n1=0.005, sd_n2=4.5, sd_n3=0.2, sd_sensor=2e-5),
                 [100.0, 100.0, 0.25], {}),
}  # fmt: skip
QUANTITIES = ("k+kp", "b+kd", "ki", "kd", "sd_n3")


def _draw(rng: np.random.Generator, spectrum: np.ndarray, n: int) -> np.ndarray:
    """One Gaussian series of one-sided spectrum ``spectrum`` at j fs / n, cropped to N."""
    x = np.zeros(n // 2 + 1, complex)
    x[1:] = np.sqrt(spectrum * FS * n / 4) * (
        rng.standard_normal(spectrum.size) + 1j * rng.standard_normal(spectrum.size)
    )
    return np.fft.irfft(x, n)[:N]


def _person(rng: np.random.Generator, base: dict) -> tuple[dict, dict]:
    """A person's truth (its 1/wn) and body (off the anthropometric one)."""
    dm, dh, dk = (INPUT_SD[k] * rng.standard_normal() for k in ("m", "h", "shape"))
    m, h = BODY["m"] * np.exp(dm), BODY["h"] * np.exp(dh)
    inertia = BODY["inertia"] * np.exp(dm + 2 * dh + dk)
    truth = dict(base, inv_omega_n=base["inv_omega_n"] + INPUT_SD["inv_omega_n"] * rng.normal())
    return truth, {"m": m, "h": h, "inertia": inertia}


def main() -> None:
    """Fit ``--reps`` people of one design; print the two readings' calibration."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--design", choices=list(DESIGNS), default="white")
    ap.add_argument("--reps", type=int, default=300)
    args = ap.parse_args()
    if not 2 <= args.reps <= 10_000:
        raise SystemExit(f"--reps must lie in 2..10000; got {args.reps}")
    base, taus, known = DESIGNS[args.design]
    fixed = dict(known, tau=LOOP["tau"], inv_omega_n=LOOP["inv_omega_n"])
    n = 4 * N
    f = np.arange(1, n // 2 + 1) * FS / n
    rng = np.random.default_rng(20261222)
    err = {q: [] for q in QUANTITIES}
    se = {r: {q: [] for q in QUANTITIES} for r in ("exact", "uncertain")}
    started = time.perf_counter()
    for r in range(args.reps):
        truth, body = _person(rng, base)
        spectrum = sway_spectrum(truth, f, FS, body, noise_taus=taus, lowpass=LOWPASS)
        trials = [_draw(rng, spectrum, n) for _ in range(N_TRIALS)]
        fit = fit_whittle(trials, FS, BODY, noise_taus=taus, fixed=fixed, lowpass=LOWPASS,
                          start=LOOP, n_starts=1, seed=r)  # fmt: skip
        wide = input_uncertainty(fit.estimates, FS, BODY, [N / FS] * N_TRIALS,
                                 free=fit.bound.free, inputs_sd=INPUT_SD, noise_taus=taus,
                                 lowpass=LOWPASS, covariance=fit.bound.covariance,
                                 at_bound=fit.at_bound)  # fmt: skip
        true = dict(truth, **{"k+kp": truth["k"] + truth["kp"], "b+kd": truth["b"] + truth["kd"]})
        for q in QUANTITIES:
            log = q.startswith("sd")
            e = np.log(fit.estimates[q] / true[q]) if log else fit.estimates[q] - true[q]
            err[q].append(e)
            se["exact"][q].append(fit.bound.relative_se[q] if log else fit.bound.se[q])
            se["uncertain"][q].append(wide.plugin.relative_se[q] if log else wide.plugin.se[q])
        if (r + 1) % 50 == 0:
            print(f"{r + 1}/{args.reps} people ({time.perf_counter() - started:.0f} s)",
                  flush=True)  # fmt: skip
    print(f"{args.design}: {args.reps} people, 1/wn and body off the population's")
    print("quantity   truth   reading     spread/SE  coverage (+- binomial SE)")
    typical = dict(base, **{"k+kp": base["k"] + base["kp"], "b+kd": base["b"] + base["kd"]})
    for q in QUANTITIES:
        e = np.array(err[q])
        for reading in ("exact", "uncertain"):
            s = np.array(se[reading][q])
            c = float(np.mean(np.abs(e) <= 1.959963984540054 * s))
            print(f"{q:8s} {typical[q]:7.1f}"
                  f"   {reading:9s}  {np.std(e, ddof=1) / np.sqrt(np.mean(s**2)):8.2f}"
                  f"   {c:6.3f} +- {np.sqrt(c * (1 - c) / e.size):.3f}")  # fmt: skip


if __name__ == "__main__":
    main()
