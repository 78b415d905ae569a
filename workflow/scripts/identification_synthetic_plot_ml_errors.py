"""Identification: ML's median error per quantity beside OLS and IV, per design and fit."""

import pandas as pd

from quietstance.io import save_figure, setup_logging
from quietstance.studies.identification.ml_plots import plot_ml_errors

log = setup_logging(snakemake.log[0])
summary = pd.read_csv(snakemake.input.summary)
fig = plot_ml_errors(summary)
save_figure(fig, [snakemake.output.png, snakemake.output.pdf], dpi=snakemake.params.dpi)
log.info("wrote %s", snakemake.output.png)
