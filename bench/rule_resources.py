"""Per-rule wall time and peak memory of the last run, from Snakemake's benchmark files.

Every rule of the workflow has a ``benchmark:`` file (``benchmarks/...tsv``, columns
``s`` = wall seconds and ``max_rss`` = peak resident memory in MB). This script finds
each rule's benchmark pattern in ``workflow/rules/*.smk``, matches the files of the
last run against it (one file per job; wildcards such as ``{scatteritem}`` match any
value; run from empty ``results/`` and ``benchmarks/``, or old files are counted too)
and prints a Markdown table: jobs, total and largest wall time, and peak RSS per rule.

Snakemake samples a job's memory at its start and then every 0.5 s. A job shorter
than that interval was sampled at most once, as it started (often still the shell
that launches Python: a few MB, or 0 if caught exiting), or not at all (``NA``,
which Snakemake treats as benign). Such a job's memory is not measured: it counts
for wall time but not for peak RSS, and a rule none of whose jobs was measured shows
``n/a`` (and gets the 500 MB floor in ``--profile``).

    python bench/rule_resources.py [--workdir DIR] [--profile | --write]

The docs' performance page (``docs/performance.md``) shows this table: ``--write``
stores it in ``docs/data/rule_resources.md`` (committed; run it after a full
``snakemake -j2`` from empty ``results/`` and ``benchmarks/``), and the docs build
renders it from that file, or from ``benchmarks/`` itself when a run left files there
(``docs/_ext/qs_docs.py``). With ``--profile`` it prints instead the
``set-resources`` block of ``profiles/slurm/config.yaml``: per rule, ``mem_mb`` twice
the peak RSS (rounded up to 250 MB, at least 500), ``runtime`` ten times the largest
job's wall time (in minutes, at least 5) and ``cpus_per_task`` 1 (every rule is
single-threaded).
"""

from __future__ import annotations

import argparse
import math
import re
import sys
from pathlib import Path

import pandas as pd
import yaml

REPO = Path(__file__).resolve().parents[1]
DOCS_TABLE = REPO / "docs" / "data" / "rule_resources.md"
"""The committed per-rule table of the reference run, which the docs render."""
SAMPLING_INTERVAL_S = 0.5  # snakemake.benchmark.BENCHMARK_INTERVAL_SHORT
RULE = re.compile(r'^rule (\w+):.*?^    benchmark:\n        "([^"]+)"', re.MULTILINE | re.DOTALL)


CONSTRAINT = re.compile(r'^        (\w+)=r?"([^"]+)",$', re.MULTILINE)


def rule_patterns(repo: Path = REPO) -> dict[str, str]:
    """Map each rule name to its benchmark path pattern.

    A wildcard the rule constrains (``wildcard_constraints:``, as a plain string) is
    written ``{name,regex}``, Snakemake's inline form, so that it matches only what the
    rule's jobs can produce.
    """
    patterns: dict[str, str] = {}
    for smk in sorted((repo / "workflow/rules").glob("*.smk")):
        text = smk.read_text()
        for block in re.split(r"(?m)^(?=rule )", text):
            match = RULE.match(block)
            if match:
                pattern = match.group(2)
                if "wildcard_constraints:" in block:
                    # the directive's body: its lines indented by 8 spaces
                    body = block.split("wildcard_constraints:\n", 1)[1]
                    body = re.match(r"((?:        .*\n)*)", body).group(1)
                    for name, regex in CONSTRAINT.findall(body):
                        pattern = pattern.replace(f"{{{name}}}", f"{{{name},{regex}}}")
                patterns[match.group(1)] = pattern
    return patterns


def pattern_regex(pattern: str) -> re.Pattern[str]:
    """A benchmark pattern with ``{wildcard}`` parts turned into ``[^/]+``.

    ``{wildcard,regex}`` (a constrained wildcard) matches ``regex``.
    """
    out, pos = "^", 0
    for match in re.finditer(r"\{(\w+)(?:,([^}]+))?\}", pattern):
        out += re.escape(pattern[pos : match.start()]) + f"({match.group(2) or '[^/]+'})"
        pos = match.end()
    return re.compile(out + re.escape(pattern[pos:]) + "$")


def rule_table(workdir: Path, patterns: dict[str, str]) -> pd.DataFrame:
    """One row per rule that has benchmark files under ``workdir``."""
    files = [p.relative_to(workdir).as_posix() for p in (workdir / "benchmarks").rglob("*.tsv")]
    owners = {f: [r for r, p in patterns.items() if pattern_regex(p).match(f)] for f in files}
    ambiguous = {f: rules for f, rules in owners.items() if len(rules) > 1}
    if ambiguous:
        raise ValueError(f"benchmark files matched by several rules' patterns: {ambiguous}")
    unowned = sorted(f for f, rules in owners.items() if not rules)
    if unowned:
        print(f"warning: benchmark files no rule writes (left over?): {unowned}", file=sys.stderr)
    rows = []
    for rule in patterns:
        mine = sorted(f for f in files if owners[f] == [rule])
        if not mine:
            continue
        bench = pd.concat([pd.read_csv(workdir / f, sep="\t", na_values=["NA", "-"]) for f in mine])
        rss = pd.to_numeric(bench["max_rss"], errors="raise")
        rss = rss.where((bench["s"] >= SAMPLING_INTERVAL_S) & (rss > 0))  # else not measured
        rows.append(
            {
                "rule": rule,
                "jobs": len(mine),
                "jobs_measured": int(rss.notna().sum()),
                "wall_s_total": float(bench["s"].sum()),
                "wall_s_max_job": float(bench["s"].max()),
                "peak_rss_mb": float(rss.max()) if rss.notna().any() else math.nan,
            }
        )
    return pd.DataFrame(rows)


def markdown(table: pd.DataFrame) -> str:
    """The table as Markdown, with a total row (job seconds summed, RSS maximum)."""
    lines = [
        "| rule | jobs | wall s (all jobs) | wall s (largest job) | peak RSS MB |",
        "|---|---:|---:|---:|---:|",
    ]
    for row in table.itertuples():
        rss = "n/a" if math.isnan(row.peak_rss_mb) else f"{row.peak_rss_mb:.0f}"
        lines.append(
            f"| `{row.rule}` | {row.jobs} | {row.wall_s_total:.1f} | {row.wall_s_max_job:.1f} "
            f"| {rss} |"
        )
    lines.append(
        f"| **all rules** | {table['jobs'].sum()} | {table['wall_s_total'].sum():.1f} | "
        f"{table['wall_s_max_job'].max():.1f} | {table['peak_rss_mb'].max():.0f} |"
    )
    return "\n".join(lines)


def write_table(table: pd.DataFrame, path: Path = DOCS_TABLE) -> None:
    """Store the table for the docs: :func:`markdown`'s text."""
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(markdown(table) + "\n")


def slurm_resources(table: pd.DataFrame) -> dict[str, dict[str, int]]:
    """Per-rule SLURM requests with a margin over what the rule measured."""
    resources = {}
    for row in table.itertuples():
        peak = 0.0 if math.isnan(row.peak_rss_mb) else row.peak_rss_mb  # never measured
        mem = max(500, int(math.ceil(2 * peak / 250) * 250))
        runtime = max(5, int(math.ceil(10 * row.wall_s_max_job / 60)))
        resources[row.rule] = {"mem_mb": mem, "runtime": runtime, "cpus_per_task": 1}
    return resources


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--workdir", type=Path, default=REPO, help="the run's directory")
    parser.add_argument("--profile", action="store_true", help="print SLURM set-resources")
    parser.add_argument(
        "--write", action="store_true", help=f"write {DOCS_TABLE.relative_to(REPO)}"
    )
    args = parser.parse_args()
    table = rule_table(args.workdir, rule_patterns())
    if table.empty:
        raise SystemExit(f"no benchmark files under {args.workdir / 'benchmarks'}: run first")
    if args.profile:
        print(yaml.safe_dump({"set-resources": slurm_resources(table)}, sort_keys=False))
    elif args.write:
        write_table(table)
        print(f"wrote {len(table)} rules into {DOCS_TABLE}")
    else:
        print(markdown(table))


if __name__ == "__main__":
    main()
