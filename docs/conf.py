# SPDX-License-Identifier: BSD-3-Clause
"""Sphinx configuration of the nanfsmc documentation (built by scripts/docs.sh).

MyST Markdown pages; the C++ API from Doxygen's XML through Breathe (docs/Doxyfile, run first);
the Python API from the installed module's docstrings (sphinx.ext.autodoc); the command line's
``--help`` run at build time (sphinxcontrib.programoutput). Every warning fails the build
(``sphinx-build -W``).
"""
from __future__ import annotations

import inspect
import os
import re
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
    "sphinx.ext.doctest",
    "sphinx.ext.mathjax",
    "sphinxcontrib.programoutput",
    "nanfsmc_generated",  # docs/_ext: fragments generated from the installed module
    "breathe_file_paths",  # docs/_ext: doxygenfile by path (two headers share a name)
]

source_suffix = {".md": "markdown"}
root_doc = "index"
# results/ holds table fragments that pages include; they are no pages of their own
exclude_patterns = ["_build", "_ext", "results", "benchmarks.md", "Doxyfile"]

myst_enable_extensions = ["dollarmath", "amsmath", "colon_fence", "deflist"]
myst_heading_anchors = 3
# included study outputs start at their own heading level (### ...); every per-header page of the C++
# reference shows the namespace nanfsmc of its header's symbols (one namespace, declared on each page)
suppress_warnings = ["myst.header", "duplicate_declaration.cpp"]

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

# only the pages' {doctest} blocks run (the docstrings' >>> lines are illustrations)
doctest_test_doctest_blocks = ""

# --- the command line's --help, run with the console script of the venv that runs Sphinx -----------
programoutput_use_ansi = False
os.environ.setdefault("COLUMNS", "100")  # argparse wraps --help to this width
# the `nanfsmc` console script of the interpreter that runs Sphinx (the venv)
os.environ["PATH"] = os.path.dirname(sys.executable) + os.pathsep + os.environ.get("PATH", "")

# --- HTML -----------------------------------------------------------------------------------------
html_theme = "furo"
html_title = f"nanfsmc {release}"
html_static_path = []
html_show_sourcelink = False
html_copy_source = False

# no network here: external links are not checked (scripts/docs.sh checks internal links offline)
linkcheck_ignore = [r"https?://.*"]
nitpicky = False


def _from_core(obj) -> bool:
    """Whether obj's docstring comes from the compiled module (pybind11: plain text, not reST)."""
    # a compiled function behind nanfsmc's Python wrappers is reached through their __wrapped__ chain
    unwrapped = inspect.unwrap(obj) if callable(obj) else None
    for cand in (obj, getattr(obj, "fget", None), getattr(obj, "__func__", None), unwrapped):
        if cand is None:
            continue
        module = getattr(cand, "__module__", None)
        if isinstance(module, str):
            if module.startswith("nanfsmc._core"):
                return True
        elif type(cand).__name__ in ("builtin_function_or_method", "instancemethod"):
            return True
    return False


def _escape(line: str) -> str:
    out = line.replace("\\", "\\\\")
    for ch in "*`|":
        out = out.replace(ch, "\\" + ch)
    return re.sub(r"(?<=\w)_(?=\W|$)", r"\\_", out)


def _plain_docstring(app, what, name, obj, options, lines) -> None:
    """The compiled module's docstrings are plain text with their own line layout (keyword lists,
    |x| and *args): shown as reST line blocks, line for line, so that nothing in them is read as
    markup."""
    if not lines or not _from_core(obj):
        return
    lines[:] = [("| " + _escape(ln.rstrip())) if ln.strip() else "" for ln in lines]


def setup(app):
    app.connect("autodoc-process-docstring", _plain_docstring)
