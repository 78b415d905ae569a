"""HBEDB by Whittle ML: one chunk of the subject x condition units (scatter item "i-of-n")."""

import time
from pathlib import Path

from quietstance.io import setup_logging, write_table
from quietstance.recordings import Plausibility
from quietstance.recordings.hbedb import open_hbedb
from quietstance.studies.identification.realdata_ml import fit_hbedb_ml, hbedb_ml_units

log = setup_logging(snakemake.log[0])
p = snakemake.params
item, chunks = (int(x) for x in snakemake.wildcards.scatteritem.split("-of-"))
plausibility = Plausibility(**p.plausibility)
db = open_hbedb(
    Path(snakemake.input.metadata).parent,  # the folder of BDSinfo.txt
    vision=p.ml["vision"],
    surface=p.ml["surface"],
    group_column=p.selection["group_column"],
    groups=p.selection["groups"],
    plausibility=plausibility,
)
log.info(db.summary())
units = hbedb_ml_units(db, [str(s) for s in p.ml["subjects"]])
units = units[[i % chunks == item - 1 for i in range(len(units))]]
started = time.perf_counter()
table = fit_hbedb_ml(
    db,
    units,
    signals=p.ml["signals"],
    readings=p.ml["readings"],
    trial_readings=p.ml["trial_readings"],
    tau=p.tau,
    inv_omega_n=p.inv_omega_n,
    noise_taus=p.noise_taus,
    lowpass=p.ml["lowpass"],
    com_estimator=p.selection["com_estimator"],
    discard_s=float(p.analysis["discard_s"]),
    min_duration=float(p.analysis["min_duration_s"]),
    starts={k: int(v) for k, v in p.ml["starts"].items()},
    max_relative_se=float(p.ml["max_relative_se"]),
    seed=int(p.ml["seed"]),
    plausibility=plausibility,
    input_sd=dict(p.input_sd) if p.ml["inputs"] == "uncertain" else None,
)
write_table(table, snakemake.output.fits)
log.info(
    "chunk %d of %d: %d units in %.1f s", item, chunks, len(units), time.perf_counter() - started
)
