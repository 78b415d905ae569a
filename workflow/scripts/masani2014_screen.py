"""Masani et al. Appendix 2: Nyquist screening of every configuration of the gain grid."""

import time

from quietstance.io import setup_logging, write_table
from quietstance.screening import (
    GAIN_READINGS,
    build_grid,
    frequency_grid,
    screen_grid,
    screening_counts,
    stable_ranges,
)
from quietstance.simulate import loop_constants

log = setup_logging(snakemake.log[0])
loop, grid_cfg, scr = snakemake.params.loop, snakemake.params.grid, snakemake.params.screening
grid = build_grid(loop["pendulums"], **grid_cfg)
omega = frequency_grid(scr["omega_min"], scr["omega_max"], scr["points_per_decade"])
log.info(
    "screening %d configurations on %d frequencies (%s derivative)",
    len(grid),
    omega.size,
    loop["derivative"]["form"],
)
started = time.perf_counter()
table = screen_grid(
    grid,
    **loop_constants(loop),
    phase_margin_deg=scr["phase_margin_deg"],
    gain_margin_db=scr["gain_margin_db"],
    omega=omega,
)
log.info("screened in %.1f s", time.perf_counter() - started)
write_table(table, snakemake.output.screening)
write_table(screening_counts(table), snakemake.output.counts)
write_table(stable_ranges(table), snakemake.output.ranges)
for reading in GAIN_READINGS:
    log.info(
        "%s reading: %d stable, %d accepted",
        reading,
        table["stable"].sum(),
        table[f"accepted_{reading}"].sum(),
    )
