"""Identify each synthetic subject's controller from simulated, sensor-noisy sway.

Studies layer: imports the tools (:mod:`quietstance.identification.grid_fits`,
:mod:`quietstance.models.body`, :mod:`quietstance.rng`), the Masani study's cohort
recorder, this study's fits (:mod:`.fits`) and pandas.

For each subject of a cohort (:func:`quietstance.studies.masani2014.experiment.cohort.
draw_cohort`), each process-noise design and each trial length:

* the loop is simulated once, without sensor noise (:func:`simulate_subject`), and
  recorded as a lab records (the ``lab`` recording, :data:`RECORDINGS`): a body that
  moves between samples, simulated at a fine step (the Masani simulation's 1 ms), seen
  through the lab's low-pass (the HBEDB's: 10 Hz, 4th-order zero-lag Butterworth) and
  sampled at fs. The ``sampled`` recording, the loop simulated at the sampling step
  without a filter (its controller constant between samples), is kept for the record;
  the
  ``cohort`` design drives it with the subject's own noises (Masani et al.'s slow
  sensory and motor noise and the 0.25-s neuro-mechanical noise), the ``white`` design
  with white neuro-mechanical torque noise only (the white-noise assumption under which
  both estimators are consistent);
* white sensor noise is added at every cell of the grid (laser SD x COP SD), with the
  same standard normal draws scaled (common random numbers, so that cells differ by the
  noise level alone);
* the lean is theta = laser_d / laser_height and the torque T = m g COP with m from the
  anthropometric regression (never the true body); 1/wn is chosen by fit
  (:func:`quietstance.identification.grid_fits.scan_inv_omega_n`) at the default
  sensor noise and kept for the other cells; tau is known;
* model 1 (delay-free, Lee et al.) and model 2 (delayed PID with the NMS filter) are
  estimated by OLS and by the correlation estimator (CR(m) from lag 2 for model 1, the
  lagged-instrument estimator for model 2; :func:`.fits.identify_grid`), and every
  estimate is scored against its true value (:func:`.truth.true_values`).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import pandas as pd

from ..._checks import array, frame, integer, names, real
from ...identification.grid_fits import scan_inv_omega_n
from ...models.body import STANDARD_GRAVITY, anthropometry
from ...rng import make_rng
from ..masani2014.experiment.cohort import record_subject
from .fits import identify_grid
from .truth import true_values

__all__ = [
    "DESIGNS",
    "RECORDINGS",
    "changed_subjects",
    "identify_subject",
    "recorded_leans",
    "simulate_subject",
]

DESIGNS = ("white", "cohort")
"""The process-noise designs (module doc)."""

RECORDINGS = ("lab", "sampled")
"""How the synthetic subjects are recorded (module doc): simulated at a fine step and
recorded through the lab's filter at fs, or simulated at 1/fs (the earlier design)."""

LAB = {"design": "lab", "dt": 0.001, "lowpass": {"cutoff_hz": 10.0, "order": 4, "zero_phase": True}}
"""The default recording: the Masani simulation's step and the HBEDB's filter."""

G = STANDARD_GRAVITY


def changed_subjects(default: pd.DataFrame, variant: pd.DataFrame) -> pd.DataFrame:
    """Return the variant cohort's subjects whose controller differs from the default's.

    The two cohorts are drawn from one seed, subject by subject: a row differs where a
    gain or 1/wn differs, or where its group draws its own passive damping ``b``.
    Only these need identifying again.

    Parameters
    ----------
    default, variant : DataFrame
        The two cohort tables (:func:`quietstance.studies.masani2014.experiment.
        cohort.draw_cohort`), the same subjects in the same order.

    Returns
    -------
    DataFrame
        The changed rows of ``variant``.

    Raises
    ------
    TypeError, ValueError
        If ``default`` or ``variant`` is not a DataFrame with distinct column names (the error
        names the argument).
    ValueError
        If the tables do not hold the same subjects in the same order.

    Examples
    --------
    >>> d = pd.DataFrame({"id": ["Y1", "E1"], "k": 600.0, "kp": 100.0, "ki": 50.0,
    ...                   "kd": 200.0, "inv_omega_n": 0.1})
    >>> changed_subjects(d, d.assign(k=[600.0, 750.0]))["id"].tolist()
    ['E1']
    """
    default, variant = frame("default", default), frame("variant", variant)
    if list(default["id"]) != list(variant["id"]):
        raise ValueError("the default and variant cohorts must hold the same subjects in order")
    gains = ["k", "kp", "ki", "kd", "inv_omega_n"]
    differs = (variant[gains].to_numpy() != default[gains].to_numpy()).any(axis=1)
    if "b" in variant:  # a group's own passive damping
        differs |= variant["b"].notna().to_numpy()
    return variant[differs]


def simulate_subject(
    subject: Mapping[str, Any],
    design: str,
    *,
    n_trials: int,
    duration: float,
    transient: float,
    fs: float,
    loop: Mapping[str, float],
    noise_taus: Sequence[float],
    white_sd_n3: float,
    seed: int,
    recording: Mapping[str, Any] = LAB,
) -> list[pd.DataFrame]:
    """Simulate a subject's trials without sensor noise under a process-noise design.

    Parameters
    ----------
    subject : mapping
        A cohort row.
    design : {"white", "cohort"}
        The process noise (module doc).
    n_trials : int
        Trials.
    duration, transient : float
        Recorded length and discarded start (s).
    fs : float
        Sampling rate (Hz).
    loop : mapping
        ``b``, ``tau``, ``g`` and ``derivative_n`` of the loop.
    noise_taus : sequence of float, length 3
        The cohort design's noise time constants (s).
    white_sd_n3 : float
        The white design's torque-noise SD per sample at fs (N m): its density
        white_sd_n3^2 / fs (N^2 m^2 / Hz), kept at any simulation step (per step
        white_sd_n3 / sqrt(fs dt)).
    seed : int
        Root seed (the subject's id and the design key the draws).
    recording : mapping, default :data:`LAB`
        ``design`` (:data:`RECORDINGS`); for ``lab``, also ``dt`` (the simulation step,
        s) and ``lowpass`` (``cutoff_hz``, ``order``, ``zero_phase``: the lab's filter,
        :func:`quietstance.simulation.lab_record`).

    Returns
    -------
    list of DataFrame
        Per trial: ``cop_ap`` (m) and ``laser_d`` (m), noise-free.

    Raises
    ------
    TypeError, ValueError
        If ``n_trials``, ``fs``, ``duration``, ``noise_taus`` or ``white_sd_n3`` is not of its
        documented type, shape or range (the error names the argument).

    Examples
    --------
    >>> subject = {"id": "Y01", "true_m": 60.0, "true_h": 0.87, "true_inertia": 61.0,
    ...            "kp": 100.0, "ki": 100.0, "kd": 200.0, "k": 600.0, "inv_omega_n": 0.1,
    ...            "laser_height": 0.99, "sd_n1": 0.005, "sd_n2": 4.5, "sd_n3": 0.2}
    >>> loop = {"b": 5.0, "tau": 0.08, "g": 9.81, "derivative_n": float("inf")}
    >>> trials = simulate_subject(subject, "white", n_trials=1, duration=2.0, transient=1.0,
    ...                           fs=100.0, loop=loop, noise_taus=[100.0, 100.0, 0.25],
    ...                           white_sd_n3=15.0, seed=1)
    >>> trials[0].shape
    (200, 2)
    """
    n_trials, fs = integer("n_trials", n_trials, minimum=1), real("fs", fs, minimum=0, strict=True)
    duration = real("duration", duration, minimum=0, strict=True)
    noise_taus = array("noise_taus", noise_taus, ndim=1, minimum=0, strict=True)
    white_sd_n3 = real("white_sd_n3", white_sd_n3, minimum=0)
    if design not in DESIGNS:
        raise ValueError(f"design must be one of {DESIGNS}; got {design!r}")
    if recording.get("design") not in RECORDINGS:
        raise ValueError(
            f"recording['design'] must be one of {RECORDINGS}; got {recording.get('design')!r}"
        )
    lab = recording["design"] == "lab"
    dt = float(recording["dt"]) if lab else 1.0 / fs
    row = dict(subject)
    taus = list(noise_taus)
    if design == "white":
        # the same density at any step: white_sd_n3 per sample at fs
        row.update(sd_n1=0.0, sd_n2=0.0, sd_n3=float(white_sd_n3) / np.sqrt(fs * dt))
        taus = [taus[0], taus[1], 1e-9]  # exp(-dt / tau) = 0: white at the step
    trials = record_subject(
        row | {"id": f"{row['id']}-{design}"},
        n_trials=n_trials,
        duration=duration,
        transient=transient,
        fs=fs,
        b=float(loop["b"]),
        tau=float(loop["tau"]),
        noise_taus=taus,
        sensor_sd={"cop_ap": 0.0, "f_ap": 0.0, "laser_d": 0.0},
        seed=seed,
        g=float(loop["g"]),
        derivative_n=float(loop["derivative_n"]),
        dt=dt,
        lowpass=dict(recording["lowpass"]) if lab else None,
    )
    return [t[["cop_ap", "laser_d"]] for t in trials]


def identify_subject(
    subject: Mapping[str, Any],
    *,
    designs: Sequence[str],
    durations: Sequence[float],
    laser_sds: Sequence[float],
    cop_sds: Sequence[float],
    default_sensors: Mapping[str, float],
    n_trials: int,
    transient: float,
    fs: float,
    loop: Mapping[str, float],
    noise_taus: Sequence[float],
    white_sd_n3: float,
    inv_omega_n_grid: Sequence[float],
    model1: Mapping[str, Any],
    model2: Mapping[str, Any],
    seed: int,
    recording: Mapping[str, Any] = LAB,
    recorded: Mapping[str, Sequence[pd.DataFrame]] | None = None,
) -> pd.DataFrame:
    """Identify one subject over every design, trial length and sensor-noise cell.

    Parameters
    ----------
    subject : mapping
        A cohort row (public and true properties).
    designs : sequence of str
        Process-noise designs (:data:`DESIGNS`).
    durations : sequence of float
        Trial lengths (s); the trials are simulated at the longest and cut.
    laser_sds, cop_sds : sequence of float
        The grid of white sensor-noise SDs (m) of the laser and the COP.
    default_sensors : mapping
        ``laser_d`` and ``cop_ap``: the cell where 1/wn is chosen.
    n_trials, transient, fs, loop, noise_taus, white_sd_n3, seed, recording
        As :func:`simulate_subject`.
    inv_omega_n_grid : sequence of float
        Candidate 1/wn values (s).
    model1, model2 : mapping
        As :func:`.fits.identify_trials`.
    recorded : mapping of str to list of DataFrame, optional
        Per design, the subject's noise-free trials at the longest duration, as
        :func:`simulate_subject` returns them with these arguments (so that another
        analysis of the same recordings, e.g. :func:`.ml.fit_ml`, need not simulate
        them again); simulated here if None.

    Returns
    -------
    DataFrame
        One row per (design, duration, laser_sd, cop_sd, model, estimator, quantity):
        the subject's ``id`` and ``group``, ``estimate``, ``se`` (model 2), ``true``,
        ``error_pct`` = 100 (estimate / true - 1) (NaN where the true value is 0), and
        ``inv_omega_n_chosen``.

    Raises
    ------
    TypeError, ValueError
        If ``designs``, ``durations``, ``laser_sds``, ``cop_sds``, ``inv_omega_n_grid``,
        ``n_trials``, ``fs``, ``noise_taus`` or ``white_sd_n3`` is not of its documented type,
        shape or range (the error names the argument).

    Examples
    --------
    >>> subject = {"id": "Y01", "group": "young", "mass": 62.0, "height": 1.7,
    ...            "true_m": 60.0, "true_h": 0.87, "true_inertia": 61.0, "kp": 100.0,
    ...            "ki": 100.0, "kd": 200.0, "k": 600.0, "inv_omega_n": 0.1,
    ...            "laser_height": 0.99, "sd_n1": 0.005, "sd_n2": 4.5, "sd_n3": 0.2}
    >>> loop = {"b": 5.0, "tau": 0.08, "g": 9.81, "derivative_n": float("inf")}
    >>> t = identify_subject(subject, designs=["white"], durations=[30.0], laser_sds=[0.0],
    ...                      cop_sds=[0.0], default_sensors={"laser_d": 0.0, "cop_ap": 0.0},
    ...                      n_trials=1, transient=5.0, fs=100.0, loop=loop,
    ...                      noise_taus=[100.0, 100.0, 0.25], white_sd_n3=15.0,
    ...                      inv_omega_n_grid=[0.1], model1={"m": 5, "first_lag": 2},
    ...                      model2={"discard_s": 1.0, "torque_lags": [1, 2, 3]}, seed=1)
    >>> len(t)  # (2 + 7 quantities) x 2 estimators
    18
    """
    designs = names("designs", designs)
    durations = array("durations", durations, ndim=1, minimum=0, strict=True)
    laser_sds = array("laser_sds", laser_sds, ndim=1, minimum=0)
    cop_sds = array("cop_sds", cop_sds, ndim=1, minimum=0)
    inv_omega_n_grid = array("inv_omega_n_grid", inv_omega_n_grid, ndim=1, minimum=0, strict=True)
    n_trials, fs = integer("n_trials", n_trials, minimum=1), real("fs", fs, minimum=0, strict=True)
    noise_taus = array("noise_taus", noise_taus, ndim=1, minimum=0, strict=True)
    white_sd_n3 = real("white_sd_n3", white_sd_n3, minimum=0)
    body = anthropometry(float(subject["mass"]), float(subject["height"]))
    mgh, inertia = body.m * G * body.h, body.inertia
    truth = true_values(subject, float(loop["b"]))
    cells = [(lz, cz) for lz in laser_sds for cz in cop_sds]
    out = []
    for design in designs:
        if recorded is None:
            base = simulate_subject(
                subject,
                design,
                n_trials=n_trials,
                duration=max(durations),
                transient=transient,
                fs=fs,
                loop=loop,
                noise_taus=noise_taus,
                white_sd_n3=white_sd_n3,
                seed=seed,
                recording=recording,
            )
        else:
            base = _given(recorded, design, n_trials, int(round(max(durations) * fs)))
        z_laser, z_cop = _sensor_draws(seed, subject["id"], design, [len(t) for t in base])
        for duration in durations:
            n = int(round(duration * fs))
            lean, torque = _parts(base, z_laser, z_cop, n, subject["laser_height"], body.m * G)
            sd_l, sd_c = default_sensors["laser_d"], default_sensors["cop_ap"]
            chosen, _ = scan_inv_omega_n(
                [x[0] + sd_l * x[1] for x in lean],
                [y[0] + sd_c * y[1] for y in torque],
                fs,
                float(loop["tau"]),
                list(inv_omega_n_grid),
                discard_s=float(model2["discard_s"]),
                hold=str(model2.get("hold", "foh")),
            )
            per_cell = identify_grid(
                lean,
                torque,
                [([1.0, lz], [1.0, cz]) for lz, cz in cells],
                fs=fs,
                tau=float(loop["tau"]),
                inv_omega_n=chosen,
                mgh=mgh,
                inertia=inertia,
                model1=model1,
                model2=model2,
            )
            label = {"design": design, "duration_s": float(duration)}
            out += _scored(subject, label, cells, per_cell, truth, chosen)
    table = pd.DataFrame(out)
    if "se" not in table:
        table["se"] = np.nan
    return table


def recorded_leans(
    subject: Mapping[str, Any],
    trials: Sequence[pd.DataFrame],
    *,
    design: str,
    laser_sd: float,
    seed: int,
) -> list[np.ndarray]:
    """Return a subject's recorded lean at one laser noise, as :func:`identify_subject` sees it.

    theta = (laser_d + laser_sd z) / laser_height, with z the very standard normal
    draws :func:`identify_subject` scales at every cell of its grid (keyed by the seed,
    the subject's id and the design): another estimator given these leans analyses the
    same data as the regressions at that laser noise.

    Parameters
    ----------
    subject : mapping
        A cohort row (``id``, ``laser_height``).
    trials : sequence of DataFrame
        The noise-free trials of :func:`simulate_subject` (``laser_d``, m).
    design : {"white", "cohort"}
        Their process-noise design (it keys the draws).
    laser_sd : float
        The laser's white noise SD (m).
    seed : int
        The root seed given to :func:`identify_subject`.

    Returns
    -------
    list of ndarray
        Per trial, the lean (rad).

    Raises
    ------
    TypeError, ValueError
        If ``design``, ``laser_sd`` or ``seed`` is not of its documented type or range, or
        ``trials`` holds no trial with a ``laser_d`` column (the error names the argument).

    Examples
    --------
    >>> trial = pd.DataFrame({"laser_d": [0.01, 0.02, 0.03], "cop_ap": 0.0})
    >>> lean = recorded_leans({"id": "Y01", "laser_height": 1.0}, [trial], design="white",
    ...                       laser_sd=0.0, seed=1)
    >>> lean[0].tolist()
    [0.01, 0.02, 0.03]
    """
    if design not in DESIGNS:
        raise ValueError(f"design must be one of {DESIGNS}; got {design!r}")
    laser_sd = real("laser_sd", laser_sd, minimum=0)
    seed = integer("seed", seed, minimum=0)
    if isinstance(trials, pd.DataFrame) or not len(trials):
        raise TypeError("trials must be a non-empty list of DataFrames (one per trial)")
    frames = [frame(f"trials[{i}]", t, ["laser_d"]) for i, t in enumerate(trials)]
    height = real("subject['laser_height']", subject["laser_height"], minimum=0, strict=True)
    z_laser, _ = _sensor_draws(seed, subject["id"], design, [len(t) for t in frames])
    return [
        (t["laser_d"].to_numpy(float) + laser_sd * z) / height
        for t, z in zip(frames, z_laser, strict=True)
    ]


def _sensor_draws(
    seed: int, subject_id: Any, design: str, lengths: Sequence[int]
) -> tuple[list[np.ndarray], list[np.ndarray]]:
    """Draw the unit laser and COP noise of a subject's trials under a design (the grid's)."""
    rng = make_rng(seed, "identification_sensors", str(subject_id), design)
    z_laser = [rng.standard_normal(n) for n in lengths]
    return z_laser, [rng.standard_normal(n) for n in lengths]


def _given(
    recorded: Mapping[str, Sequence[pd.DataFrame]], design: str, n_trials: int, n: int
) -> list[pd.DataFrame]:
    """Return the given noise-free trials of a design, checked against the fits' needs."""
    if design not in recorded:
        raise ValueError(f"recorded has no trials of the design {design!r}")
    base = list(recorded[design])
    if len(base) != n_trials or any(len(t) < n for t in base):
        raise ValueError(
            f"recorded[{design!r}] must hold {n_trials} trials of at least {n} samples "
            f"(the longest duration at fs); got {[len(t) for t in base]}"
        )
    return base


def _parts(
    base: Sequence[pd.DataFrame],
    z_laser: Sequence[np.ndarray],
    z_cop: Sequence[np.ndarray],
    n: int,
    laser_height: float,
    weight: float,
) -> tuple[list[np.ndarray], list[np.ndarray]]:
    """Return each trial's first ``n`` samples as (noise-free, unit sensor noise) parts.

    In lean (rad: the laser over its height) and torque (N m: m g COP) units.
    """
    lean = [
        np.stack([t["laser_d"].to_numpy()[:n], zl[:n]]) / laser_height
        for t, zl in zip(base, z_laser, strict=True)
    ]
    torque = [
        np.stack([t["cop_ap"].to_numpy()[:n], zc[:n]]) * weight
        for t, zc in zip(base, z_cop, strict=True)
    ]
    return lean, torque


def _scored(
    subject: Mapping[str, Any],
    label: Mapping[str, Any],
    cells: Sequence[tuple[float, float]],
    per_cell: Sequence[list[dict]],
    truth: Mapping[str, float],
    chosen: float,
) -> list[dict[str, Any]]:
    """Return the rows of one design and duration, every estimate beside its truth."""
    out = []
    for (laser_sd, cop_sd), rows in zip(cells, per_cell, strict=True):
        for r in rows:
            true = truth[r["quantity"]]
            out.append(
                {
                    "id": subject["id"],
                    "group": subject["group"],
                    **label,
                    "laser_sd_m": float(laser_sd),
                    "cop_sd_m": float(cop_sd),
                    **r,
                    "true": true,
                    # a gain drawn at 0 has no relative error
                    "error_pct": 100.0 * (r["estimate"] / true - 1.0) if true else np.nan,
                    "inv_omega_n_chosen": chosen,
                    "inv_omega_n_true": float(subject["inv_omega_n"]),
                }
            )
    return out
