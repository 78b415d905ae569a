"""Identification: gather the chunks, in subject order."""

import pandas as pd

from quietstance.io import setup_logging, write_table

log = setup_logging(snakemake.log[0])
keys = [
    "cohort",
    "id",
    "design",
    "duration_s",
    "laser_sd_m",
    "cop_sd_m",
    "model",
    "estimator",
    "quantity",
]
estimates = pd.concat(
    [pd.read_csv(f, dtype={"id": str}) for f in snakemake.input.estimates], ignore_index=True
).sort_values(keys, kind="stable")
ident = pd.concat(
    [
        pd.read_csv(f, dtype={"id": str})
        for f in snakemake.input.identifiability
        if pd.read_csv(f).shape[1]
    ],
    ignore_index=True,
).sort_values(["id", "record_s", "quantity"], kind="stable")
# the ML rows in subject order, each subject's designs, fits and quantities as fitted
ml = pd.concat(
    [pd.read_csv(f, dtype={"id": str}) for f in snakemake.input.ml], ignore_index=True
).sort_values("id", kind="stable")
write_table(estimates.reset_index(drop=True), snakemake.output.estimates)
write_table(ml.reset_index(drop=True), snakemake.output.ml)
write_table(ident.reset_index(drop=True), snakemake.output.identifiability)
log.info(
    "%d estimates of %d subjects; %d ML rows", len(estimates), estimates["id"].nunique(), len(ml)
)
