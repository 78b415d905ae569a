name: ci

on:
  push:
  pull_request:

jobs:
  test-and-reproduce:
    runs-on: ubuntu-latest
    timeout-minutes: 60
    steps:
      - uses: actions/checkout@v5
      - uses: actions/setup-python@v6
        with:
          python-version: "3.11"
      - name: Install (the README's pinned environment)
        run: python -m pip install -r envs/requirements.txt -e .
      - name: Format check
        run: |
          snakefmt --check .
          ruff format --check .
      - name: Lint
        run: |
          snakemake --lint
          ruff check .
      - name: Tests
        run: pytest
      - name: Small-config reproduction
        run: |
          mkdir -p ci-run/config
          cp tests/data/small_config.yaml ci-run/config/config.yaml
          snakemake -s Snakefile -d ci-run -j2
          snakemake -s Snakefile -d ci-run --report "$PWD/ci-run/report.zip"
      - name: Upload figures, claims and report
        uses: actions/upload-artifact@v6
        with:
          name: reproduction
          path: |
            ci-run/results/**/figures/*.png
            ci-run/results/claims.md
            ci-run/results/claims.csv
            ci-run/report.zip
