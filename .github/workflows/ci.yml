name: ci

on:
  push:
  pull_request:

# one run per branch: a new push cancels the run it supersedes
concurrency:
  group: ci-${{ github.workflow }}-${{ github.ref }}
  cancel-in-progress: true

# Three jobs. `install` builds the pinned environment once (the README's install
# command) and caches the venv under the hash of its pins; `tests` and `reproduce`
# restore it and run side by side. tests/test_ci.py runs every `run:` step of this file
# in a fresh clone, so a step that cannot work fails the test suite.
jobs:
  install:
    name: install (the README's pinned environment, cached once)
    runs-on: ubuntu-latest
    timeout-minutes: 20
    steps:
      - uses: actions/checkout@v5
      - uses: actions/setup-python@v6
        with:
          python-version: "3.11"
      - id: cache
        uses: actions/cache@v5
        with:
          path: .venv
          key: venv-${{ runner.os }}-py311-${{ hashFiles('envs/requirements.txt', 'pyproject.toml') }}
      - name: Install
        if: steps.cache.outputs.cache-hit != 'true'
        run: python3.11 -m venv .venv && .venv/bin/pip install -r envs/requirements.txt -e .

  tests:
    name: tests (unit, doctests, workflow, quality gates, docs)
    needs: install
    runs-on: ubuntu-latest
    timeout-minutes: 30
    steps:
      - uses: actions/checkout@v5
      - uses: actions/setup-python@v6
        with:
          python-version: "3.11"
      - uses: actions/cache/restore@v5
        with:
          path: .venv
          key: venv-${{ runner.os }}-py311-${{ hashFiles('envs/requirements.txt', 'pyproject.toml') }}
          fail-on-cache-miss: true
      # ruff, snakefmt, snakemake --lint and actionlint run here, as tests: once
      - name: Tests
        run: .venv/bin/pytest

  reproduce:
    name: full reproduction (default config), report, docs and artifacts
    needs: install
    runs-on: ubuntu-latest
    timeout-minutes: 45
    steps:
      - uses: actions/checkout@v5
      - uses: actions/setup-python@v6
        with:
          python-version: "3.11"
      - uses: actions/cache/restore@v5
        with:
          path: .venv
          key: venv-${{ runner.os }}-py311-${{ hashFiles('envs/requirements.txt', 'pyproject.toml') }}
          fail-on-cache-miss: true
      - name: Full reproduction (config/config.yaml, the README's command 1)
        run: .venv/bin/snakemake -j2
      - name: HTML report
        if: always()
        run: .venv/bin/snakemake --report results/report.html
      - name: Per-rule time and memory
        if: always()
        run: .venv/bin/python bench/rule_resources.py > results/rule_resources.md
      - name: Documentation site, with this run's figures, claims and per-rule table
        if: always()
        run: .venv/bin/sphinx-build -W -b html docs results/docs
      - name: The site in a headless browser (no console error on three pages)
        if: always()
        run: .venv/bin/python docs/check_site.py results/docs
      - name: Upload figures, tables, claims, report, per-rule table and docs site
        if: always()
        uses: actions/upload-artifact@v6
        with:
          name: reproduction
          path: |
            results/**/figures/*.png
            results/**/figures/*.pdf
            results/**/tables/*.csv
            results/claims.md
            results/claims.csv
            results/report.html
            results/rule_resources.md
            results/docs/
