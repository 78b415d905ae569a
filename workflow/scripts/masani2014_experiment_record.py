"""Masani et al. Section 2.1.2: simulate and measure every trial of the cohort."""

import shutil
import time
from pathlib import Path

import pandas as pd

from quietstance.io import setup_logging
from quietstance.recordings import write_subjects, write_trials
from quietstance.studies.masani2014.experiment.cohort import record_subject
from quietstance.studies.masani2014.settings import LoopSettings

log = setup_logging(snakemake.log[0])
cohort = pd.read_csv(snakemake.input.cohort, dtype={"id": str})
protocol, p = snakemake.params.protocol, snakemake.params
loop = LoopSettings(**p.loop)
started = time.perf_counter()
out = Path(snakemake.output.recordings)
tmp = out.with_name(out.name + ".partial")  # renamed into place only once complete
shutil.rmtree(tmp, ignore_errors=True)
write_subjects(tmp, cohort)
n_written = 0
for done, (_, subject) in enumerate(cohort.iterrows(), start=1):
    trials = record_subject(
        subject,
        n_trials=int(protocol["n_trials"]),
        duration=float(protocol["duration"]),
        transient=float(protocol["transient"]),
        fs=float(protocol["fs"]),
        noise_taus=p.noise_time_constants,
        sensor_sd=p.sensors,
        seed=p.seed,
        **loop.constants(),
    )
    write_trials(tmp, subject["id"], trials, fmt=protocol["format"])  # memory: one subject
    n_written += len(trials)
    if done % 10 == 0 or done == len(cohort):
        log.info(
            "%d/%d subjects recorded in %.0f s", done, len(cohort), time.perf_counter() - started
        )
tmp.rename(out)
log.info("wrote %d trials to %s", n_written, out)
