#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Builds the documentation site into docs/_build/html and checks it:
#   1. installs what it needs (scripts/setup.sh docs: Doxygen, Chromium, python/requirements-docs.txt)
#      and the Python module (scripts/install_package.sh; autodoc reads its docstrings);
#   2. Doxygen over include/nanfsmc (docs/Doxyfile): XML for Breathe; any warning (an undocumented
#      public symbol) fails the build;
#   3. sphinx-build -W --keep-going -b html (a warning fails the build), then -b doctest (the
#      pages' doctest blocks run against the installed module);
#   4. every internal link and anchor of the built HTML resolves (offline: scripts/check_links.py;
#      external URLs are not fetched);
#   5. the browser test (tests/docs/test_site.py): headless Chromium on the built site, served
#      from 127.0.0.1.
# Serve the result locally: python3 -m http.server -d docs/_build/html 8000
set -Eeuo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
# shellcheck source=scripts/stages.sh
source scripts/stages.sh
py="$root/.venv/bin/python"
export PATH="$root/.venv/bin:$PATH"  # the `nanfsmc` console script for the CLI reference
out="$root/docs/_build"

stage setup "Doxygen, Chromium and the docs' Python packages" bash scripts/setup.sh docs
stage module "the Python module (autodoc reads the installed one)" bash scripts/install_package.sh
mkdir -p "$out/doxygen"
stage doxygen "Doxygen XML of include/nanfsmc (warnings are errors)" \
  bash -c 'cd docs && doxygen Doxyfile && if [ -s _build/doxygen/warnings.log ]; then cat _build/doxygen/warnings.log >&2; exit 1; fi'
stage html "sphinx-build -E -W --keep-going -b html (a fresh environment: no stale cross-references)" \
  "$py" -m sphinx -E -W --keep-going -b html -d "$out/doctrees" docs "$out/html"
stage doctest "sphinx-build -b doctest (the pages' doctest blocks)" \
  "$py" -m sphinx -W --keep-going -b doctest -d "$out/doctrees" docs "$out/doctest"
stage links "every internal link and anchor of the built site" \
  "$py" scripts/check_links.py "$out/html"
stage browser "headless Chromium: pages render, images load, search works" \
  "$py" -m pytest -q tests/docs/test_site.py
stage_summary
