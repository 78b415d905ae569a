"""Masani et al. Fig. 5A and the sway figure: the example configuration's time series."""

import numpy as np
import pandas as pd

from quietstance.io import setup_logging, write_table
from quietstance.loop import derivative_coefficient
from quietstance.posturography import Differentiator
from quietstance.simulate import run_plan

log = setup_logging(snakemake.log[0])
loop, run, ex = snakemake.params.loop, snakemake.params.run, snakemake.params.example
plan = pd.read_csv(snakemake.input.plan)
match = (plan["pendulum"] == ex["pendulum"]) & (plan["noise_setting"] == ex["noise_setting"])
for key in ("kp", "ki", "kd", "k", "inv_omega_n"):
    match &= np.isclose(plan[key], ex[key])
if not match.any():
    raise ValueError(
        "config key 'masani2014.simulation.example' names a configuration that the "
        "screening did not accept; choose one from tables/simulation_plan.csv"
    )
row = plan[match].iloc[:1]
_, series = run_plan(
    row,
    b=loop["b"],
    tau=loop["tau"],
    derivative_n=derivative_coefficient(loop["derivative"]["form"], loop["derivative"]["filter_n"]),
    seed=run["seed"],
    dt=run["dt"],
    duration=run["duration"],
    transient=run["transient"],
    differentiator=Differentiator(**run["differentiator"]),
    example_sim_ids=[int(row["sim_id"].iloc[0])],
    example_window=float(ex["window"]),
    example_stride=int(ex["stride"]),
    label="example",
)
write_table(series, snakemake.output.series)
log.info("example simulation %d: %d samples", int(row["sim_id"].iloc[0]), len(series))
