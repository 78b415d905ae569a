"""HBEDB: gather the chunks into the per-trial table, and average each subject's trials."""

from pathlib import Path

import pandas as pd

from quietstance.io import setup_logging, write_table
from quietstance.recordings import Plausibility
from quietstance.recordings.hbedb import hbedb_subjects, open_hbedb
from quietstance.studies.realdata.hbedb import subject_means

log = setup_logging(snakemake.log[0])
p = snakemake.params
chunks = [pd.read_csv(path, dtype={"subject": str}) for path in snakemake.input.chunks]
trials = pd.concat([c for c in chunks if not c.empty], ignore_index=True)
trials = trials.sort_values("trial", kind="stable").reset_index(drop=True)
db = open_hbedb(
    Path(snakemake.input.metadata).parent,  # the folder of BDSinfo.txt
    vision=p.selection["vision"],
    surface=p.selection["surface"],
    group_column=p.selection["group_column"],
    groups=p.selection["groups"],
    plausibility=Plausibility(**p.plausibility),
)
subjects = subject_means(trials, hbedb_subjects(db.trials, db.folder / "BDSinfo.txt"))
write_table(trials, snakemake.output.trials)
write_table(subjects, snakemake.output.subjects)
log.info("%d trials of %d subjects", len(trials), len(subjects))
