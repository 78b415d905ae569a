"""Masani et al. Fig. 2 (group comparison and correlations) or Fig. 3 (Eqs. 1-2)."""

import pandas as pd

from quietstance.figures import masani2014_fig2, masani2014_fig3
from quietstance.io import save_figure, setup_logging

log = setup_logging(snakemake.log[0])
subjects = pd.read_csv(snakemake.input.subjects, dtype={"id": str})
if snakemake.wildcards.fig == "fig2":
    fig = masani2014_fig2(
        subjects,
        pd.read_csv(snakemake.input.ttests),
        pd.read_csv(snakemake.input.correlations),
        snakemake.params.groups,
    )
else:
    fig = masani2014_fig3(
        subjects, pd.read_csv(snakemake.input.regressions), snakemake.params.groups
    )
save_figure(fig, [snakemake.output.png, snakemake.output.pdf], dpi=snakemake.params.dpi)
log.info("wrote %s", snakemake.output.png)
