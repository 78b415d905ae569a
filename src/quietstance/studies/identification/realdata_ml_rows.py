"""One HBEDB Whittle fit's rows, its intervals widened by the inputs it was given.

Studies layer: imports the tools (:mod:`quietstance.identification.whittle_inputs`);
:mod:`.realdata_ml` fits, this module turns a fit into its tidy rows.

A ``population`` fit holds 1/wn at the population's value, and every fit is given the
body from the metadata's mass and height by anthropometric regression: neither is the
person's own. Each fit's intervals are widened by their uncertainty (the plug-in of
:func:`~quietstance.identification.whittle_inputs.input_uncertainty`), and each row
keeps, per source of input error (``inv_omega_n``, ``m``, ``h``, ``shape``), the change of
its estimate per one SD of that source: the difference of two fits of one person (eyes
closed minus open) shares the person's inputs, so its SE uses the difference of these
effects, not their sum. The lean from the plate's low-pass COM estimate is computed with
the same body, so it moves with it (``lean_from_torque``); the integration estimate's
lean moves by a constant scale only. A constant scale of the lean (also the low-pass
lean's m / M, the fit's mass over the plate's) moves the noise SDs and no gain: the
effects leave it out, so the lean's SDs' effects miss m's 1 % in log, the gains' none.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from ...identification.whittle import WhittleFit
from ...identification.whittle_bound import (
    COMBINATIONS,
    Z95,
    SingularInformationError,
    WhittleBound,
    _wald95,
)
from ...identification.whittle_inputs import BODY_DIRECTIONS, BODY_INPUTS, input_uncertainty
from ...identification.whittle_spectrum import LOG_PARAMETERS, PARAMETERS

__all__ = ["NORMALISED", "SOURCES", "UNITS"]

NORMALISED = {"k": "1", "kp": "1", "k+kp": "1", "b": "s", "kd": "s", "b+kd": "s"}
"""The quantities also given over m g h, and the unit that leaves (stiffness 1, damping s)."""

UNITS = dict(
    k="N m/rad",
    b="N m s/rad",
    kp="N m/rad",
    ki="N m/(rad s)",
    kd="N m s/rad",
    tau="s",
    inv_omega_n="s",
    sd_n1="rad",
    sd_n2="N m",
    sd_n3="N m",
    **{"k+kp": "N m/rad", "b+kd": "N m s/rad"},
)
"""Each quantity's unit (the sensor noise's is the signal's: rad or N m)."""

SOURCES = ("inv_omega_n", *BODY_INPUTS)
"""The inputs whose error the HBEDB fits carry: the population's 1/wn, the body's m, h, k."""


@dataclass(frozen=True)
class _Widened:
    """A fit's plug-in bound and each quantity's change per one SD of each input source.

    Attributes
    ----------
    bound : WhittleBound
        The fit's own covariance plus J Sigma J^T (the SEs and flags to report).
    effects : dict of str to dict of str to float
        Per quantity (free parameter or combination), per source of :data:`SOURCES` the
        fit was given: the estimate's change (its units) per one SD of that source.
    log_mgh : dict of str to float
        log(m g h)'s change per one SD of each of the body's sources (m and h move it).
    """

    bound: WhittleBound
    effects: dict[str, dict[str, float]]
    log_mgh: dict[str, float]


def _widen(
    fit: WhittleFit | None,
    trials: Sequence[Any],
    error: str,
    *,
    fs: float,
    body: Mapping[str, float],
    inputs_sd: Mapping[str, float],
    signal: str,
    com_estimator: str,
    common: Mapping[str, Any],
) -> tuple[_Widened | None, str]:
    """Return ``fit``'s intervals widened by its inputs' uncertainty, and the error.

    Parameters
    ----------
    fit : WhittleFit or None
        The fit (:func:`~quietstance.identification.whittle.fit_whittle`); None (a
        failed fit) or no ``inputs_sd`` gives None.
    trials : sequence of ndarray
        Its trials (their lengths make the design).
    error : str
        The fit's error message; an information singular with the inputs is added to it
        (the fit's own SEs then stand).
    fs : float
        Sampling rate (Hz).
    body : mapping
        m (kg), h (m), inertia (kg m^2): the body given to the fit.
    inputs_sd : mapping of str to float
        SDs of the sources it was given (:data:`SOURCES`): 1/wn in s (only where the fit
        held it), the body's m, h and shape as relative SDs.
    signal : {"torque", "lean"}
        The plate's reading fitted.
    com_estimator : {"lowpass", "integration"}
        How a lean was computed from the plate (the low-pass estimate moves with the
        body).
    common : mapping
        The fit's spectrum options (``noise_taus``, ``lowpass``, ``filter_rate``,
        ``max_relative_se``).

    Returns
    -------
    tuple of (_Widened or None, str)

    Examples
    --------
    >>> import quietstance, pathlib
    >>> from quietstance.recordings.hbedb import open_hbedb
    >>> from quietstance.studies.identification.realdata_ml import hbedb_ml_units
    >>> from quietstance.studies.identification.realdata_ml import fit_hbedb_ml
    >>> db = open_hbedb(pathlib.Path(quietstance.__file__).parents[2] / "data/hbedb_sample")
    >>> kw = dict(signals=["torque"], readings=["population"], trial_readings=[], tau=0.08,
    ...           inv_omega_n=0.1, noise_taus=[100.0, 100.0, 0.25],
    ...           lowpass={"cutoff_hz": 10.0}, com_estimator="lowpass", discard_s=0.5,
    ...           min_duration=10.0, starts={"population": 1})
    >>> unit = hbedb_ml_units(db).iloc[:1]
    >>> t = fit_hbedb_ml(db, unit, input_sd={"inv_omega_n": 0.02, "m": 0.01, "h": 0.02,
    ...                  "shape": 0.05}, **kw).set_index("quantity")
    >>> bool(t.loc["k+kp", "se"] > t.loc["k+kp", "se_data"])
    True
    """
    if fit is None or not inputs_sd:
        return None, error
    try:
        u = input_uncertainty(
            fit.estimates,
            fs,
            dict(body),
            [len(x) / fs for x in trials],
            free=fit.bound.free,
            inputs_sd=dict(inputs_sd),
            covariance=fit.bound.covariance,
            at_bound=fit.at_bound,
            channel="torque" if signal == "torque" else "lean",
            lean_from_torque=signal == "lean" and com_estimator == "lowpass",
            **common,
        )
    except SingularInformationError as exc:  # the fit's own SEs stand; the row says so
        return None, f"{error}; inputs: {exc}".lstrip("; ")
    effects = {}
    for q, value in u.plugin.values.items():
        if q not in u.plugin.se:
            continue
        parts = COMBINATIONS.get(q, (q,))
        coef = np.array([1.0 if n in parts else 0.0 for n in u.free])
        scale = value if q in LOG_PARAMETERS else 1.0  # an SD's J is by its log
        per_source = scale * (coef @ u.source_effects)
        effects[q] = dict(zip(u.sources, map(float, per_source), strict=True))
    log_mgh = {k: BODY_DIRECTIONS[k][0] * float(inputs_sd[k]) for k in u.sources
               if k in BODY_DIRECTIONS}  # fmt: skip
    return _Widened(u.plugin, effects, log_mgh), error


def _fit_rows(
    fit: WhittleFit | None,
    fixed: Mapping[str, float],
    held_zero: Sequence[str],
    error: str,
    mgh: float,
    signal: str,
    base: Mapping[str, Any],
    widened: _Widened | None = None,
) -> list[dict[str, Any]]:
    """Return the tidy rows of one fit: every parameter and combination.

    Parameters
    ----------
    fit : WhittleFit or None
        The fit, or None where it failed (``error`` says why).
    fixed : mapping of str to float
        The parameters it held, with their values.
    held_zero : sequence of str
        Those among them held at zero because the fit drove them there.
    error : str
        The failure's or the last refit's message ("" if none).
    mgh : float
        The body's m g h (N m/rad), the normalisation.
    signal : {"torque", "lean"}
        The plate's reading (the sensor noise's unit).
    base : mapping
        The columns every row carries (the unit, signal, reading, fit and trial).
    widened : _Widened, optional
        The fit's intervals widened by its inputs (:func:`_widen`); None: its own.

    Returns
    -------
    list of dict
        The rows of :func:`~.realdata_ml.fit_hbedb_ml`'s table.

    Examples
    --------
    >>> rows = _fit_rows(None, {"tau": 0.08}, [], "singular information", 500.0, "lean", {})
    >>> [(r["quantity"], r["status"]) for r in rows][4:7]
    [('kd', 'singular information'), ('tau', 'held'), ('inv_omega_n', 'singular information')]
    """
    rows = []
    reading = widened.bound if widened is not None else (fit.bound if fit else None)
    for q in [*PARAMETERS, "k+kp", "b+kd"]:
        unit = UNITS.get(q, "N m" if signal == "torque" else "rad")
        row = {
            **base,
            "quantity": q,
            "unit": unit,
            "estimate": np.nan,
            "se": np.nan,
            "se_data": np.nan,
            "ci_low": np.nan,
            "ci_high": np.nan,
            "relative_se": np.nan,
            "identifiable": False,
            "converged": bool(fit.converged) if fit else False,
            "at_bound": False,
            "log_likelihood": fit.log_likelihood if fit else np.nan,
            "held_at_zero": ";".join(held_zero),
            "error": error,
        }
        if q in fixed:
            row["status"] = "held at zero (fit)" if q in held_zero else "held"
            row["estimate"] = float(fixed[q])
        elif fit is None or reading is None:  # a singular information: no estimate
            row["status"] = "singular information" if "singular" in error else "fit failed"
        else:
            if q not in reading.se:
                continue  # a combination of held parameters only
            ok = bool(reading.identifiable[q])
            at_bound = q in fit.at_bound
            se = reading.se[q]
            row.update(se=se, se_data=fit.bound.se[q], relative_se=reading.relative_se[q],
                       identifiable=ok, at_bound=at_bound)  # fmt: skip
            if at_bound and ok:  # at a constraint: its SE is no interval
                row.update(status="at bound", estimate=fit.estimates[q], se=np.nan)
            elif ok:
                low, high = _wald95(reading)[q]
                row.update(status="identified", estimate=fit.estimates[q], ci_low=low, ci_high=high)
            else:
                row["status"] = "not identifiable"
        norm = NORMALISED.get(q)
        given = widened.effects.get(q, {}) if widened and np.isfinite(row["se"]) else {}
        for src in SOURCES:  # per 1 SD of each input source (NaN: not given, or no estimate)
            e = given.get(src, np.nan)
            moved = e - widened.bound.values[q] * widened.log_mgh.get(src, 0.0) if given else e
            row[f"input_{src}"] = e
            row[f"normalised_input_{src}"] = moved / mgh if norm else np.nan
        row["normalised_unit"] = norm or ""
        for col in ("estimate", "se", "ci_low", "ci_high"):
            row[f"normalised_{col}"] = row[col] / mgh if norm else np.nan
        if norm and given:  # over m g h, whose own error the body's m and h carry
            effects = [row[f"normalised_input_{src}"] for src in SOURCES]
            var = (row["se_data"] / mgh) ** 2 + sum(e**2 for e in effects if np.isfinite(e))
            n_se = float(np.sqrt(var))
            row["normalised_se"] = n_se
            if np.isfinite(row["ci_low"]):
                est = row["normalised_estimate"]
                row["normalised_ci_low"] = est - Z95 * n_se
                row["normalised_ci_high"] = est + Z95 * n_se
        rows.append(row)
    return rows
