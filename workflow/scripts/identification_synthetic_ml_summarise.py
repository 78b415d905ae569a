"""Identification: the ML fits over the cohort beside OLS and IV and the bound, and the
issue's targets judged on them."""

import pandas as pd

from quietstance.io import setup_logging, write_table
from quietstance.studies.identification.ml_tables import ml_summary, ml_targets

log = setup_logging(snakemake.log[0])
p = snakemake.params
ml = pd.read_csv(snakemake.input.ml, dtype={"id": str})
estimates = pd.read_csv(snakemake.input.estimates, dtype={"id": str})
summary = ml_summary(
    ml, estimates, default_sensors=p.default_sensors, max_relative_se=p.max_relative_se
)
t = p.targets
targets = ml_targets(
    summary,
    max_k_plus_kp_error_pct=float(t["max_k_plus_kp_error_pct"]),
    max_spread_to_crlb=float(t["max_spread_to_crlb"]),
    coverage=[float(c) for c in t["coverage"]],
)
write_table(summary, snakemake.output.summary)
write_table(targets, snakemake.output.targets)
log.info(
    "%d ML cells, %d identifiable; targets: %d of %d passed",
    len(summary),
    int(summary["identifiable"].sum()) if len(summary) else 0,
    int(targets["passed"].sum()),
    len(targets),
)
