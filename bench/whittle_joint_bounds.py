"""What the torque channel adds: Cramer-Rao bounds of lean, torque and both, and fit times.

For Masani's average loop (K 600, B 5, Kp 100, Ki 100, Kd 200 at tau 80 ms, 1/wn 0.1 s)
and the identification study's two noise designs (white torque noise of 15 N m per
sample; the cohort's n1 0.005 rad and n2 4.5 N m of 100 s, n3 0.2 N m of 0.25 s), with
tau and 1/wn known and everything else free, 5 x 300 s at 100 Hz through the HBEDB's
10 Hz zero-phase filter: the relative SE bound of K + Kp, B + Kd and Ki from the lean
alone (:func:`~quietstance.identification.whittle_bound.whittle_crlb`), from the ankle
torque alone (``channel="torque"``) and from both
(:func:`~quietstance.identification.whittle_joint.whittle_crlb_joint`), at a grid of
laser and force-plate noises. The study's default sensors are 10 um of laser at about
0.9 m (11 urad) and 50 um of COP noise (m g COP: 0.029 N m). Then the time of one
joint fit beside one lean fit of the same 5 x 300 s (spectra of the model, not a
simulation: the time of the fit alone).

Usage (from the repository root, about 30 s)::

    .venv/bin/python bench/whittle_joint_bounds.py
"""

from __future__ import annotations

import time

import numpy as np

from quietstance.identification.whittle import fit_whittle
from quietstance.identification.whittle_bound import whittle_crlb
from quietstance.identification.whittle_joint import fit_whittle_joint, whittle_crlb_joint

BODY = {"m": 59.2, "h": 0.846, "inertia": 55.2}
LOOP = dict(k=600.0, b=5.0, kp=100.0, ki=100.0, kd=200.0, tau=0.08, inv_omega_n=0.1)
LOWPASS = {"cutoff_hz": 10.0, "order": 4, "zero_phase": True}
DESIGNS = {
    "white": ([0.0, 0.0, 0.0], dict(sd_n1=0.0, sd_n2=0.0, sd_n3=15.0)),
    "cohort": ([100.0, 100.0, 0.25], dict(sd_n1=0.005, sd_n2=4.5, sd_n3=0.2)),
}
COP_TO_TORQUE = BODY["m"] * 9.81  # N m per m of COP
QUANTITIES = ("k+kp", "b+kd", "ki")


def bounds(design: str, laser: float, cop: float) -> dict[str, tuple[float, float, float]]:
    """Relative SE bounds (lean, torque, joint) of each quantity."""
    taus, noise = DESIGNS[design]
    torque = cop * COP_TO_TORQUE
    loop = dict(LOOP, **noise, sd_sensor=laser)
    free = ["k", "b", "kp", "ki", "kd", *[n for n, v in noise.items() if v > 0], "sd_sensor"]
    kw = dict(noise_taus=taus, lowpass=LOWPASS, filter_rate=1000.0)
    lean = whittle_crlb(loop, 100.0, BODY, [300.0] * 5, free=free, **kw)
    plate = whittle_crlb(dict(loop, sd_sensor=torque), 100.0, BODY, [300.0] * 5, free=free,
                         channel="torque", **kw)  # fmt: skip
    joint = whittle_crlb_joint(dict(loop, sd_torque=torque), 100.0, BODY, [300.0] * 5,
                               free=[*free, "sd_torque"], **kw)  # fmt: skip
    rel = (lean.relative_se, plate.relative_se, joint.relative_se)
    return {q: tuple(r[q] for r in rel) for q in QUANTITIES}


def _synthetic(n_trials: int, n: int, params: dict, seed: int) -> tuple[list, list]:
    """Lean and torque trials of the model's own spectral matrix (circulant synthesis):
    a time base for the fits, not an oracle of them."""
    from quietstance.identification.whittle_joint import JOINT_PARAMETERS, _JointModel
    from quietstance.identification.whittle_joint_data import pendulum_factor
    from quietstance.identification.whittle_spectrum import body_constants

    mgh, inertia = body_constants(BODY)
    f = np.fft.rfftfreq(n, 0.01)[1:]
    model = _JointModel(f, fs=100.0, mgh=mgh, inertia=inertia, noise_taus=np.zeros(3),
                        lowpass=(10.0, 4, 2), filter_rate=1000.0, n_alias=3,
                        derivative_n=np.inf)  # fmt: skip
    theta = np.array([params[k] for k in JOINT_PARAMETERS])
    (a, c, d), _ = model.evaluate(theta, np.zeros(0, np.int64))
    factor = pendulum_factor(f, mgh, inertia)  # the model's torque is a lean: y / P
    c, d = c * factor, d * factor**2
    rng = np.random.default_rng(seed)
    leans, torques = [], []
    for _ in range(n_trials):
        z = (rng.standard_normal((2, f.size)) + 1j * rng.standard_normal((2, f.size))) / 2
        x = np.sqrt(a) * z[0]
        y = c / np.sqrt(a) * z[0] + np.sqrt(np.maximum(d - c * c / a, 0.0)) * z[1]
        scale = np.sqrt(n * 100.0)  # one-sided S = 2 |X|^2 / (fs n)
        for out, v in ((leans, x), (torques, y)):
            out.append(np.fft.irfft(np.concatenate([[0.0], v * scale]), n))
    return leans, torques


def fit_times(repeats: int = 3) -> tuple[float, float]:
    """Median seconds of one lean fit and one joint fit of 5 x 300 s (white design)."""
    truth = dict(LOOP, **DESIGNS["white"][1], sd_sensor=1.1e-5, sd_torque=5e-5 * COP_TO_TORQUE)
    leans, torques = _synthetic(5, 30000, truth, 0)
    fixed = {"tau": 0.08, "inv_omega_n": 0.1, "sd_n1": 0.0, "sd_n2": 0.0}
    kw = dict(noise_taus=[0.0] * 3, fixed=fixed, lowpass=LOWPASS, filter_rate=1000.0)
    out = []
    for run in (lambda: fit_whittle(leans, 100.0, BODY, **kw),
                lambda: fit_whittle_joint(leans, torques, 100.0, BODY, **kw)):  # fmt: skip
        fit = run()  # compile
        print("  " + ", ".join(f"{q} {fit.estimates[q]:.4g}" for q in ("k+kp", "b+kd", "ki")))
        times = []
        for _ in range(repeats):
            t0 = time.perf_counter()
            run()
            times.append(time.perf_counter() - t0)
        out.append(float(np.median(times)))
    return out[0], out[1]


def main() -> int:
    print("relative SE bound, lean / torque / both (5 x 300 s, tau and 1/wn known)")
    print(f"{'design':<8}{'laser':>10}{'COP':>10}" + "".join(f"{q:>26}" for q in QUANTITIES))
    for design in DESIGNS:
        for laser in (1.1e-5, 1e-4, 1e-3):
            for cop in (5e-5, 5e-4):
                b = bounds(design, laser, cop)
                cells = "".join(
                    f"{b[q][0]:>8.3f} /{b[q][1]:>7.3f} /{b[q][2]:>7.3f}" for q in QUANTITIES
                )
                print(f"{design:<8}{laser:>10.1e}{cop:>10.1e}{cells}")
    print("\nfits of 5 x 300 s of the model's own spectra (truth K + Kp 700, B + Kd 205, Ki 100):")
    lean, joint = fit_times()
    print(f"\none fit of 5 x 300 s (4 starts): lean {lean:.2f} s, lean and torque {joint:.2f} s "
          f"({joint / lean:.1f}x)")  # fmt: skip
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
