"""HBEDB by Whittle ML: gather the chunks; ICCs, eyes closed vs open, what is identified."""

import pandas as pd

from quietstance.io import atomic_path, setup_logging, write_table
from quietstance.studies.identification.realdata_ml_tables import (
    identifiability_note,
    identifiability_summary,
    retest_agreement,
    vision_differences,
    vision_paired_tests,
)

log = setup_logging(snakemake.log[0])
p = snakemake.params
keys = ["subject", "vision", "surface", "signal", "reading", "fit", "trial"]
fits = pd.concat(
    [
        pd.read_csv(f, dtype={"subject": str, "held_at_zero": str, "error": str})
        for f in snakemake.input.fits
    ],
    ignore_index=True,
)
fits = fits.sort_values(keys, kind="stable").reset_index(drop=True)
icc = retest_agreement(fits, kind=p.icc["icc_kind"], alpha=float(p.icc["alpha"]))
differences = vision_differences(fits)
tests = vision_paired_tests(differences)
summary = identifiability_summary(fits)
write_table(fits, snakemake.output.fits)
write_table(icc, snakemake.output.icc)
write_table(differences, snakemake.output.vision)
write_table(tests, snakemake.output.vision_tests)
write_table(summary, snakemake.output.identifiability)
note = identifiability_note(summary, max_relative_se=p.max_relative_se)
with atomic_path(snakemake.output.note) as tmp:
    tmp.write_text(note)
log.info(
    "%d fits of %d subjects; %d ICCs computed",
    fits.groupby(keys).ngroups,
    fits["subject"].nunique(),
    int((icc["status"] == "computed").sum()),
)
