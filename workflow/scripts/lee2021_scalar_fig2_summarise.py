"""Lee et al. Fig. 2: mean, SD and variance of |a_CR(m) - a| per panel, m, n_T and a."""

import pandas as pd

from quietstance.io import setup_logging, write_table
from quietstance.montecarlo import summarise

log = setup_logging(snakemake.log[0])
estimates = pd.read_csv(snakemake.input.estimates)
summary = summarise(estimates, ["panel", "m", "n_trials", "sigma_w", "sigma_v", "a"], "abs_error")
write_table(summary, snakemake.output.summary)
log.info("wrote %d rows to %s", len(summary), snakemake.output.summary)
