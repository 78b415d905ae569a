"""Sphinx configuration of the quietstance docs.

Build from the repository root: ``.venv/bin/sphinx-build -W -b html docs docs/_build/html``.
"""

from __future__ import annotations

import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

DOCS = Path(__file__).resolve().parent
sys.path.insert(0, str(DOCS / "_ext"))

import quietstance  # noqa: E402

project = "quietstance"
author = "the quietstance authors"
copyright = "the quietstance authors"  # noqa: A001 - Sphinx's name
release = version = quietstance.__version__

extensions = [
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "sphinx.ext.mathjax",
    "numpydoc",
    "myst_parser",
    "qs_docs",
]

source_suffix = {".rst": "restructuredtext", ".md": "markdown"}
root_doc = "index"
exclude_patterns = ["_build", "_generated", "data", "Thumbs.db", ".DS_Store"]
templates_path: list[str] = []

# the API: one page per catalogue entry (docs/_ext/qs_docs.py writes api/index.rst)
autosummary_generate = True
autosummary_imported_members = False
autodoc_default_options = {"members": False}
autodoc_typehints = "none"  # numpydoc's Parameters carry the types
numpydoc_show_class_members = False
numpydoc_class_members_toctree = False
numpydoc_xref_param_type = False
numpydoc_validation_checks: set[str] = set()

myst_enable_extensions = ["colon_fence", "deflist"]
myst_heading_anchors = 3

html_theme = "pydata_sphinx_theme"
html_title = "quietstance"
html_static_path = ["_static"]
html_favicon = "_static/favicon.svg"
# the theme's colour mode when the reader has chosen none (unset, its script logs a
# console error on a first visit)
html_context = {"default_mode": "auto"}
html_theme_options = {
    "navigation_with_keys": False,
    "collapse_navigation": True,
    "header_links_before_dropdown": 5,
    "show_toc_level": 2,
    "footer_start": ["copyright"],
    "footer_end": [],
    "secondary_sidebar_items": ["page-toc"],
    "article_header_start": ["breadcrumbs"],
}
# no section sidebar: every page is a top-level entry of the header (the section sidebar
# would be empty), and on the API's 200-odd stub pages it would render the whole API
# toctree (a quadratic build); the breadcrumbs and the page's own contents remain
html_sidebars: dict[str, list[str]] = {"**": []}
html_show_sourcelink = False
html_copy_source = False

nitpicky = False
suppress_warnings: list[str] = []
