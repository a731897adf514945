#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The main job: the paper reproduction. Calibrates the rig on Table III, runs both benchmarks for
# NANFSMC, ANSMC and PID over seeds, prints Tables III-V side by side with the paper's and writes
# tables (Markdown, CSV), traces (CSV) and the figures to out/ (or $1). The study is computed once,
# in C++ (nanfsmc::studies, through the Python module); Python only draws the figures.
# The C++ example build/examples/02_paper_reproduction runs the same study without Python.
# Installs only what this job needs (scripts/setup.sh main).
set -Eeuo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
out="${1:-out}"
# shellcheck source=scripts/stages.sh
source scripts/stages.sh
stage setup "Debian packages and .venv for the main job (first run on a fresh machine: about 3 min)" \
  bash scripts/setup.sh main
py="$root/.venv/bin/python"
# pip only when the package's sources changed since the last install (scripts/install_package.sh);
# then incremental: scikit-build-core keeps its CMake build in build-py/.
stage module "pip install . (builds the pybind11 module, about 3 min the first time; skipped when unchanged)" \
  bash scripts/install_package.sh
stage paper "the paper reproduction (python -m nanfsmc paper --out $out; about 15-60 s)" \
  "$py" -m nanfsmc paper --out "$out"
stage_summary
