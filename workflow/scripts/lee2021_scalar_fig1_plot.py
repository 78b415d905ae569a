"""Lee et al. Fig. 1 from its summary table."""

import pandas as pd

from quietstance.figures import lee2021_fig1
from quietstance.io import save_figure, setup_logging

log = setup_logging(snakemake.log[0])
summary = pd.read_csv(snakemake.input.summary, dtype={"m": "Int64"})
fig = lee2021_fig1(summary, clip_quantile=snakemake.params.clip_quantile)
save_figure(fig, [snakemake.output.png, snakemake.output.pdf], dpi=snakemake.params.dpi)
log.info("wrote %s and %s", snakemake.output.png, snakemake.output.pdf)
