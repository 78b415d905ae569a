"""Identification: the ML fit's targets judged on its summary, pass or fail."""

import pandas as pd

from quietstance.io import setup_logging, write_table
from quietstance.studies.identification.ml_tables import ml_targets

log = setup_logging(snakemake.log[0])
t = snakemake.params.targets
targets = ml_targets(
    pd.read_csv(snakemake.input.summary),
    max_k_plus_kp_error_pct=float(t["max_k_plus_kp_error_pct"]),
    max_spread_to_crlb=float(t["max_spread_to_crlb"]),
    coverage=[float(c) for c in t["coverage"]],
)
write_table(targets, snakemake.output.targets)
log.info("targets: %d of %d passed", int(targets["passed"].sum()), len(targets))
