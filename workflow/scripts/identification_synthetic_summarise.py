"""Identification: error summaries, the delay-free model's bias, identifiability, groups."""

import pandas as pd

from quietstance.io import setup_logging, write_table
from quietstance.studies.identification.tables import (
    delay_free_bias,
    error_summary,
    group_comparison,
    group_estimates,
    identifiability_summary,
)

log = setup_logging(snakemake.log[0])
p = snakemake.params
estimates = pd.read_csv(snakemake.input.estimates, dtype={"id": str})
default = estimates[estimates["cohort"] == "default"]
summary = error_summary(default)
write_table(summary, snakemake.output.summary)
write_table(delay_free_bias(summary), snakemake.output.bias)
write_table(
    identifiability_summary(pd.read_csv(snakemake.input.identifiability, dtype={"id": str})),
    snakemake.output.identifiability,
)
# young vs elderly at the default sensor noise and the longest trials, both cohorts
cohorts = {
    name: pd.read_csv(snakemake.input[name], dtype={"id": str}) for name in ("default", "variant")
}
both = group_estimates(estimates, cohorts, p.default_sensors)
groups = group_comparison(both, p.levels, min_group_size=p.min_group_size)
write_table(groups, snakemake.output.groups)
log.info("%d error cells; %d group comparisons", len(summary), len(groups))
