"""Calibration of the Whittle fit: bias and error spread against the Cramer-Rao bound, coverage.

Draws Gaussian lean series whose spectrum is the model's own (``sway_spectrum`` at
Masani's average loop, the HBEDB's 10 Hz filter, 20 urad sensor noise), by random phases
and amplitudes on a grid four times the trial's length, cropped to 5 x 300 s at 100 Hz;
fits each with ``fit_whittle`` (tau and 1/wn known) and reports per quantity the median
|error|, the mean error (bias) in units of the bound's SE at the truth (``whittle_crlb``)
with its own SE, the ratio of the estimates' SD to that bound, and the coverage of the
95 % intervals with its binomial SE. This checks the likelihood's optimiser and its
information, not the model: the data are the model's (the tests' oracles check that).

Designs: ``white`` (white torque noise only) and ``coloured`` (Masani's three noises,
the cohort's SDs and time constants 100, 100 and 0.25 s, every amplitude free).

Measured (200 subjects, white): Ki's intervals cover 0.91 (+-0.02), its estimates
biased by -0.52 (+-0.07) SE with a spread 1.04x the bound; the bias is the lowest
periodogram ordinate's (f = 1/300 Hz, where the integral action's dip makes the
tapered periodogram's expectation exceed S): the same with bins of every ordinate
(-0.53), a taper of 0.5 (-0.39) or a Hann taper (-0.51), and ``--skip-lowest 1``
(-0.13, 0.945) or ``2`` (-0.05, 0.95) removes it at 5 or 8 % on Ki's SE. Under the
coloured design Ki is unbiased (0.00 SE, 0.94, 100 subjects) and skipping costs 28 % on
Ki's SE and 47 % on K + Kp's. The earlier 0.85 was 40 subjects (+-0.035).

Measured on 2026-12-22, where B >= 0 binds (B at 0 in about a third of the white fits):
white, 400 draws: K, Kd and B + Kd cover 0.97, 0.98 and 0.97 (+-0.01), spread 0.85-0.87
of the bound (a Wald interval at one binding bound loses its miss on one side: about
0.975); K + Kp 0.97 (spread 1.03), Ki 0.90 (bias -0.59 SE, above). Coloured, 300 draws:
K + Kp 0.98, Ki 0.97, and K, Kd, B + Kd 1.00 (spread 0.61-0.63: B, unidentified, sits at
0 in most fits, so they are in effect estimated with B known).

Usage:  python bench/whittle_calibration.py [--design white] [--reps 40] [--skip-lowest 0]
"""

from __future__ import annotations

import argparse
import os
import time

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")  # before NumPy loads its BLAS

import numpy as np  # noqa: E402

from quietstance.identification.whittle import fit_whittle  # noqa: E402
from quietstance.identification.whittle_bound import whittle_crlb  # noqa: E402
from quietstance.identification.whittle_spectrum import sway_spectrum  # noqa: E402

BODY = {"m": 59.2, "h": 0.846, "inertia": 55.2}
LOOP = dict(k=600.0, b=5.0, kp=100.0, ki=100.0, kd=200.0, tau=0.08, inv_omega_n=0.1)
LOWPASS = {"cutoff_hz": 10.0, "order": 4}
FS, N_TRIALS, N = 100.0, 5, 30_000
DESIGNS = {
    "white": (dict(LOOP, sd_n1=0.0, sd_n2=0.0, sd_n3=15.0, sd_sensor=2e-5), [0.0, 0.0, 0.0],
              dict(tau=0.08, inv_omega_n=0.1, sd_n1=0.0, sd_n2=0.0)),
    "coloured": (dict(LOOP, sd_n1=0.005, sd_n2=4.5, sd_n3=0.2, sd_sensor=2e-5),
                 [100.0, 100.0, 0.25], dict(tau=0.08, inv_omega_n=0.1)),
}  # fmt: skip
START = dict(k=400.0, b=20.0, kp=300.0, ki=50.0, kd=150.0)
QUANTITIES = ("k+kp", "b+kd", "k", "kp", "ki", "kd")


def _draw(rng: np.random.Generator, spectrum: np.ndarray, n: int) -> np.ndarray:
    """One Gaussian series of one-sided spectrum ``spectrum`` at j fs / n, cropped to N."""
    x = np.zeros(n // 2 + 1, complex)
    x[1:] = np.sqrt(spectrum * FS * n / 4) * (
        rng.standard_normal(spectrum.size) + 1j * rng.standard_normal(spectrum.size)
    )
    return np.fft.irfft(x, n)[:N]


def main() -> None:
    """Fit ``--reps`` synthetic subjects of one design; print the calibration table."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--design", choices=list(DESIGNS), default="white")
    ap.add_argument("--reps", type=int, default=40)
    ap.add_argument("--skip-lowest", type=int, default=0, help="fit_whittle's skip_lowest")
    args = ap.parse_args()
    truth, taus, fixed = DESIGNS[args.design]
    n = 4 * N
    f = np.arange(1, n // 2 + 1) * FS / n
    spectrum = sway_spectrum(truth, f, FS, BODY, noise_taus=taus, lowpass=LOWPASS)
    free = [k for k in truth if k not in fixed]
    bound = whittle_crlb(truth, FS, BODY, [N / FS] * N_TRIALS, free=free, noise_taus=taus,
                         lowpass=LOWPASS, skip_lowest=args.skip_lowest)  # fmt: skip
    rng = np.random.default_rng(5)
    est = {q: [] for q in QUANTITIES}
    cover = {q: [] for q in QUANTITIES}
    times = []
    for r in range(args.reps):
        trials = [_draw(rng, spectrum, n) for _ in range(N_TRIALS)]
        t0 = time.perf_counter()
        fit = fit_whittle(trials, FS, BODY, noise_taus=taus, fixed=fixed, lowpass=LOWPASS,
                          start=START, seed=r, skip_lowest=args.skip_lowest)  # fmt: skip
        times.append(time.perf_counter() - t0)
        for q in QUANTITIES:
            est[q].append(fit.estimates[q])
            low, high = fit.ci95[q]
            cover[q].append(low <= bound.values[q] <= high)
    print(f"{args.design}: {args.reps} subjects, skip_lowest {args.skip_lowest}, "
          f"fit time median {np.median(times):.2f} s")  # fmt: skip
    print("quantity  truth  median|err|  bias/CRLB    spread/CRLB  CRLB rel SE  coverage")
    for q in QUANTITIES:
        e, tv, se = np.array(est[q]), bound.values[q], bound.se[q]
        c = np.mean(cover[q])
        print(f"{q:8s} {tv:6.1f}  {100 * np.median(np.abs(e / tv - 1)):9.1f} %  "
              f"{(e.mean() - tv) / se:+5.2f}+-{e.std(ddof=1) / se / np.sqrt(e.size):.2f}  "
              f"{e.std(ddof=1) / se:9.2f}  {100 * bound.relative_se[q]:9.1f} %  "
              f"{c:6.2f}+-{np.sqrt(c * (1 - c) / e.size):.2f}")  # fmt: skip


if __name__ == "__main__":
    main()
