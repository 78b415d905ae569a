"""Masani et al. Section 2.2.2: simulate one chunk of the plan (scatter)."""

import pandas as pd

from quietstance.io import setup_logging, write_table
from quietstance.simulate import run_plan, run_settings

log = setup_logging(snakemake.log[0])
chunk, chunks = int(snakemake.wildcards.chunk), int(snakemake.params.chunks)
loop, run = snakemake.params.loop, snakemake.params.run
plan = pd.read_csv(snakemake.input.plan)
part = plan[plan["sim_id"] % chunks == chunk]
log.info(
    "chunk %d of %d: %d of %d simulations, %g s each (+ %g s transient) at dt = %g s",
    chunk,
    chunks,
    len(part),
    len(plan),
    run["duration"],
    run["transient"],
    run["dt"],
)
covariances, _ = run_plan(part, **run_settings(loop, run), label=f"chunk {chunk}")
write_table(covariances, snakemake.output.covariances)
log.info("wrote %d covariance entries", len(covariances))
