"""Lee et al. Figs. 4-5: mean and SD of e_A and e_K per method and case, and per cell."""

import pandas as pd

from quietstance.io import setup_logging, write_table
from quietstance.montecarlo import summarise

log = setup_logging(snakemake.log[0])
errors = pd.concat([pd.read_csv(f) for f in snakemake.input.errors], ignore_index=True)
long = errors.melt(
    id_vars=["case", "sigma_e", "sigma_v", "sigma_eta", "iteration", "method", "order"],
    value_vars=["e_A", "e_K"],
    var_name="error",
    value_name="value",
)
long["value_pct"] = 100 * long["value"]
# over all cells and iterations (so "n_iterations" counts estimates: cells x iterations)
summary = summarise(long, ["case", "method", "error"], "value_pct").rename(
    columns={"n_iterations": "n_estimates"}
)
cells = summarise(long, ["case", "method", "error", "sigma_eta", "sigma_e", "sigma_v"], "value_pct")
write_table(summary, snakemake.output.summary)
write_table(cells, snakemake.output.cells)
log.info("\n%s", summary[["case", "method", "error", "mean_value_pct", "sd_value_pct"]])
