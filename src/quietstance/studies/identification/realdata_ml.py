"""The whole loop by spectral maximum likelihood (Whittle) on the HBEDB's force plate.

Studies layer: imports the tools (:mod:`quietstance.identification.whittle`,
:mod:`quietstance.recordings.hbedb`, :mod:`quietstance.models.body`), the Masani study's
force-plate COM estimate and pandas.

Per subject and condition (vision x surface), one fit pools the condition's trials and,
for the test-retest agreement, one fit per trial. Two readings of one force plate:

- ``torque``: the ankle torque T = M g COP (N m; M the metadata's body mass, the plate's
  Fz / g to 3 %), fitted as the torque channel of :func:`~quietstance.identification.
  whittle.fit_whittle` (spectrum |m g h + I w^2|^2 S_theta, white sensor noise in N m);
- ``lean``: the lean from the configured force-plate COM estimate over h (rad), white
  sensor noise in rad. The low-pass estimate is T / (m g h + I w^2) itself, so both
  readings carry the same information about the loop: they differ in where the model
  puts the white sensor noise (on the COP, where a force plate has it, or on the lean).

The body is the metadata's anthropometry (Weight kg, Height cm). The database's
authors low-passed the sampled signals (``lowpass``, run at the trials' rate: the
spectrum's ``filter_rate`` = fs). Readings of the parameters: ``population`` holds tau
and 1/wn at given (population) values, the gains and the amplitudes of Masani's three
coloured noises and the sensor noise free; ``free`` estimates everything, to show what
the plate cannot tell. A noise the fit drives to zero makes the information singular
(its derivative vanishes): it is held at zero and the fit rerun, and the rows say so.

Given ``input_sd``, the population's 1/wn and the anthropometric body count as known
only to within their SDs: each fit's SEs and intervals include their error, and its rows
give each input's effect (:mod:`.realdata_ml_rows`); tau stays exact.

Stiffnesses (K, Kp, K + Kp) and dampings (B, Kd, B + Kd) are also given over the body's
m g h (dimensionless; seconds for a damping). A quantity whose Cramer-Rao relative SE
exceeds the threshold is "not identifiable": its estimate and interval are left out.
"""

from __future__ import annotations

import logging
import zlib
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import pandas as pd

from ..._checks import array, choice, choices, frame, integer, names, real
from ...identification.whittle import fit_whittle
from ...identification.whittle_bound import SingularInformationError
from ...identification.whittle_spectrum import PARAMETERS
from ...models.body import STANDARD_GRAVITY, Anthropometry, anthropometry
from ...recordings.checks import Plausibility
from ...recordings.hbedb import HBEDBFolder, hbedb_subjects, read_hbedb_trial
from ..masani2014.experiment.analysis import estimate_com
from .realdata_ml_rows import NORMALISED, SOURCES, UNITS, _fit_rows, _widen

__all__ = ["DEFAULT_STARTS", "NORMALISED", "READINGS", "SIGNALS", "UNITS", "fit_hbedb_ml",
           "hbedb_ml_units"]  # fmt: skip

log = logging.getLogger(__name__)

G = STANDARD_GRAVITY

SIGNALS = ("torque", "lean")
"""The force plate's two readings: the torque m g COP, the lean from the COM estimate."""

READINGS = ("population", "free")
"""Which parameters are estimated: tau and 1/wn held at population values, or none held."""

DEFAULT_STARTS = {"population": 4, "free": 2, "trial": 1}
"""Starts of the pooled fits per reading, and of each trial's fit (from the pooled one)."""


def hbedb_ml_units(db: HBEDBFolder, subjects: Sequence[str] = ()) -> pd.DataFrame:
    """Return the fitted units: one row per subject and condition, in a fixed order.

    Parameters
    ----------
    db : HBEDBFolder
        The folder and its selected trials
        (:func:`quietstance.recordings.hbedb.open_hbedb`).
    subjects : sequence of str, default ()
        The subjects kept (their ``Subject`` ids as text); every one if empty.

    Returns
    -------
    DataFrame
        ``subject`` (text), ``group``, ``vision``, ``surface``, ``trials`` (the trial ids,
        a tuple) and ``paths`` (their files, a tuple), sorted by subject number, then
        vision (Open first) and surface (Firm first).

    Raises
    ------
    TypeError, ValueError
        If ``db`` is not an :class:`~quietstance.recordings.hbedb.HBEDBFolder`, or a
        subject of ``subjects`` has no selected trial (a typo?).

    Examples
    --------
    >>> import quietstance, pathlib
    >>> from quietstance.recordings.hbedb import open_hbedb
    >>> sample = pathlib.Path(quietstance.__file__).parents[2] / "data/hbedb_sample"
    >>> units = hbedb_ml_units(open_hbedb(sample, vision=["Open", "Closed"]))
    >>> len(units), units.iloc[1][["subject", "vision", "surface"]].tolist()
    (10, ['1', 'Closed', 'Firm'])
    """
    if not isinstance(db, HBEDBFolder):
        raise TypeError(f"db must be an HBEDBFolder (open_hbedb); got {type(db).__name__}")
    t = db.trials.assign(subject=db.trials["Subject"].astype(str))
    keep = names("subjects", list(subjects))
    missing = sorted(set(keep) - set(t["subject"]))
    if missing:
        raise ValueError(
            f"subjects {missing} have no selected trial; the selection's subjects are "
            f"{sorted(set(t['subject']), key=lambda x: (len(x), x))}"
        )
    if keep:
        t = t[t["subject"].isin(keep)]
    order = {"Open": 0, "Closed": 1, "Firm": 0, "Foam": 1}
    rows = []
    for (sid, vision, surface), g in t.groupby(["subject", "Vision", "Surface"], sort=False):
        g = g.sort_values("Trial")
        rows.append(
            {
                "subject": sid,
                "group": str(g["group"].iloc[0]),
                "vision": vision,
                "surface": surface,
                "trials": tuple(g["Trial"]),
                "paths": tuple(map(str, g["path"])),
            }
        )
    units = pd.DataFrame(rows)
    key = (
        units["subject"].map(lambda s: (0, int(s), s) if s.isdigit() else (1, 0, s)),
        units["vision"].map(order),
        units["surface"].map(order),
    )
    units = units.assign(_s=key[0], _v=key[1], _f=key[2]).sort_values(["_s", "_v", "_f"])
    return units.drop(columns=["_s", "_v", "_f"]).reset_index(drop=True)


def _signals(
    path: str,
    body: Anthropometry,
    mass: float,
    com_estimator: str,
    discard_s: float,
    min_duration: float,
    plausibility,
) -> tuple[dict, float]:
    """One trial's torque (N m) and lean (rad), the ends cut, and its rate."""
    trial = read_hbedb_trial(path, mass=mass, min_duration=min_duration, plausibility=plausibility)
    fs = float(trial.attrs["fs"])
    cut = int(round(discard_s * fs))
    keep = slice(cut, len(trial) - cut)
    lean = estimate_com(trial, body, fs, com_estimator) / body.h
    torque = trial["cop_ap"].to_numpy(float) * mass * G
    return {"torque": torque[keep], "lean": lean[keep]}, fs


def _robust_fit(data, fs, body, signal, fixed, common, start, n_starts, seed):
    """fit_whittle, holding at zero any noise it drives to zero; (fit, fixed, error)."""
    fixed = dict(fixed)
    extra = {"channel": "torque"} if signal == "torque" else {}
    error = ""
    for _ in range(len(PARAMETERS)):  # each refit holds one more SD: bounded
        try:
            fit = fit_whittle(
                data,
                fs,
                body,
                fixed=fixed,
                n_starts=n_starts,
                seed=seed,
                start={k: v for k, v in (start or {}).items() if k not in fixed},
                **common,
                **extra,
            )
            return fit, fixed, ""
        except SingularInformationError as exc:  # the data's verdict, not a bad argument
            names = list(exc.flat)
            if not names or any(not n.startswith("sd_") or n in fixed for n in names):
                return None, fixed, str(exc)
            for n in names:
                fixed[n] = 0.0
            error = str(exc)
            log.info("%s: %s driven to zero: held at zero and refitted", signal, names)
    return None, fixed, error


def fit_hbedb_ml(
    db: HBEDBFolder,
    units: pd.DataFrame,
    *,
    signals: Sequence[str],
    readings: Sequence[str],
    trial_readings: Sequence[str],
    tau: float,
    inv_omega_n: float,
    noise_taus: Sequence[float],
    lowpass: Mapping[str, Any] | None,
    com_estimator: str,
    discard_s: float,
    min_duration: float,
    starts: Mapping[str, int] | None = None,
    max_relative_se: float = 0.3,
    seed: int = 0,
    plausibility: Plausibility | None = None,
    input_sd: Mapping[str, float] | None = None,
) -> pd.DataFrame:
    """Fit the loop by Whittle ML to each unit's pooled trials and to each of its trials.

    Parameters
    ----------
    db : HBEDBFolder
        The folder (its metadata gives each subject's body).
    units : DataFrame
        Rows of :func:`hbedb_ml_units` to fit.
    signals : sequence of {"torque", "lean"}
        The readings of the force plate fitted (the module doc).
    readings : sequence of {"population", "free"}
        The parameter sets fitted to the pooled trials.
    trial_readings : sequence of {"population", "free"}
        Those also fitted to each trial (for test-retest); a subset of ``readings``.
    tau, inv_omega_n : float
        The population's delay and NMS time constant (s), held by ``population``.
    noise_taus : sequence of 3 float
        Masani's n1, n2, n3 time constants (s).
    lowpass : mapping or None
        The database authors' filter (:func:`~quietstance.identification.whittle_spectrum.
        sway_spectrum`), run on the sampled data.
    com_estimator : {"lowpass", "integration"}
        The force-plate COM estimate of the lean.
    discard_s : float
        Seconds cut at each end of a trial (s).
    min_duration : float
        The shortest acceptable trial (s).
    starts : mapping of str to int, optional
        Starts of each fit (:func:`~quietstance.identification.whittle.fit_whittle`'s
        ``n_starts``): per reading of the pooled fits (``population``, ``free``) and
        ``trial`` for each trial's, whose first start is its unit's pooled estimate;
        :data:`DEFAULT_STARTS` fills what is not given.
    max_relative_se : float, default 0.3
        Relative SE above which a quantity is not identifiable.
    seed : int, default 0
        Root seed of the random starts (each fit's from its unit, signal and reading).
    plausibility : Plausibility, optional
        The recordings' bounds.
    input_sd : mapping of str to float, optional
        How well the inputs are known (:data:`~.realdata_ml_rows.SOURCES`): the
        population's 1/wn (s; the ``population`` fits, which hold it) and the body's m, h
        and shape (relative SDs; every fit). The SEs and intervals then include their
        error (:mod:`.realdata_ml_rows`); None takes them as exact.

    Returns
    -------
    DataFrame
        One row per (unit, signal, reading, fit, quantity): ``subject``, ``group``,
        ``vision``, ``surface``, ``signal``, ``reading``, ``fit`` ("pooled" or "trial"),
        ``trial`` (its id, or "pooled"), ``n_trials``, ``duration_s`` (each trial's, after
        the cut), ``mgh`` (N m/rad), ``quantity``, ``unit``, ``estimate``, ``se``,
        ``se_data`` (the data's part of ``se``), ``ci_low``, ``ci_high`` (95 %),
        ``relative_se``, ``input_<source>`` (the change per 1 SD of each input source,
        NaN where not given), ``identifiable``, ``status``
        ("identified", "not identifiable", "at bound", "held", "held at zero (fit)",
        "singular information": the free parameters cannot be told apart, none has an
        estimate; "fit failed"), ``converged``, ``at_bound``, ``log_likelihood``,
        ``held_at_zero``, ``error``, and ``normalised_estimate``, ``normalised_se``,
        ``normalised_ci_low``, ``normalised_ci_high`` (over m g h; NaN for quantities
        not in :data:`NORMALISED`; their SE with m g h's own error) with
        ``normalised_unit`` and ``normalised_input_<source>``.

    Raises
    ------
    TypeError, ValueError
        Naming the argument: an unknown signal or reading, ``trial_readings`` not in
        ``readings``, a bad number; a trial the reader refuses (RecordingError).

    Examples
    --------
    >>> import quietstance, pathlib
    >>> from quietstance.recordings.hbedb import open_hbedb
    >>> db = open_hbedb(pathlib.Path(quietstance.__file__).parents[2] / "data/hbedb_sample")
    >>> t = fit_hbedb_ml(db, hbedb_ml_units(db).iloc[:1], signals=["lean"],
    ...                  readings=["population"], trial_readings=[], tau=0.08,
    ...                  inv_omega_n=0.1, noise_taus=[100.0, 100.0, 0.25],
    ...                  lowpass={"cutoff_hz": 10.0}, com_estimator="lowpass",
    ...                  discard_s=0.5, min_duration=10.0, starts={"population": 1})
    >>> t[t["quantity"] == "tau"]["status"].item(), set(t["fit"])
    ('held', {'pooled'})
    """
    if not isinstance(db, HBEDBFolder):
        raise TypeError(f"db must be an HBEDBFolder (open_hbedb); got {type(db).__name__}")
    units = frame("units", units, ["subject", "group", "vision", "surface", "trials", "paths"])
    signals = choices("signals", signals, SIGNALS)
    readings = choices("readings", readings, READINGS)
    trial_readings = tuple(trial_readings)
    if trial_readings:
        trial_readings = choices("trial_readings", trial_readings, readings)
    com_estimator = choice("com_estimator", com_estimator, ("lowpass", "integration"))
    held = {
        "tau": real("tau", tau, minimum=0, strict=True),
        "inv_omega_n": real("inv_omega_n", inv_omega_n, minimum=0, strict=True),
    }
    discard_s = real("discard_s", discard_s, minimum=0)
    real("max_relative_se", max_relative_se, minimum=0, strict=True)
    taus = array("noise_taus", noise_taus, ndim=1, minimum=0)
    if taus.size != 3:
        raise ValueError(f"noise_taus must hold 3 time constants (n1, n2, n3); got {taus.size}")
    unknown = sorted(set(starts or {}) - set(DEFAULT_STARTS))
    if unknown:
        raise ValueError(f"starts has unknown key(s) {unknown}; expected {list(DEFAULT_STARTS)}")
    n_starts = {
        k: integer(f"starts['{k}']", v, minimum=1)
        for k, v in {**DEFAULT_STARTS, **(starts or {})}.items()
    }
    seed = integer("seed", seed, minimum=0)
    if input_sd is not None and not isinstance(input_sd, Mapping):
        raise TypeError(f"input_sd must be a mapping of input to SD or None; got {input_sd!r}")
    input_sd = {str(k): real(f"input_sd['{k}']", v, minimum=0) for k, v in (input_sd or {}).items()}
    if set(input_sd) - set(SOURCES):
        raise ValueError(f"input_sd has unknown key(s) {sorted(set(input_sd) - set(SOURCES))}; "
                         f"expected some of {list(SOURCES)}")  # fmt: skip
    for k, v in input_sd.items():  # unit slips: a percentage, milliseconds
        if k != "inv_omega_n" and v >= 0.5:
            raise ValueError(f"input_sd['{k}'] is a relative SD (0.02 for 2 %); got {v}")
        if k == "inv_omega_n" and v >= held["inv_omega_n"]:
            raise ValueError(f"input_sd['inv_omega_n'] must be below inv_omega_n "
                             f"({held['inv_omega_n']} s), an SD in s; got {v}")  # fmt: skip
    subjects = hbedb_subjects(db.trials, db.folder / "BDSinfo.txt").set_index("id")
    rows: list[dict] = []
    for unit in units.itertuples(index=False):
        subject = subjects.loc[str(unit.subject)]
        mass = float(subject["mass"])
        body = anthropometry(mass, float(subject["height"]))
        mgh = body.m * G * body.h
        bdict = {"m": body.m, "h": body.h, "inertia": body.inertia}
        data, rates = {s: [] for s in SIGNALS}, set()
        for path in unit.paths:
            sig, fs = _signals(
                path, body, mass, com_estimator, discard_s, min_duration, plausibility
            )
            rates.add(fs)
            for s in SIGNALS:
                data[s].append(sig[s])
        if len(rates) != 1:
            raise ValueError(f"subject {unit.subject}: trials at different rates {sorted(rates)}")
        fs = rates.pop()
        common = {
            "noise_taus": taus.tolist(),
            "lowpass": lowpass,
            "filter_rate": fs,
            "max_relative_se": max_relative_se,
        }
        label = f"{unit.subject}/{unit.vision}/{unit.surface}"
        for signal in signals:
            for reading in readings:
                fixed = dict(held) if reading == "population" else {}
                given = {k: v for k, v in input_sd.items()
                         if v > 0 and (k not in held or k in fixed)}  # fmt: skip
                widening = dict(fs=fs, body=bdict, inputs_sd=given, signal=signal,
                                com_estimator=com_estimator, common=common)  # fmt: skip
                base = {
                    "subject": str(unit.subject),
                    "group": unit.group,
                    "vision": unit.vision,
                    "surface": unit.surface,
                    "signal": signal,
                    "reading": reading,
                    "mgh": mgh,
                }
                s = _seed(seed, label, signal, reading, "pooled")
                fit, fx, err = _robust_fit(
                    data[signal], fs, bdict, signal, fixed, common, None, n_starts[reading], s
                )
                zero = [n for n in fx if n not in fixed]
                durations = sorted({len(x) / fs for x in data[signal]})
                wide, err = _widen(fit, data[signal], err, **widening)
                rows += _fit_rows(
                    fit,
                    fx,
                    zero,
                    err,
                    mgh,
                    signal,
                    {
                        **base,
                        "fit": "pooled",
                        "trial": "pooled",
                        "n_trials": len(unit.paths),
                        "duration_s": durations[0],
                    },
                    wide,
                )
                log.info(
                    "%s %s %s pooled: %s",
                    label,
                    signal,
                    reading,
                    "converged" if fit and fit.converged else err or "not converged",
                )
                if reading not in trial_readings:
                    continue
                start = {k: v for k, v in fit.estimates.items() if k in PARAMETERS} if fit else None
                for trial, x in zip(unit.trials, data[signal], strict=True):
                    s = _seed(seed, label, signal, reading, trial)
                    tf, tfx, terr = _robust_fit(
                        [x],
                        fs,
                        bdict,
                        signal,
                        fx,
                        common,
                        start,
                        n_starts["trial"] if fit else n_starts[reading],
                        s,
                    )
                    tzero = [n for n in tfx if n not in fixed]
                    twide, terr = _widen(tf, [x], terr, **widening)
                    rows += _fit_rows(
                        tf,
                        tfx,
                        tzero,
                        terr,
                        mgh,
                        signal,
                        {
                            **base,
                            "fit": "trial",
                            "trial": trial,
                            "n_trials": 1,
                            "duration_s": len(x) / fs,
                        },
                        twide,
                    )
    return pd.DataFrame(rows)


def _seed(root: int, *parts: str) -> int:
    """Return a fit's seed from the root and its identity (not the order fits run in)."""
    key = [zlib.crc32("/".join(parts).encode())]
    return int(np.random.SeedSequence([root, *key]).generate_state(1)[0])
