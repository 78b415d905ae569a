"""Identification: the coverage of ML's 95 % intervals and its spread over the bound."""

import pandas as pd

from quietstance.io import save_figure, setup_logging
from quietstance.studies.identification.ml_plots import plot_coverage

log = setup_logging(snakemake.log[0])
p = snakemake.params
summary = pd.read_csv(snakemake.input.summary)
fig = plot_coverage(
    summary,
    max_spread_to_crlb=float(p.targets["max_spread_to_crlb"]),
    coverage=[float(c) for c in p.targets["coverage"]],
)
save_figure(fig, [snakemake.output.png, snakemake.output.pdf], dpi=p.dpi)
log.info("wrote %s", snakemake.output.png)
