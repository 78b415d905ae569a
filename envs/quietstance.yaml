# Conda environment of every rule (used with `snakemake --sdm conda`). The Python
# packages come from envs/requirements.txt, the same pinned list the README installs;
# conda runs pip from this folder, so both paths below are relative to envs/.
name: quietstance
channels:
  - conda-forge
  - nodefaults
dependencies:
  - python=3.11
  - pip
  - pip:
      - -r requirements.txt
      - -e ..
