"""Identification: the ML fits over the cohort beside OLS, IV and the Cramer-Rao bound."""

import pandas as pd

from quietstance.io import setup_logging, write_table
from quietstance.studies.identification.ml_tables import ml_summary

log = setup_logging(snakemake.log[0])
p = snakemake.params
ml = pd.read_csv(snakemake.input.ml, dtype={"id": str})
estimates = pd.read_csv(snakemake.input.estimates, dtype={"id": str})
summary = ml_summary(
    ml, estimates, default_sensors=p.default_sensors, max_relative_se=p.max_relative_se
)
write_table(summary, snakemake.output.summary)
log.info(
    "%d ML cells, %d identifiable",
    len(summary),
    int(summary["identifiable"].sum()) if len(summary) else 0,
)
