"""HBEDB by Whittle ML: estimates with 95 % intervals over m g h, beside published values."""

import pandas as pd

from quietstance.io import save_figure, setup_logging
from quietstance.studies.identification.realdata_ml_plots import plot_realdata_ml

log = setup_logging(snakemake.log[0])
p = snakemake.params
fig = plot_realdata_ml(pd.read_csv(snakemake.input.fits, dtype={"subject": str}), p.references)
save_figure(fig, [snakemake.output.png, snakemake.output.pdf], dpi=p.dpi)
log.info("wrote %s", snakemake.output.png)
