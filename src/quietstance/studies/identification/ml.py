"""The spectral maximum-likelihood (Whittle) fit of each synthetic subject's whole loop.

Studies layer: imports the Whittle tools (:func:`quietstance.identification.whittle.
fit_whittle`, :func:`quietstance.identification.whittle_bound.whittle_crlb`), the
anthropometric body (:func:`quietstance.models.body.anthropometry`), this study's truth
(:func:`.truth.true_values`) and pandas.

Each subject's recorded lean (:func:`.synthetic.recorded_leans`, the regressions' data
at the default sensor noise) is fitted under each configured *fit*: its first
``n_trials`` trials cut to ``duration`` s, with

* ``hold`` -- which of tau and 1/wn are held, and where: ``truth`` (at the subject's own
  values: the calibration reading, what the bound at the truth assumes), ``population``
  (tau at the loop's, 1/wn at the cohort's mean: what a lab knows) or ``free``;
* ``body`` -- the pendulum given to the fit: ``truth`` (the subject's m, h and I) or
  ``anthropometric`` (the regression from mass and height, as the regressions use).

The process-noise design fixes the noise model: under ``white`` the torque noise is
white (time constants 0) and n1 and n2 are held at 0 (known absent), the torque noise's
SD free; under ``cohort`` the three Ornstein-Uhlenbeck time constants are the
configured ones and the three amplitudes are free. The white sensor noise's SD is free
(held at 0 when the laser is noise-free). The five gains are always free. The lab's
filter is the recording's low-pass at the simulation step (``filter_rate`` = 1 / dt);
the ``sampled`` recording has none.

Beside every estimate, the Cramer-Rao SE of the same design at the subject's truth
(:func:`~quietstance.identification.whittle_bound.whittle_crlb`, the true body, the same
free parameters): what no unbiased estimator can beat, and what the estimate's spread
over the cohort is compared with (:func:`.ml_tables.ml_summary`).

A fit given inputs it does not estimate (the population's 1/wn, an anthropometric body)
may be told how well they are known (``input_sd``): its SEs and intervals then include
that uncertainty, and its bound is the design's with the inputs so known
(:func:`~quietstance.identification.whittle_inputs.input_uncertainty`); the estimates
are the same.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import pandas as pd

from ..._checks import array, integer, real, trials
from ...identification.whittle import fit_whittle
from ...identification.whittle_bound import (
    COMBINATIONS,
    SingularInformationError,
    _wald95,
    whittle_crlb,
)
from ...identification.whittle_inputs import BODY_INPUTS, input_uncertainty
from ...identification.whittle_spectrum import PARAMETERS
from ...models.body import anthropometry
from ...rng import make_rng
from .ml_tables import FIT_KEYS
from .synthetic import DESIGNS, LAB, RECORDINGS
from .truth import true_values

__all__ = ["BODIES", "HOLDS", "ML_COLUMNS", "STUDY_NAMES", "fit_ml", "ml_truth"]

HOLDS = ("truth", "population", "free")
"""Where a fit holds tau and 1/wn (module doc)."""

BODIES = ("truth", "anthropometric")
"""The body a fit is given (module doc)."""

STUDY_NAMES = {"k+kp": "k_plus_kp", "b+kd": "b_plus_kd"}
"""The Whittle fit's combinations under the study's names (:data:`.fits.QUANTITIES`)."""

ML_COLUMNS = [
    "id",
    "group",
    *FIT_KEYS,
    "laser_sd_m",
    "quantity",
    "estimate",
    "se",
    "se_data",
    "ci_low",
    "ci_high",
    "true",
    "error_pct",
    "crlb_se",
    "crlb_relative_se",
    "status",
    "converged",
    "at_bound",
    "n_starts",
    "best_start",
    "note",
]
"""The columns of :func:`fit_ml`'s table, in order."""


def ml_truth(
    subject: Mapping[str, Any],
    design: str,
    *,
    loop: Mapping[str, float],
    white_sd_n3: float,
    sensor_sd: float,
) -> dict[str, float]:
    """Return the true value of every parameter of the sway spectrum for one subject.

    The gains are :func:`.truth.true_values`' (B the loop's passive damping unless the
    subject has its own), tau the loop's and 1/wn the subject's. The noise SDs are the
    subject's ``sd_n1``, ``sd_n2`` and ``sd_n3`` under the ``cohort`` design, and 0, 0
    and ``white_sd_n3`` (per sample at fs, as
    :func:`quietstance.identification.whittle_spectrum.sway_spectrum` reads a white
    noise) under ``white``. The sensor noise is the laser's SD over its height (rad).

    Parameters
    ----------
    subject : mapping
        A cohort row (gains, ``inv_omega_n``, ``sd_n1``-``sd_n3``).
    design : {"white", "cohort"}
        The process-noise design.
    loop : mapping
        ``b`` (N m s/rad) and ``tau`` (s).
    white_sd_n3 : float
        The white design's torque-noise SD per sample (N m).
    sensor_sd : float
        The lean's white sensor-noise SD per sample (rad).

    Returns
    -------
    dict
        Every :data:`~quietstance.identification.whittle_spectrum.PARAMETERS` and the
        sums ``k_plus_kp`` and ``b_plus_kd``.

    Raises
    ------
    TypeError, ValueError
        If ``design``, ``white_sd_n3`` or ``sensor_sd`` is not of its documented type or
        range (the error names the argument).

    Examples
    --------
    >>> subject = {"k": 600.0, "kp": 100.0, "ki": 50.0, "kd": 200.0, "inv_omega_n": 0.1,
    ...            "sd_n1": 0.005, "sd_n2": 4.5, "sd_n3": 0.2}
    >>> t = ml_truth(subject, "white", loop={"b": 5.0, "tau": 0.08}, white_sd_n3=15.0,
    ...              sensor_sd=1e-5)
    >>> t["sd_n1"], t["sd_n3"], t["k_plus_kp"]
    (0.0, 15.0, 700.0)
    """
    if design not in DESIGNS:
        raise ValueError(f"design must be one of {DESIGNS}; got {design!r}")
    white_sd_n3 = real("white_sd_n3", white_sd_n3, minimum=0)
    sensor_sd = real("sensor_sd", sensor_sd, minimum=0)
    gains = true_values(subject, float(loop["b"]))
    noise = (
        (0.0, 0.0, white_sd_n3)
        if design == "white"
        else tuple(float(subject[f"sd_n{i}"]) for i in (1, 2, 3))
    )
    out = {g: gains[g] for g in ("k", "b", "kp", "ki", "kd")}
    out |= {"tau": float(loop["tau"]), "inv_omega_n": float(subject["inv_omega_n"])}
    out |= dict(zip(("sd_n1", "sd_n2", "sd_n3"), noise, strict=True)) | {"sd_sensor": sensor_sd}
    return out | {"k_plus_kp": gains["k_plus_kp"], "b_plus_kd": gains["b_plus_kd"]}


def fit_ml(
    subject: Mapping[str, Any],
    design: str,
    thetas: Sequence[np.ndarray],
    *,
    fits: Sequence[Mapping[str, Any]],
    fs: float,
    loop: Mapping[str, float],
    noise_taus: Sequence[float],
    white_sd_n3: float,
    laser_sd: float,
    population_inv_omega_n: float,
    n_starts: int,
    max_relative_se: float,
    bin_width: float,
    taper: float,
    seed: int,
    recording: Mapping[str, Any] = LAB,
    input_sd: Mapping[str, float] | None = None,
) -> pd.DataFrame:
    """Fit one subject's recorded lean by Whittle under each configured fit, beside the bound.

    Parameters
    ----------
    subject : mapping
        A cohort row (``id``, ``group``, ``mass``, ``height``, ``true_m``, ``true_h``,
        ``true_inertia``, ``laser_height``, the gains, ``inv_omega_n``, the noise SDs).
    design : {"white", "cohort"}
        The process-noise design of ``thetas`` (the module doc).
    thetas : sequence of ndarray
        The subject's recorded lean trials (rad) at ``fs``
        (:func:`.synthetic.recorded_leans`), at least as many and as long as every fit
        takes.
    fits : sequence of mapping
        Each ``name``, ``n_trials``, ``duration`` (s), ``hold`` (:data:`HOLDS`) and
        ``body`` (:data:`BODIES`).
    fs : float
        Sampling rate (Hz).
    loop : mapping
        ``b``, ``tau`` and ``derivative_n`` of the loop.
    noise_taus : sequence of 3 float
        The cohort design's noise time constants (s).
    white_sd_n3 : float
        The white design's torque-noise SD per sample (N m): the truth of ``sd_n3``.
    laser_sd : float
        The laser's noise SD (m) in ``thetas``: the truth of the sensor noise is
        laser_sd / laser_height (rad); 0 holds it at 0.
    population_inv_omega_n : float
        The population's 1/wn (s), held by the ``population`` fits.
    n_starts : int
        Starts of each fit (:func:`~quietstance.identification.whittle.fit_whittle`).
    max_relative_se : float
        Relative SE above which a quantity is "not identifiable".
    bin_width, taper : float
        The fit's pooling bins and Tukey taper
        (:func:`~quietstance.identification.whittle.fit_whittle`).
    seed : int
        Root seed; the random starts of a (subject, design, fit) are drawn from it.
    recording : mapping, default :data:`.synthetic.LAB`
        How ``thetas`` were recorded (:func:`.synthetic.simulate_subject`): the lab's
        low-pass applied at 1 / ``dt``, or none for ``sampled``.
    input_sd : mapping, optional
        The uncertainty of what a fit is given rather than estimates: ``inv_omega_n``
        (s), the population's spread of 1/wn, for the ``population`` fits, and the
        body's relative SDs ``m``, ``h`` and ``shape`` for the ``anthropometric`` ones
        (:func:`~quietstance.identification.whittle_inputs.input_uncertainty`). Their
        SEs and intervals then include it (plug-in, delta method), and their bound is
        the design's with those inputs known to within it. None (default): the inputs
        are taken as exact.

    Returns
    -------
    DataFrame
        Columns :data:`ML_COLUMNS`: one row per (fit, free parameter or combination
        with a free part), under the study's quantity names (``k_plus_kp``,
        ``b_plus_kd``): the estimate, its SE and 95 % interval (from the Whittle
        information at the estimate, widened by ``input_sd`` where the fit is given
        uncertain inputs), ``se_data`` (the information's alone), the truth,
        ``error_pct`` = 100 (estimate / true - 1) (NaN at a zero truth), the bound's SE
        and relative SE at the truth (its inputs known as the fit knows them),
        ``status`` ("identified" or "not identifiable", the fit's own reading of its SE
        against ``max_relative_se``), ``converged``, ``at_bound`` (the parameter, or a
        part of the sum, ended at a bound), ``n_starts``, ``best_start`` (the winning
        start's index, 0 the default start) and ``note`` (empty, or why the fit or the
        bound has no SE: a singular information).

    Raises
    ------
    TypeError, ValueError
        If ``design``, ``thetas``, ``fs``, ``white_sd_n3``, ``laser_sd``,
        ``population_inv_omega_n``, ``n_starts``, ``max_relative_se``, ``bin_width``,
        ``taper`` or ``seed`` is not of its documented type, shape or range, or a fit
        names an unknown hold or body or takes more trials or samples than ``thetas``
        hold (the error names the argument).

    Examples
    --------
    >>> from quietstance.studies.identification.synthetic import simulate_subject
    >>> subject = {"id": "Y01", "group": "young", "mass": 62.0, "height": 1.7,
    ...            "true_m": 60.0, "true_h": 0.87, "true_inertia": 61.0, "kp": 100.0,
    ...            "ki": 100.0, "kd": 200.0, "k": 600.0, "inv_omega_n": 0.1,
    ...            "laser_height": 0.99, "sd_n1": 0.005, "sd_n2": 4.5, "sd_n3": 0.2}
    >>> loop = {"b": 5.0, "tau": 0.08, "g": 9.81, "derivative_n": float("inf")}
    >>> trials = simulate_subject(subject, "white", n_trials=1, duration=30.0,
    ...                           transient=5.0, fs=100.0, loop=loop,
    ...                           noise_taus=[100.0, 100.0, 0.25], white_sd_n3=15.0, seed=1)
    >>> lean = [t["laser_d"].to_numpy() / 0.99 for t in trials]
    >>> t = fit_ml(subject, "white", lean, fs=100.0, loop=loop,
    ...            fits=[{"name": "1x30", "n_trials": 1, "duration": 30.0, "hold": "truth",
    ...                   "body": "truth"}], noise_taus=[100.0, 100.0, 0.25],
    ...            white_sd_n3=15.0, laser_sd=0.0, population_inv_omega_n=0.1, n_starts=1,
    ...            max_relative_se=0.3, bin_width=0.02, taper=0.2, seed=1)
    >>> t["quantity"].tolist()
    ['k', 'b', 'kp', 'ki', 'kd', 'sd_n3', 'k_plus_kp', 'b_plus_kd']
    """
    if design not in DESIGNS:
        raise ValueError(f"design must be one of {DESIGNS}; got {design!r}")
    fs = real("fs", fs, minimum=0, strict=True)
    data = trials("thetas", thetas)
    cohort_taus = array("noise_taus", noise_taus, ndim=1, minimum=0)
    if cohort_taus.size != 3:
        raise ValueError(f"noise_taus must hold 3 time constants; got {cohort_taus.size}")
    white_sd_n3 = real("white_sd_n3", white_sd_n3, minimum=0)
    laser_sd = real("laser_sd", laser_sd, minimum=0)
    population = real("population_inv_omega_n", population_inv_omega_n, minimum=0, strict=True)
    if input_sd is not None and not isinstance(input_sd, Mapping):
        raise TypeError(f"input_sd must be a mapping of input to SD or None; got {input_sd!r}")
    input_sd = dict(input_sd or {})
    options = {
        "n_starts": integer("n_starts", n_starts, minimum=1),
        "max_relative_se": real("max_relative_se", max_relative_se, minimum=0, strict=True),
        "bin_width": real("bin_width", bin_width, minimum=0),
        "taper": real("taper", taper, minimum=0, maximum=1),
    }
    seed = integer("seed", seed, minimum=0)
    if recording.get("design") not in RECORDINGS:
        raise ValueError(
            f"recording['design'] must be one of {RECORDINGS}; got {recording.get('design')!r}"
        )
    lab = recording["design"] == "lab"
    lab_filter = {
        "lowpass": dict(recording["lowpass"]) if lab else None,
        "filter_rate": 1.0 / float(recording["dt"]) if lab else None,
        "derivative_n": float(loop["derivative_n"]),
    }
    sensor_sd = laser_sd / real(
        "subject['laser_height']", subject["laser_height"], minimum=0, strict=True
    )
    truth = ml_truth(subject, design, loop=loop, white_sd_n3=white_sd_n3, sensor_sd=sensor_sd)
    taus = [0.0, 0.0, 0.0] if design == "white" else [float(t) for t in cohort_taus]
    known = {"sd_n1": 0.0, "sd_n2": 0.0} if design == "white" else {}
    if sensor_sd == 0:
        known["sd_sensor"] = 0.0  # a noise-free laser: known absent
    true_body = {k: float(subject[f"true_{k}"]) for k in ("m", "h", "inertia")}
    rows: list[dict[str, Any]] = []
    for i, spec in enumerate(fits):
        where = f"fits[{i}]"
        n_trials = integer(f"{where}['n_trials']", spec["n_trials"], minimum=1)
        duration = real(f"{where}['duration']", spec["duration"], minimum=0, strict=True)
        n = int(round(duration * fs))
        if n_trials > len(data) or any(x.size < n for x in data[:n_trials]):
            raise ValueError(
                f"{where} takes {n_trials} trials of {n} samples; thetas holds "
                f"{[x.size for x in data]}"
            )
        hold = spec["hold"]
        if hold not in HOLDS:
            raise ValueError(f"{where}['hold'] must be one of {HOLDS}; got {hold!r}")
        if spec["body"] not in BODIES:
            raise ValueError(f"{where}['body'] must be one of {BODIES}; got {spec['body']!r}")
        fixed = dict(known)
        if hold == "truth":
            fixed |= {"tau": truth["tau"], "inv_omega_n": truth["inv_omega_n"]}
        elif hold == "population":
            fixed |= {"tau": float(loop["tau"]), "inv_omega_n": population}
        body = (
            true_body
            if spec["body"] == "truth"
            else anthropometry(float(subject["mass"]), float(subject["height"]))
        )
        # what the fit is given, and how well it is known (none: taken as exact)
        given = {"inv_omega_n"} if hold == "population" else set()
        given |= set(BODY_INPUTS) if spec["body"] == "anthropometric" else set()
        inputs = {k: v for k, v in input_sd.items() if k in given}
        label = {
            "id": subject["id"],
            "group": subject["group"],
            "design": design,
            "fit": str(spec["name"]),
            "n_trials": n_trials,
            "duration_s": duration,
            "hold": hold,
            "body": spec["body"],
            "laser_sd_m": laser_sd,
        }
        start_seed = int(
            make_rng(
                seed, "identification_ml", str(subject["id"]), design, str(spec["name"])
            ).integers(2**31 - 1)
        )
        free = [p for p in PARAMETERS if p not in fixed]
        try:
            fit = fit_whittle(
                [x[:n] for x in data[:n_trials]],
                fs,
                body,
                noise_taus=taus,
                fixed=fixed,
                seed=start_seed,
                **options,
                **lab_filter,
            )
        except SingularInformationError as err:  # the data's verdict: a row says so
            rows += _failed(label, free, truth, f"fit: {err}")
            continue
        design_of = dict(noise_taus=taus, max_relative_se=options["max_relative_se"],
                         **lab_filter)  # fmt: skip
        true_params = {p: truth[p] for p in PARAMETERS}
        free_fit, note = fit.bound.free, ""
        try:
            if inputs:  # the bound of the design whose inputs are known as the fit's are
                bound = input_uncertainty(true_params, fs, true_body, [duration], n_trials,
                                          free=free_fit, inputs_sd=inputs,
                                          **design_of).prior  # fmt: skip
            else:
                bound = whittle_crlb(true_params, fs, true_body, [duration], n_trials,
                                     free=free_fit, **design_of)  # fmt: skip
            crlb, crlb_rel = bound.se, bound.relative_se
        except SingularInformationError as err:
            crlb, crlb_rel, note = {}, {}, f"bound: {err}"
        reading = fit.bound
        if inputs:  # the fit's SEs widened by its inputs' uncertainty (plug-in)
            try:
                reading = input_uncertainty(fit.estimates, fs, body, [duration], n_trials,
                                            free=free_fit, inputs_sd=inputs,
                                            covariance=fit.bound.covariance,
                                            at_bound=fit.at_bound, **design_of).plugin  # fmt: skip
            except SingularInformationError as err:
                note = f"{note}; inputs: {err}".lstrip("; ")
        best = int(np.argmax([s["log_likelihood"] for s in fit.starts]))
        intervals = _wald95(reading)
        for q, se_data in fit.bound.se.items():
            name = STUDY_NAMES.get(q, q)
            parts = COMBINATIONS.get(q, (q,))
            true, estimate = truth[name], fit.estimates[q]
            low, high = intervals[q]
            rows.append(
                label
                | {
                    "quantity": name,
                    "estimate": estimate,
                    "se": reading.se[q],
                    "se_data": se_data,
                    "ci_low": low,
                    "ci_high": high,
                    "true": true,
                    "error_pct": 100.0 * (estimate / true - 1.0) if true else np.nan,
                    "crlb_se": crlb.get(q, np.nan),
                    "crlb_relative_se": crlb_rel.get(q, np.nan),
                    "status": "identified" if reading.identifiable[q] else "not identifiable",
                    "converged": fit.converged,
                    "at_bound": any(p in fit.at_bound for p in parts),
                    "n_starts": len(fit.starts),
                    "best_start": best,
                    "note": note,
                }
            )
    return pd.DataFrame(rows, columns=ML_COLUMNS)


def _failed(
    label: Mapping[str, Any], free: Sequence[str], truth: Mapping[str, float], note: str
) -> list[dict[str, Any]]:
    """Rows of a fit whose information is singular: no estimate, "not identifiable"."""
    quantities = [*free, *(c for c, ps in COMBINATIONS.items() if set(ps) & set(free))]
    return [
        dict(label)
        | {
            "quantity": STUDY_NAMES.get(q, q),
            "true": truth[STUDY_NAMES.get(q, q)],
            "status": "not identifiable",
            "converged": False,
            "at_bound": False,
            "note": note,
        }
        for q in quantities
    ]
