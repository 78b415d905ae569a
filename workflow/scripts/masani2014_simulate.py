"""Masani et al. Section 2.2.2: simulate one chunk of the plan (scatter)."""

import pandas as pd

from quietstance.io import setup_logging, write_table
from quietstance.loop import derivative_coefficient
from quietstance.posturography import Differentiator
from quietstance.simulate import run_plan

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
covariances, _ = run_plan(
    part,
    g=loop["g"],
    b=loop["b"],
    tau=loop["tau"],
    derivative_n=derivative_coefficient(loop["derivative"]["form"], loop["derivative"]["filter_n"]),
    seed=run["seed"],
    dt=run["dt"],
    duration=run["duration"],
    transient=run["transient"],
    differentiator=Differentiator(**run["differentiator"]),
    label=f"chunk {chunk}",
)
write_table(covariances, snakemake.output.covariances)
log.info("wrote %d covariance entries", len(covariances))
