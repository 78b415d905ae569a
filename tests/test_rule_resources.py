"""bench/rule_resources.py on hand-written benchmark files, Snakemake's ``NA`` included,
and the per-rule table it writes for the docs' performance page."""

from __future__ import annotations

import math
import re
from pathlib import Path

import pytest
from snakemake_runs import REPO, declared_rules, load_rule_resources

HEADER = "s\th:m:s\tmax_rss\tmax_vms\tmax_uss\tmax_pss\tio_in\tio_out\tmean_load\tcpu_time\n"


def write_bench(path: Path, seconds: float, rss: str) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(HEADER + f"{seconds}\t0:00:00\t{rss}\t{rss}\t{rss}\t{rss}\t0\t0\t0\t0\n")


def test_unsampled_jobs_count_for_time_but_not_memory(tmp_path):
    module = load_rule_resources()
    patterns = {
        "simulate": "benchmarks/sim/{scatteritem}.tsv",
        "tiny": "benchmarks/tiny.tsv",
    }
    write_bench(tmp_path / "benchmarks/sim/1-of-3.tsv", 12.0, "300.5")
    write_bench(tmp_path / "benchmarks/sim/2-of-3.tsv", 20.0, "NA")
    write_bench(tmp_path / "benchmarks/sim/3-of-3.tsv", 8.0, "410.25")
    write_bench(tmp_path / "benchmarks/sim/4-of-4.tsv", 1.0, "0.00")  # caught exiting
    write_bench(tmp_path / "benchmarks/tiny.tsv", 0.3, "3.10")  # sampled only at start
    table = module.rule_table(tmp_path, patterns).set_index("rule")
    sim, tiny = table.loc["simulate"], table.loc["tiny"]
    assert (sim["jobs"], sim["jobs_measured"]) == (4, 2)
    assert sim["wall_s_total"] == pytest.approx(41.0)
    assert sim["wall_s_max_job"] == pytest.approx(20.0)
    assert sim["peak_rss_mb"] == pytest.approx(410.25)
    assert (tiny["jobs"], tiny["jobs_measured"]) == (1, 0) and math.isnan(tiny["peak_rss_mb"])
    text = module.markdown(table.reset_index())
    assert "| `tiny` | 1 | 0.3 | 0.3 | n/a |" in text
    assert "| **all rules** | 5 | 41.3 | 20.0 | 410 |" in text
    resources = module.slurm_resources(table.reset_index())
    # 2 x 410.25 MB rounded up to 250 MB; 10 x 20 s = 3.3 min, floored at 5 min
    assert resources["simulate"] == {"mem_mb": 1000, "runtime": 5, "cpus_per_task": 1}
    assert resources["tiny"] == {"mem_mb": 500, "runtime": 5, "cpus_per_task": 1}


def test_a_garbled_memory_column_is_an_error(tmp_path):
    module = load_rule_resources()
    write_bench(tmp_path / "benchmarks/tiny.tsv", 0.3, "lots")
    with pytest.raises(ValueError):
        module.rule_table(tmp_path, {"tiny": "benchmarks/tiny.tsv"})


def test_write_stores_the_markdown_table_for_the_docs(tmp_path):
    module = load_rule_resources()
    write_bench(tmp_path / "benchmarks/tiny.tsv", 2.5, "120.4")
    write_bench(tmp_path / "benchmarks/big.tsv", 30.0, "512.6")
    patterns = {"tiny": "benchmarks/tiny.tsv", "big": "benchmarks/big.tsv"}
    table = module.rule_table(tmp_path, patterns)
    out = tmp_path / "docs/data/rule_resources.md"
    module.write_table(table, out)
    text = out.read_text()
    assert text == module.markdown(table) + "\n"
    assert "| `big` | 1 | 30.0 | 30.0 | 513 |" in text
    assert "| **all rules** | 2 | 32.5 | 30.0 | 513 |" in text
    assert module.DOCS_TABLE == REPO / "docs" / "data" / "rule_resources.md"


def test_the_docs_table_has_a_row_for_every_rule_of_the_workflow():
    """The committed table (the docs' performance page) is regenerated when rules change:
    ``python bench/rule_resources.py --write`` after a full run."""
    text = (REPO / "docs" / "data" / "rule_resources.md").read_text()
    rows = re.findall(r"^\| `(\w+)` \| (\d+) \|", text, flags=re.MULTILINE)
    assert {rule for rule, _ in rows} == declared_rules()
    total = re.search(r"^\| \*\*all rules\*\* \| (\d+) \|", text, flags=re.MULTILINE)
    assert int(total.group(1)) == sum(int(jobs) for _, jobs in rows)
