# SLURM profile: `snakemake --profile profiles/slurm` (needs the
# snakemake-executor-plugin-slurm package). Resources per rule follow the benchmark
# files of the default run (benchmarks/**/*.tsv) with a margin. The number of scatter
# jobs of the Masani simulation is a config value:
#   snakemake --profile profiles/slurm --config masani2014='{simulation: {run: {chunks: 20}}}'
# Not yet exercised against a real SLURM (issue 7).
executor: slurm
jobs: 50
latency-wait: 30
rerun-incomplete: true
printshellcmds: true
default-resources:
  slurm_account: "default"
  runtime: 10
  mem_mb: 1000
  cpus_per_task: 1
set-resources:
  lee2021_scalar_fig1_simulate:
    mem_mb: 1500
  lee2021_scalar_fig2_simulate:
    mem_mb: 1500
  lee2021_dip_identify:
    mem_mb: 2000
  masani2014_simulate:
    runtime: 20
    mem_mb: 1000
  masani2014_record:
    runtime: 15
    mem_mb: 1500
