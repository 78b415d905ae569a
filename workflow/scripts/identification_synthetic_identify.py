"""Identification: one chunk of the cohort's subjects (scatter item "i-of-n"), every
design, trial length and sensor-noise cell; the variant cohort's changed subjects at the
default sensor noise and the longest trials; and the default cohort's maximum-likelihood
(Whittle) fits of the same recordings at the default laser noise."""

import time

import numpy as np
import pandas as pd

from quietstance.io import setup_logging, write_table
from quietstance.studies.identification.ml import ML_COLUMNS, fit_ml
from quietstance.studies.identification.synthetic import (
    changed_subjects,
    identify_subject,
    recorded_leans,
    simulate_subject,
)
from quietstance.studies.identification.truth import identifiability
from quietstance.studies.masani2014.settings import LoopSettings

log = setup_logging(snakemake.log[0])
p = snakemake.params
s = p.study
loop = LoopSettings(**p.loop).constants()  # g, b, tau, derivative_n
item, chunks = (int(x) for x in snakemake.wildcards.scatteritem.split("-of-"))
default = pd.read_csv(snakemake.input.default, dtype={"id": str})
variant = pd.read_csv(snakemake.input.variant, dtype={"id": str})
grid = s["model2"]["inv_omega_n_grid"]
common = {
    "n_trials": int(s["n_trials"]),
    "transient": float(s["transient"]),
    "fs": float(s["fs"]),
    "loop": loop,
    "noise_taus": p.noise_taus,
    "white_sd_n3": float(s["white_sd_n3"]),
    "inv_omega_n_grid": np.round(np.linspace(grid["min"], grid["max"], grid["n"]), 6),
    "model1": s["model1"],
    "model2": s["model2"],
    "seed": int(s["seed"]),
    "default_sensors": s["default_sensors"],
    "designs": s["designs"],
    "recording": s["recording"],
}
changed = changed_subjects(default, variant)
mine = [i for i in range(len(default)) if i % chunks == item - 1]
# each changed subject is identified in its default twin's chunk, right after it: the
# twin's recordings share its noise draws (the same id), which the simulator keeps
twin = {str(row["id"]): row for row in changed.to_dict("records")}
ml = p.ml
ml_common = {
    "fits": ml["fits"],
    "fs": float(s["fs"]),
    "loop": loop,
    "noise_taus": p.noise_taus,
    "white_sd_n3": float(s["white_sd_n3"]),
    "laser_sd": float(s["default_sensors"]["laser_d"]),
    "population_inv_omega_n": float(p.population_inv_omega_n),
    "n_starts": int(ml["n_starts"]),
    "max_relative_se": float(ml["max_relative_se"]),
    "bin_width": float(ml["bin_width"]),
    "taper": float(ml["taper"]),
    "seed": int(s["seed"]),
    "recording": s["recording"],
    "input_sd": dict(p.input_sd) if ml["inputs"] == "uncertain" else None,
}
simulation = {
    k: common[k]
    for k in ("n_trials", "transient", "fs", "loop", "noise_taus", "white_sd_n3", "seed")
}
started = time.perf_counter()
tables, ident, ml_tables, ml_seconds, n_variant = [], [], [], 0.0, 0
for done, i in enumerate(mine, start=1):
    subject = default.iloc[i].to_dict()
    recorded = {
        design: simulate_subject(
            subject,
            design,
            duration=max(s["durations"]),
            recording=s["recording"],
            **simulation,
        )
        for design in s["designs"]
    }
    tables.append(
        identify_subject(
            subject,
            durations=s["durations"],
            laser_sds=s["sensors"]["laser_d"],
            cop_sds=s["sensors"]["cop_ap"],
            recorded=recorded,
            **common,
        ).assign(cohort="default")
    )
    ml_started = time.perf_counter()
    for design, trials in recorded.items():
        leans = recorded_leans(
            subject, trials, design=design, laser_sd=ml_common["laser_sd"], seed=int(s["seed"])
        )
        ml_tables.append(fit_ml(subject, design, leans, **ml_common))
    ml_seconds += time.perf_counter() - ml_started
    ident.append(
        identifiability(
            subject,
            loop=loop,
            record_s=[int(s["n_trials"]) * float(d) for d in s["durations"]],
            target=float(s["identifiable_se"]),
        )
    )
    if str(subject["id"]) in twin:
        n_variant += 1
        tables.append(
            identify_subject(
                twin[str(subject["id"])],
                durations=[max(s["durations"])],
                laser_sds=[s["default_sensors"]["laser_d"]],
                cop_sds=[s["default_sensors"]["cop_ap"]],
                **common,
            ).assign(cohort="variant")
        )
    log.info(
        "%d/%d subjects identified (%.0f s, of which ML %.0f s)",
        done,
        len(mine),
        time.perf_counter() - started,
        ml_seconds,
    )
log.info(
    "chunk %d of %d: %d subjects, %d of the variant cohort, in %.1f s",
    item,
    chunks,
    len(mine),
    n_variant,
    time.perf_counter() - started,
)
columns = [
    "cohort",
    "id",
    "group",
    "design",
    "duration_s",
    "laser_sd_m",
    "cop_sd_m",
    "model",
    "estimator",
    "quantity",
    "estimate",
    "se",
    "true",
    "error_pct",
    "reason",  # model 1's: why a cell's fit is no closed-loop inverted pendulum
    "inv_omega_n_chosen",
    "inv_omega_n_true",
]
out = pd.concat(tables, ignore_index=True)[columns] if tables else pd.DataFrame(columns=columns)
log.info("%d model-1 rows are no closed-loop fit (column reason)", (out["reason"] != "").sum())
write_table(out, snakemake.output.estimates)
write_table(
    pd.concat(ident, ignore_index=True) if ident else pd.DataFrame(),
    snakemake.output.identifiability,
)
ml_out = (
    pd.concat(ml_tables, ignore_index=True)[ML_COLUMNS]
    if ml_tables
    else pd.DataFrame(columns=ML_COLUMNS)
)
log.info(
    "ML: %d fits in %.1f s; %d rows note a singular information",
    len(ml_out.groupby(["id", "design", "fit"])),
    ml_seconds,
    (ml_out["note"].fillna("") != "").sum(),
)
write_table(ml_out, snakemake.output.ml)
