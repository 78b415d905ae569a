"""Identification: the synthetic cohort (as the Masani experiment's) and its variant."""

import copy

from quietstance.io import setup_logging, write_table
from quietstance.studies.masani2014.experiment.cohort import draw_cohort
from quietstance.studies.masani2014.settings import LoopSettings

log = setup_logging(snakemake.log[0])
p = snakemake.params
constants = LoopSettings(**p.loop).constants()
bounds = {k: tuple(v) for k, v in p.bounds.items()}
default = draw_cohort(p.groups, p.body, p.screening, p.seed, bounds=bounds, **constants)
groups = copy.deepcopy(p.groups)
for group, gains in p.variant.items():
    groups[group]["gains"].update(gains)
try:
    variant = draw_cohort(groups, p.body, p.screening, p.seed, bounds=bounds, **constants)
except ValueError as exc:
    raise ValueError(
        f"the cohort variant of config key 'identification.variant' ({p.variant}) cannot be "
        f"drawn: {exc}"
    ) from None
write_table(default, snakemake.output.default)
write_table(variant, snakemake.output.variant)
for group, gains in p.variant.items():
    for gain in gains:
        before = (
            default.loc[default["group"] == group, gain].mean()
            if gain in default
            else constants[gain]  # b: everyone's passive damping
        )
        log.info(
            "variant %s %s: mean %.1f (default cohort %.1f)",
            group,
            gain,
            variant.loc[variant["group"] == group, gain].mean(),
            before,
        )
