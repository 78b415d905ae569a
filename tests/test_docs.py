"""The docs: every Python example runs, the site builds with -W, and it opens in a real
browser without console errors.

Each page's ```python blocks (and the README's) run in order in one namespace, from the
repository root
(the examples read ``data/hbedb_sample``). The build uses an empty results tree and
empty benchmarks (the figures' "not built yet" notes, the committed per-rule table),
in a temporary output folder; ``docs/check_site.py`` then opens it in headless Chromium
when Chromium is installed.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

import matplotlib
import pytest
from snakemake_runs import REPO

matplotlib.use("Agg")

DOCS = REPO / "docs"
PAGES = [REPO / "README.md"] + sorted(
    p for p in DOCS.rglob("*.md") if not {"_build", "_generated"} & set(p.parts)
)
FENCE = re.compile(r"^```python\n(.*?)^```$", re.MULTILINE | re.DOTALL)
SPHINX = Path(sys.executable).with_name("sphinx-build")


def python_blocks(text: str) -> list[str]:
    """The ```python blocks of a Markdown page, in order."""
    return FENCE.findall(text)


def _with_examples() -> list[Path]:
    return [p for p in PAGES if python_blocks(p.read_text())]


def test_the_extractor_finds_blocks_and_only_python_ones():
    text = "a\n```python\nx = 1\n```\n```bash\nls\n```\n```python\ny = x + 1\n```\n"
    assert python_blocks(text) == ["x = 1\n", "y = x + 1\n"]
    assert len(_with_examples()) >= 2  # the own-recordings walk-through and the HBEDB page


@pytest.mark.parametrize("page", _with_examples(), ids=lambda p: str(p.relative_to(REPO)))
def test_every_python_example_runs(page, monkeypatch):
    monkeypatch.chdir(REPO)
    namespace: dict = {"__name__": f"docs_{page.stem}"}
    for i, block in enumerate(python_blocks(page.read_text()), start=1):
        code = compile(block, f"{page.relative_to(REPO)} (block {i})", "exec")
        exec(code, namespace)  # noqa: S102 - the docs' own examples


def test_getting_started_shows_the_readmes_two_commands_byte_for_byte():
    def commands(text: str) -> list[str]:
        section = text.split("## The two commands", 1)[1].split("\n## ", 1)[0]
        return [b.split("```", 1)[0] for b in section.split("```bash")[1:]]

    readme = commands((REPO / "README.md").read_text())
    docs = commands((DOCS / "getting-started.md").read_text())
    assert len(readme) == 2 and docs == readme


def _build(out: Path, results: Path) -> subprocess.CompletedProcess:
    env = {
        **os.environ,
        "QUIETSTANCE_RESULTS": str(results),
        "QUIETSTANCE_BENCHMARKS": str(results),
    }
    return subprocess.run(
        [str(SPHINX), "-W", "--keep-going", "-q", "-b", "html", "-d", str(out / ".doctrees"),
         str(DOCS), str(out / "html")],
        env=env, capture_output=True, text=True, timeout=480,
    )  # fmt: skip


@pytest.fixture(scope="module")
def built_site(tmp_path_factory) -> Path:
    """The site built with -W from an empty results tree; its build time is printed."""
    root = tmp_path_factory.mktemp("docs")
    (root / "results").mkdir()
    start = time.monotonic()
    proc = _build(root, root / "results")
    print(f"sphinx-build -W: {time.monotonic() - start:.1f} s")
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert not proc.stderr.strip(), proc.stderr  # -q: anything here is a warning
    return root / "html"


def test_the_site_builds_with_warnings_as_errors(built_site):
    index = (built_site / "index.html").read_text()
    assert "quietstance" in index
    api = (built_site / "api" / "index.html").read_text()
    # the catalogue's names, each a link to its generated page
    for name in (
        "quietstance.identification.delay_free.fit_delay_free",
        "quietstance.posturography.com.com_from_force_plate",
        "quietstance.recordings.hbedb.hbedb_recordings",
        "quietstance.identification.choose_inv_omega_n",
    ):
        page = built_site / "api" / "generated" / f"{name}.html"
        assert page.is_file(), name
        assert f"generated/{name}.html" in api, name
    fit = built_site / "api/generated/quietstance.posturography.com.natural_frequency.html"
    assert "rad/s" in fit.read_text()  # the docstring is rendered, units and all


def test_without_results_each_figure_says_it_is_not_built(built_site):
    page = (built_site / "studies" / "lee-scalar.html").read_text()
    claims_table = page.split('id="claims"', 1)[1].split("</section>", 1)[0]
    assert "OLS bias is zero at a = 0" in claims_table  # the claims spec's statement
    assert "Our values are not built yet" in claims_table
    figures = page.split('id="figures"', 1)[1].split("</section>", 1)[0]
    for name in ("fig1", "fig2"):
        assert f"Figure not built yet: results/lee2021/scalar/figures/{name}.png" in figures
    assert figures.count('<span class="pre">snakemake</span> <span class="pre">-j2</span>') == 2
    assert "<img" not in figures


def test_stubs_of_names_the_catalogue_no_longer_lists_are_dropped(tmp_path):
    # an earlier build's stub of a renamed or now private name would fail the -W build
    sys.path.insert(0, str(DOCS / "_ext"))
    import qs_docs

    kept = tmp_path / "quietstance.identification.whittle.fit_whittle.rst"
    gone = tmp_path / "quietstance.studies.identification.realdata_ml_rows.widen.rst"
    other = tmp_path / "notes.txt"
    for path in (kept, gone, other):
        path.write_text("stub")
    qs_docs._drop_stale_stubs(tmp_path)
    assert kept.exists() and other.exists() and not gone.exists()
    qs_docs._drop_stale_stubs(tmp_path / "missing")  # no folder yet: nothing to do


def test_the_configuration_page_lists_every_schema_key(built_site):
    sys.path.insert(0, str(DOCS / "_ext"))
    import qs_docs
    import yaml

    schema = yaml.safe_load((REPO / "workflow/schemas/config.schema.yaml").read_text())
    leaves = [p for p, node in qs_docs.schema_leaves(schema) if not node.get("_section")]
    assert len(leaves) > 100
    page = (built_site / "configuration.html").read_text()
    for path in leaves:
        assert (
            f'<code class="docutils literal notranslate"><span class="pre">{path}</span>' in page
        ), path


def test_the_performance_page_shows_the_per_rule_table(built_site):
    page = (built_site / "performance.html").read_text()
    table = (DOCS / "data" / "rule_resources.md").read_text()
    rules = re.findall(r"^\| `(\w+)` \|", table, flags=re.MULTILINE)
    assert len(rules) > 40
    for rule in rules:
        assert rule in page, rule


def test_with_results_the_figures_are_copied_and_shown(built_site, tmp_path):
    """A results tree with one figure: it is shown, the others say they are not built.

    Built incrementally on a copy of the first build: the study pages depend on their
    figures' files, so only they are read again."""
    import matplotlib.pyplot as plt

    shutil.copytree(built_site.parent / ".doctrees", tmp_path / ".doctrees")
    shutil.copytree(built_site, tmp_path / "html")

    figure = tmp_path / "results/lee2021/scalar/figures/fig1.png"
    figure.parent.mkdir(parents=True)
    fig, ax = plt.subplots(figsize=(1, 1))
    ax.plot([0, 1])
    fig.savefig(figure, dpi=20)
    plt.close(fig)
    claims = "id,paper,where,statement,paper_value,ours,criterion,verdict,reason\n"
    claims += "lee_ols_zero_bias_at_a0,Lee et al.,Fig. 1,s,0.0,0.00123,tol,reproduced,\n"
    (tmp_path / "results/claims.csv").write_text(claims)
    proc = _build(tmp_path, tmp_path / "results")
    assert proc.returncode == 0, proc.stdout + proc.stderr
    page = (tmp_path / "html/studies/lee-scalar.html").read_text()
    assert "Figure not built yet: results/lee2021/scalar/figures/fig1.png" not in page
    assert "Figure not built yet: results/lee2021/scalar/figures/fig2.png" in page
    claims_table = page.split('id="claims"', 1)[1].split("</section>", 1)[0]
    assert "0.00123" in claims_table and "reproduced" in claims_table
    assert "not in claims.csv" in claims_table  # the claims the fake table lacks
    assert "Our values are not built yet" not in claims_table
    images = list((tmp_path / "html/_images").glob("fig1*.png"))
    assert images and images[0].read_bytes() == figure.read_bytes()


CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")


@pytest.mark.skipif(CHROMIUM is None, reason="Chromium is not installed (apt-get install chromium)")
def test_the_site_opens_in_chromium_without_console_errors(built_site):
    proc = subprocess.run(
        [sys.executable, str(DOCS / "check_site.py"), str(built_site), "--chromium", CHROMIUM],
        capture_output=True, text=True, timeout=180,
    )  # fmt: skip
    print(proc.stdout)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert proc.stdout.count(": OK") == 3


@pytest.mark.skipif(CHROMIUM is None, reason="Chromium is not installed (apt-get install chromium)")
def test_the_browser_check_sees_console_errors_and_missing_files(tmp_path):
    """The checker is not blind: a page that logs an error, throws and loads a missing
    image is reported, each error by name; a clean page is not."""
    sys.path.insert(0, str(DOCS))
    import check_site

    clean = (
        "<!doctype html><html><head><link rel='icon' href='data:,'></head><body>ok</body></html>"
    )
    bad = (
        "<!doctype html><html><head><link rel='icon' href='data:,'></head><body>"
        "<img src='missing.png'><script>console.error('boom'); undefinedName();</script>"
        "</body></html>"
    )
    (tmp_path / "clean.html").write_text(clean)
    (tmp_path / "bad.html").write_text(bad)
    results = check_site.check_site(tmp_path, CHROMIUM, pages=["clean.html", "bad.html"])
    assert results["clean.html"] == []
    errors = "\n".join(results["bad.html"])
    assert "console.error: boom" in errors
    assert "undefinedName" in errors
    assert "missing.png" in errors


def _bad_input_table():
    import importlib.util

    spec = importlib.util.spec_from_file_location("bad_input_table", DOCS / "bad_input_table.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_bad_input_page_is_generated_from_the_tests():
    """docs/bad-input.md is exactly what the tests' bad_input marks make of it, and every
    test named after a class of bad input has its row."""
    table = _bad_input_table()
    found = table.rows()
    assert len(found) >= 60
    assert (DOCS / "bad-input.md").read_text() == table.page(found), (
        "docs/bad-input.md is stale: run python docs/bad_input_table.py --write"
    )
    assert not table.class_tests_without_mark(), "class tests without a bad_input row"
    # every row's test exists as a test function of its file, under that name
    for row in found:
        file, name = row.test.split("::")
        assert f"\ndef {name}(" in (REPO / file).read_text(), row.test


def test_the_bad_input_generator_refuses_a_mark_it_cannot_read(tmp_path):
    table = _bad_input_table()
    (tmp_path / "test_x.py").write_text(
        "import pytest\n\n@pytest.mark.bad_input('config', 'a', 'b')\ndef test_ok(): ...\n"
    )
    assert [r.test for r in table.rows(tmp_path)] == ["tests/test_x.py::test_ok"]
    (tmp_path / "test_y.py").write_text(
        "import pytest\n\n@pytest.mark.bad_input('nowhere', 'a', 'b')\ndef test_no(): ...\n"
    )
    with pytest.raises(ValueError, match="test_no: bad_input area 'nowhere'"):
        table.rows(tmp_path)
    (tmp_path / "test_y.py").write_text(
        "import pytest\n\n@pytest.mark.bad_input('config', NAME, 'b')\ndef test_no(): ...\n"
    )
    with pytest.raises(ValueError, match="takes three strings"):
        table.rows(tmp_path)
    (tmp_path / "test_y.py").write_text("def test_class3_unmarked(): ...\n")
    assert table.class_tests_without_mark(tmp_path) == ["tests/test_y.py::test_class3_unmarked"]
