"""Sphinx configuration of the nanfsmc documentation (built by scripts/docs.sh).

MyST Markdown pages; the C++ API from Doxygen's XML through Breathe (docs/Doxyfile, run first);
the Python API from the installed module's docstrings (sphinx.ext.autodoc); the command line's
``--help`` run at build time (sphinxcontrib.programoutput). Every warning fails the build
(``sphinx-build -W``).
"""
from __future__ import annotations

import os
import sys

import nanfsmc

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(here)
sys.path.insert(0, os.path.join(here, "_ext"))

project = "nanfsmc"
author = "the nanfsmc authors"
copyright = "2026, the nanfsmc authors"
release = nanfsmc.__version__
version = release

extensions = [
    "myst_parser",
    "breathe",
    "sphinx.ext.autodoc",
    "sphinx.ext.napoleon",
    "sphinx.ext.doctest",
    "sphinx.ext.mathjax",
    "sphinxcontrib.programoutput",
    "nanfsmc_generated",  # docs/_ext: fragments generated from the installed module
]

source_suffix = {".md": "markdown"}
root_doc = "index"
# results/ holds table fragments that pages include; they are no pages of their own
exclude_patterns = ["_build", "_ext", "results", "benchmarks.md", "Doxyfile"]

myst_enable_extensions = ["dollarmath", "amsmath", "colon_fence", "deflist"]
myst_heading_anchors = 3
# included study outputs start at their own heading level (### ...)
suppress_warnings = ["myst.header"]

# --- C++: Breathe over Doxygen's XML -------------------------------------------------------------
breathe_projects = {"nanfsmc": os.path.join(here, "_build", "doxygen", "xml")}
breathe_default_project = "nanfsmc"
breathe_default_members = ("members",)
breathe_show_include = True
cpp_index_common_prefix = ["nanfsmc::"]

# --- Python: autodoc of the installed module --------------------------------------------------------
autodoc_default_options = {"members": True, "show-inheritance": True, "member-order": "bysource"}
autodoc_typehints = "description"
autodoc_class_signature = "mixed"
napoleon_google_docstring = True
napoleon_numpy_docstring = True

# --- the command line's --help, run from the repository root with the venv's python -----------------
programoutput_use_ansi = False
os.environ.setdefault("COLUMNS", "100")  # argparse wraps --help to this width

# --- HTML -----------------------------------------------------------------------------------------
html_theme = "furo"
html_title = f"nanfsmc {release}"
html_static_path = []
html_show_sourcelink = False
html_copy_source = False

# no network here: external links are not checked (scripts/docs.sh checks internal links offline)
linkcheck_ignore = [r"https?://.*"]
nitpicky = False
