"""Lee et al. Fig. 2 from its summary table."""

import pandas as pd

from quietstance.figures import lee2021_fig2
from quietstance.io import save_figure, setup_logging

log = setup_logging(snakemake.log[0])
summary = pd.read_csv(snakemake.input.summary)
fig = lee2021_fig2(summary)
save_figure(fig, [snakemake.output.png, snakemake.output.pdf], dpi=snakemake.params.dpi)
log.info("wrote %s and %s", snakemake.output.png, snakemake.output.pdf)
