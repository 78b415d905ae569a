"""Identification: error summaries, the delay-free model's bias, identifiability, groups."""

import pandas as pd

from quietstance.io import setup_logging, write_table
from quietstance.studies.identification.tables import (
    delay_free_bias,
    error_summary,
    group_comparison,
    identifiability_summary,
    per_mgh,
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
# the group comparison at the default sensor noise and the longest trials; the variant
# cohort is the default one with its changed subjects replaced
cell = (
    (estimates["laser_sd_m"] == p.default_sensors["laser_d"])
    & (estimates["cop_sd_m"] == p.default_sensors["cop_ap"])
    & (estimates["duration_s"] == estimates["duration_s"].max())
)
here = estimates[cell]
base = here[here["cohort"] == "default"]
changed = here[here["cohort"] == "variant"]
variant = pd.concat(
    [base[~base["id"].isin(changed["id"])].assign(cohort="variant"), changed], ignore_index=True
)
# and the sums over each subject's m g h: the body-size-free comparison
cohorts = {
    name: pd.read_csv(snakemake.input[name], dtype={"id": str}) for name in ("default", "variant")
}
both = pd.concat(
    [base, variant]
    + [
        per_mgh(t[t["cohort"] == name], cohorts[name])
        for name, t in (("default", base), ("variant", variant))
    ],
    ignore_index=True,
)
groups = group_comparison(both, p.levels, min_group_size=p.min_group_size)
write_table(groups, snakemake.output.groups)
log.info("%d error cells; %d group comparisons", len(summary), len(groups))
