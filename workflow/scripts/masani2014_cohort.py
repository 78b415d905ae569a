"""Masani et al. Section 2.1.1: draw the synthetic cohort (screened controllers)."""

from quietstance.cohort import draw_cohort
from quietstance.io import setup_logging, write_table
from quietstance.simulate import loop_constants

log = setup_logging(snakemake.log[0])
cohort = draw_cohort(
    snakemake.params.groups,
    snakemake.params.body,
    snakemake.params.screening,
    snakemake.params.seed,
    **loop_constants(snakemake.params.loop),
)
write_table(cohort, snakemake.output.cohort)
log.info(
    "%d subjects; gain draws per subject: mean %.2f, max %d",
    len(cohort),
    cohort["draws"].mean(),
    cohort["draws"].max(),
)
