#!/usr/bin/env bash
# Run by Snakemake inside the new conda environment, from the directory Snakemake was
# started in (the repository root, as the README runs it): installs the library that
# the rules' scripts import.
set -euo pipefail
pip install --no-deps -e .
