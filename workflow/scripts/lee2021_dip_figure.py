"""Lee et al. Fig. 4 (Case 1) or Fig. 5 (Case 2): heatmaps of mean e_A and e_K."""

import pandas as pd

from quietstance.figures import lee2021_dip_heatmaps
from quietstance.io import save_figure, setup_logging

log = setup_logging(snakemake.log[0])
cells = pd.read_csv(snakemake.input.cells)
fig = lee2021_dip_heatmaps(cells[cells["case"] == snakemake.params.case], snakemake.params.case)
save_figure(fig, [snakemake.output.png, snakemake.output.pdf], dpi=snakemake.params.dpi)
log.info("wrote %s", snakemake.output.png)
