"""Lee et al. Fig. 1: mean and SD of the estimate error per estimator, sigma_r and a."""

import pandas as pd

from quietstance.io import setup_logging, write_table
from quietstance.studies.lee2021.scalar import fig1_tables

log = setup_logging(snakemake.log[0])
estimates = pd.read_csv(snakemake.input.estimates, dtype={"m": "Int64"})
summary = fig1_tables(estimates, g=snakemake.params.g, h=snakemake.params.h)
write_table(summary, snakemake.output.summary)
log.info("wrote %d rows to %s", len(summary), snakemake.output.summary)
