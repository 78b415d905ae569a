"""Lee et al. Figs. 4-5: mean and SD of e_A and e_K per estimator and case, and per cell."""

import pandas as pd

from quietstance.io import setup_logging, write_table
from quietstance.studies.lee2021.dip import summary_tables

log = setup_logging(snakemake.log[0])
errors = pd.concat([pd.read_csv(f) for f in snakemake.input.errors], ignore_index=True)
tables = summary_tables(errors)
write_table(tables["summary"], snakemake.output.summary)
write_table(tables["cells"], snakemake.output.cells)
log.info(
    "\n%s", tables["summary"][["case", "estimator", "error", "mean_value_pct", "sd_value_pct"]]
)
