"""Masani et al.: where each simulation claim holds across noise-amplitude mixes."""

import pandas as pd

from quietstance.io import save_figure, setup_logging
from quietstance.studies.masani2014.simulation.noise_map_plots import plot_noise_map

log = setup_logging(snakemake.log[0])
fig = plot_noise_map(
    pd.read_csv(snakemake.input.noise_map),
    pd.read_csv(snakemake.input.marks),
    snakemake.params.claims,
    snakemake.params.bound_m,
)
save_figure(fig, [snakemake.output.png, snakemake.output.pdf], dpi=snakemake.params.dpi)
log.info("wrote %s", snakemake.output.png)
