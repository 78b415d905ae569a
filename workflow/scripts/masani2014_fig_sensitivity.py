"""Masani et al.: the conclusions across noise-amplitude mixes."""

import pandas as pd

from quietstance.figures import masani2014_sensitivity
from quietstance.io import save_figure, setup_logging

log = setup_logging(snakemake.log[0])
fig = masani2014_sensitivity(pd.read_csv(snakemake.input.sensitivity))
save_figure(fig, [snakemake.output.png, snakemake.output.pdf], dpi=snakemake.params.dpi)
log.info("wrote %s", snakemake.output.png)
