"""Masani et al. Figs. 2-3: t-tests, pooled correlations, Eq. (1)-(2) regressions."""

import pandas as pd

from quietstance.io import setup_logging, write_table
from quietstance.recordings import FIG2A_MEASURES, FIG2B_PAIRS, FIG3_PAIRS
from quietstance.stats import correlations, group_tests, regressions

log = setup_logging(snakemake.log[0])
subjects = pd.read_csv(snakemake.input.subjects, dtype={"id": str})
levels = tuple(snakemake.params.groups)
write_table(group_tests(subjects, FIG2A_MEASURES, "group", levels), snakemake.output.ttests)
write_table(correlations(subjects, FIG2B_PAIRS), snakemake.output.correlations)
write_table(regressions(subjects, FIG3_PAIRS), snakemake.output.regressions)
log.info("statistics of %d subjects (%s vs %s)", len(subjects), *levels)
