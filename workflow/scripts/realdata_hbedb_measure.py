"""HBEDB: the COP and Masani measures of one chunk of the trials (scatter item "i-of-n")."""

import time
from pathlib import Path

from quietstance.io import setup_logging, write_table
from quietstance.posturography import Differentiator
from quietstance.recordings import Plausibility
from quietstance.recordings.hbedb import open_hbedb
from quietstance.studies.realdata.hbedb import measure_trials

log = setup_logging(snakemake.log[0])
p = snakemake.params
item, chunks = (int(x) for x in snakemake.wildcards.scatteritem.split("-of-"))
db = open_hbedb(
    Path(snakemake.input.metadata).parent,  # the folder of BDSinfo.txt
    vision=p.selection["vision"],
    surface=p.selection["surface"],
    group_column=p.selection["group_column"],
    groups=p.selection["groups"],
    plausibility=Plausibility(**p.plausibility),
)
log.info(db.summary())
rows = [i for i in range(len(db.trials)) if i % chunks == item - 1]
started = time.perf_counter()
table = measure_trials(
    db,
    rows,
    differentiator=Differentiator(**p.differentiator),
    discard=float(p.analysis["discard_s"]),
    min_duration=float(p.analysis["min_duration_s"]),
    com_estimator=p.selection["com_estimator"],
    plausibility=Plausibility(**p.plausibility),
)
write_table(table, snakemake.output.trials)
log.info(
    "chunk %d of %d: %d trials in %.1f s", item, chunks, len(table), time.perf_counter() - started
)
