"""Nyquist screening of the delayed, open-loop-unstable quiet-standing loop.

Masani et al. 2014, Section 2.2.2: the closed loop is screened with the Nyquist
criterion, with a gain margin of 2 dB and a phase margin of 5 degrees.

The plant has one right-half-plane pole (P = 1), so the closed loop is stable exactly
when the Nyquist curve of L(j omega), taken round the whole contour, encircles -1 once
counter-clockwise (N = -1 clockwise encirclements, Z = N + P = 0). The frequency
response is exact (the delay is e^{-j omega tau}, no Pade approximant), evaluated on a
logarithmic grid fine enough that omega tau is resolved, and every crossing is refined
by bisection. The encirclements are counted as signed crossings of the ray
(-inf, -1):

* omega > 0 and omega < 0 (mirror images) contribute twice the crossings for omega > 0;
* with Ki > 0 the contour's indentation round the integrator pole at s = 0 maps to a
  large clockwise arc through the negative real axis: +1;
* with Ki = 0, L(0) = -(Kp + K)/(m g h) is real; when it lies left of -1 the contour
  crosses the ray there once, in the direction of Im L just above omega = 0.

Margins:

* phase margin: at every gain crossover |L| = 1, PM = angle(L) + 180 deg wrapped to
  (-180, 180]; the loop passes when min |PM| >= the required margin (a rotation of the
  curve by less than that cannot reach -1);
* gain margins, at every -180 deg crossing (Im L = 0, Re L < 0): GM = -20 log10 |L|
  dB, positive for an upper margin (the gain may rise that much), negative for a lower
  one (the gain may fall that much). Two readings of "gain margin 2 dB":
  ``upper`` -- every upper margin >= 2 dB (MATLAB's ``margin``); ``both`` -- every
  crossing at least 2 dB away from 0 dB, lower ones included, and the crossing at
  omega = 0 when Ki = 0.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from .bodies import STANDARD_GRAVITY
from .loop import LoopGains, loop_gain

__all__ = ["frequency_grid", "screen", "stable_ranges"]

GAIN_READINGS = ("upper", "both")


def frequency_grid(
    omega_min: float = 1e-3, omega_max: float = 300.0, points_per_decade: int = 500
) -> np.ndarray:
    """A logarithmic frequency grid (rad/s).

    At the default 500 points per decade the step is 0.46 %, i.e. 1.4 rad/s at
    300 rad/s, where the delay phase omega tau (tau = 80 ms) moves by 0.11 rad per step;
    every crossing found on the grid is then refined by bisection.
    """
    decades = np.log10(omega_max) - np.log10(omega_min)
    n = int(np.ceil(decades * points_per_decade)) + 1
    return np.logspace(np.log10(omega_min), np.log10(omega_max), n)


def _bisect(
    gains: LoopGains, rows: np.ndarray, lo: np.ndarray, hi: np.ndarray, func, iterations: int = 50
) -> np.ndarray:
    """Refine roots of ``func(L)`` (a real function of L) bracketed in [lo, hi] (rad/s)."""
    sub = gains.take(rows)
    f_lo = func(_diag_l(sub, lo))
    for _ in range(iterations):
        mid = np.sqrt(lo * hi)
        f_mid = func(_diag_l(sub, mid))
        left = np.sign(f_mid) == np.sign(f_lo)
        lo = np.where(left, mid, lo)
        f_lo = np.where(left, f_mid, f_lo)
        hi = np.where(left, hi, mid)
    return np.sqrt(lo * hi)


def _diag_l(gains: LoopGains, omega: np.ndarray) -> np.ndarray:
    """L(j omega_i) for configuration i at its own frequency omega_i."""
    return loop_gain(gains, 1j * omega, elementwise=True)


def _tail_bound(gains: LoopGains, omega: float) -> np.ndarray:
    """Upper bound on |L(j w)| for all w >= omega (|NMS| <= 1, |D(jw)| <= w)."""
    p = gains.arrays()
    num = p["kp"] + p["ki"] / omega + p["kd"] * np.minimum(omega, p["derivative_n"])
    num = num + p["k"] + p["b"] * omega
    return num / (p["inertia"] * omega**2 - p["mgh"])


def screen(
    gains: LoopGains,
    *,
    phase_margin_deg: float = 5.0,
    gain_margin_db: float = 2.0,
    omega: np.ndarray | None = None,
    batch: int = 256,
) -> pd.DataFrame:
    """Screen every configuration of ``gains`` (a 1-D batch) with the Nyquist criterion.

    Returns
    -------
    DataFrame, one row per configuration, with columns
        ``encirclements_cw`` (clockwise encirclements of -1 over the whole contour),
        ``stable`` (closed-loop stability, N = -1), ``n_gain_crossovers``,
        ``min_abs_phase_margin_deg``, ``phase_margin_deg`` and
        ``phase_margin_omega_rad_s`` (the signed margin, positive when added delay
        moves the curve towards -1, and the frequency of that crossover),
        ``min_upper_gain_margin_db`` (inf if none),
        ``max_lower_gain_margin_db`` (the lower margin closest to 0 dB, -inf if none,
        including the omega = 0 crossing when Ki = 0), ``accepted_upper`` and
        ``accepted_both`` (stable and both margins met under each gain reading).
    """
    if len(gains.shape) != 1:
        raise ValueError("screen() takes a 1-D batch of configurations")
    if omega is None:
        omega = frequency_grid()
    omega = np.asarray(omega, dtype=float)
    bound = _tail_bound(gains, float(omega[-1]))
    if np.any(bound >= 0.5):
        raise ValueError(
            f"the frequency grid ends at {omega[-1]:g} rad/s, where |L| may still exceed "
            "0.5 for some configurations: extend omega_max"
        )
    n_cfg = gains.shape[0]
    results = []
    for start in range(0, n_cfg, batch):
        idx = np.arange(start, min(n_cfg, start + batch))
        sub = gains.take(idx)
        results.append(_screen_batch(sub, omega, phase_margin_deg, gain_margin_db))
    return pd.concat(results, ignore_index=True)


def _screen_batch(gains: LoopGains, omega: np.ndarray, pm_req: float, gm_req: float):
    p = gains.arrays()
    n = gains.shape[0]
    lw = loop_gain(gains, 1j * omega)  # (n, n_w)
    im, re, mag = lw.imag, lw.real, np.abs(lw)

    # --- crossings of the real axis (Im L changes sign) on the negative side
    ci, cj = np.nonzero(
        (np.sign(im[:, :-1]) != np.sign(im[:, 1:])) & (re[:, :-1] < 0) & (re[:, 1:] < 0)
    )
    w_c = _bisect(gains, ci, omega[cj], omega[cj + 1], lambda v: v.imag)
    l_c = _diag_l(gains.take(ci), w_c)
    direction = np.where(im[ci, cj] > 0, -1, 1)  # + -> - is counter-clockwise (-1)
    left_of_minus_one = l_c.real < -1.0
    cw = np.zeros(n, dtype=int)
    np.add.at(cw, ci[left_of_minus_one], 2 * direction[left_of_minus_one])
    gm_db = -20.0 * np.log10(np.abs(l_c))
    min_upper = np.full(n, np.inf)
    max_lower = np.full(n, -np.inf)
    upper = gm_db > 0
    np.minimum.at(min_upper, ci[upper], gm_db[upper])
    np.maximum.at(max_lower, ci[~upper], gm_db[~upper])

    # --- omega = 0: the integrator's indentation, or the real value L(0) when Ki = 0
    has_integrator = p["ki"] > 0
    cw += has_integrator.astype(int)
    l0 = -(p["kp"] + p["k"]) / p["mgh"]
    static_cross = (~has_integrator) & (l0 < -1.0)
    cw += np.where(static_cross, np.where(im[:, 0] < 0, -1, 1), 0)
    with np.errstate(divide="ignore"):
        gm0 = -20.0 * np.log10(np.abs(l0))
    zero_lower = ~has_integrator & (gm0 < 0)
    max_lower = np.where(zero_lower, np.maximum(max_lower, gm0), max_lower)
    zero_upper = ~has_integrator & (gm0 > 0)
    min_upper = np.where(zero_upper, np.minimum(min_upper, gm0), min_upper)

    # --- gain crossovers |L| = 1
    gi, gj = np.nonzero(np.sign(mag[:, :-1] - 1) != np.sign(mag[:, 1:] - 1))
    w_g = _bisect(gains, gi, omega[gj], omega[gj + 1], lambda v: np.abs(v) - 1.0)
    l_g = _diag_l(gains.take(gi), w_g)
    pm = np.degrees(np.angle(-l_g))  # angle(L) + 180 deg, wrapped to (-180, 180]
    min_pm = np.full(n, np.inf)
    np.minimum.at(min_pm, gi, np.abs(pm))
    n_gc = np.bincount(gi, minlength=n)
    # the signed margin and frequency of the crossover closest to -1
    signed_pm = np.full(n, np.nan)
    w_crit = np.full(n, np.nan)
    if gi.size:
        order = np.lexsort((np.abs(pm), gi))
        first = order[np.r_[True, np.diff(gi[order]) != 0]]
        signed_pm[gi[first]] = pm[first]
        w_crit[gi[first]] = w_g[first]

    stable = cw == -1
    pm_ok = min_pm >= pm_req
    upper_ok = min_upper >= gm_req
    lower_ok = max_lower <= -gm_req
    return pd.DataFrame(
        {
            "encirclements_cw": cw,
            "stable": stable,
            "n_gain_crossovers": n_gc,
            "min_abs_phase_margin_deg": min_pm,
            "phase_margin_deg": signed_pm,
            "phase_margin_omega_rad_s": w_crit,
            "min_upper_gain_margin_db": min_upper,
            "max_lower_gain_margin_db": max_lower,
            "accepted_upper": stable & pm_ok & upper_ok,
            "accepted_both": stable & pm_ok & upper_ok & lower_ok,
        }
    )


def stable_ranges(table: pd.DataFrame, readings=GAIN_READINGS) -> pd.DataFrame:
    """For ``stable`` and each reading's ``accepted_<reading>`` verdict, and each gain
    column of the grid, the smallest and largest value among the rows with that verdict
    (NaN if none) beside the grid's range."""
    rows = []
    for verdict in ["stable", *(f"accepted_{r}" for r in readings)]:
        accepted = table[table[verdict]]
        for col in GAIN_COLUMNS:
            values = accepted[col]
            rows.append(
                {
                    "verdict": verdict,
                    "gain": col,
                    "min_accepted": float(values.min()) if len(values) else np.nan,
                    "max_accepted": float(values.max()) if len(values) else np.nan,
                    "grid_min": float(table[col].min()),
                    "grid_max": float(table[col].max()),
                }
            )
    return pd.DataFrame(rows)


GAIN_COLUMNS = ["kp", "ki", "kd", "k", "inv_omega_n"]
GRID_COLUMNS = ["pendulum", "h", "m", "inertia", *GAIN_COLUMNS]


def build_grid(
    pendulums: list[dict],
    kp: list[float],
    ki: list[float],
    kd: list[float],
    k: list[float],
    inv_omega_n: list[float],
) -> pd.DataFrame:
    """Every combination of pendulum and gains (Masani et al., Appendix 2), one row each.

    ``pendulums`` are dicts with ``name``, ``h`` (m), ``m`` (kg) and ``inertia``
    (kg m^2). Rows are ordered by pendulum, then kp, ki, kd, k and inv_omega_n.
    """
    import itertools

    rows = []
    for pend in pendulums:
        for values in itertools.product(kp, ki, kd, k, inv_omega_n):
            rows.append(
                (
                    pend["name"],
                    float(pend["h"]),
                    float(pend["m"]),
                    float(pend["inertia"]),
                    *map(float, values),
                )
            )
    return pd.DataFrame(rows, columns=GRID_COLUMNS)


def gains_from_table(
    table: pd.DataFrame, b: float, tau: float, derivative_n: float, g: float = STANDARD_GRAVITY
) -> LoopGains:
    """The :class:`LoopGains` of every row of a grid table (see :func:`build_grid`)."""
    return LoopGains(
        kp=table["kp"].to_numpy(float),
        ki=table["ki"].to_numpy(float),
        kd=table["kd"].to_numpy(float),
        k=table["k"].to_numpy(float),
        b=float(b),
        tau=float(tau),
        inv_omega_n=table["inv_omega_n"].to_numpy(float),
        mgh=(table["m"] * g * table["h"]).to_numpy(float),
        inertia=table["inertia"].to_numpy(float),
        derivative_n=float(derivative_n),
    )


def screening_counts(table: pd.DataFrame, readings=GAIN_READINGS) -> pd.DataFrame:
    """Counts of stable and accepted configurations per pendulum and per gain value.

    One row per (reading, pendulum or "all", gain, value) with ``n_configurations``,
    ``n_stable`` and ``n_accepted``; gain "any" gives the totals.
    """
    rows = []
    for reading in readings:
        verdict = f"accepted_{reading}"
        for pend, sub in [("all", table), *table.groupby("pendulum", sort=False)]:
            rows.append(
                {
                    "reading": reading,
                    "pendulum": pend,
                    "gain": "any",
                    "value": np.nan,
                    "n_configurations": len(sub),
                    "n_stable": int(sub["stable"].sum()),
                    "n_accepted": int(sub[verdict].sum()),
                }
            )
            for gain in GAIN_COLUMNS:
                for value, grp in sub.groupby(gain):
                    rows.append(
                        {
                            "reading": reading,
                            "pendulum": pend,
                            "gain": gain,
                            "value": float(value),
                            "n_configurations": len(grp),
                            "n_stable": int(grp["stable"].sum()),
                            "n_accepted": int(grp[verdict].sum()),
                        }
                    )
    return pd.DataFrame(rows)


def screen_grid(
    grid: pd.DataFrame,
    *,
    b: float,
    tau: float,
    derivative_n: float,
    g: float = STANDARD_GRAVITY,
    phase_margin_deg: float,
    gain_margin_db: float,
    omega: np.ndarray | None = None,
) -> pd.DataFrame:
    """Masani et al. Appendix 2: the grid (:func:`build_grid`) with every row's
    :func:`screen` verdict and margins beside it (loop constants as in
    :func:`quietstance.simulate.loop_constants`)."""
    verdicts = screen(
        gains_from_table(grid, b, tau, derivative_n, g=g),
        phase_margin_deg=phase_margin_deg,
        gain_margin_db=gain_margin_db,
        omega=omega,
    )
    return pd.concat([grid, verdicts], axis=1)


__all__ += [
    "GAIN_COLUMNS",
    "GRID_COLUMNS",
    "build_grid",
    "gains_from_table",
    "screen_grid",
    "screening_counts",
]
