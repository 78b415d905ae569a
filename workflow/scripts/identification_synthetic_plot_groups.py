"""Identification: the group difference each model and estimator finds, beside the true one."""

import pandas as pd

from quietstance.io import save_figure, setup_logging
from quietstance.studies.identification.plots import plot_groups

log = setup_logging(snakemake.log[0])
p = snakemake.params
fig = plot_groups(pd.read_csv(snakemake.input.groups), p.levels)
save_figure(fig, [snakemake.output.png, snakemake.output.pdf], dpi=p.dpi)
log.info("wrote %s", snakemake.output.png)
