# Default (local) profile, picked up automatically by `snakemake` run from the
# repository root. Command-line flags override these values.
cores: 2
printshellcmds: true
show-failed-logs: true
rerun-incomplete: true
