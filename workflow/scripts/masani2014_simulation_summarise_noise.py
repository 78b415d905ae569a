"""Masani et al.: the simulation claims over the map of noise mixes, at its marked points,
at the 27 coarse mixes of the sensitivity table, and with and without impossible sway.
All from the stored covariances (no simulation)."""

import numpy as np
import pandas as pd

from quietstance.io import setup_logging, write_table
from quietstance.studies.masani2014.simulation.noise_map import (
    map_marks,
    noise_map,
    sensitivity_tables,
    sway_settings,
)

log = setup_logging(snakemake.log[0])
p = snakemake.params
covariances = pd.read_csv(snakemake.input.covariances)
claims = p.claims  # the claims spec's entries of the noise map
cohort_files = list(snakemake.input.cohort)  # empty when the experiment runs on real data
cohort = pd.read_csv(cohort_files[0]) if cohort_files else None
options = {"alpha": p.alpha, "duration": p.duration, "bound_m": p.bound_m}
axes = {k: np.geomspace(a["min"], a["max"], a["n"]) for k, a in p.noise_map.items()}
table = noise_map(
    covariances, p.sd, axes["rho21"], axes["rho32"], claims, exclude=p.exclude, **options
)
marks = map_marks(covariances, p.sd, cohort, claims, exclude=p.exclude, **options)
sensitivity = sensitivity_tables(covariances, p.sd, p.scales, exclude=p.exclude, **options)
settings = sway_settings(covariances, p.sd, claims, **options)
write_table(table, snakemake.output.noise_map)
write_table(marks, snakemake.output.marks)
write_table(sensitivity, snakemake.output.sensitivity)
write_table(settings, snakemake.output.settings)
log.info(
    "%d cells: every claim holds in %d (%.1f %% of the map); at the configured mix: %s",
    len(table),
    table["holds_all"].sum(),
    100 * table["holds_all"].mean(),
    "all hold" if marks["holds_all"].iloc[0] else "not all hold",
)
for column in [c for c in table.columns if c.startswith("holds_") and c != "holds_all"]:
    log.info("%-40s holds in %5.1f %% of the map", column[6:], 100 * table[column].mean())
