#!/usr/bin/env bash
# The main job: the paper reproduction. Calibrates the rig on Table III, runs both benchmarks for
# NANFSMC, ANSMC and PID over seeds, prints Tables III-V side by side with the paper's and writes
# tables (Markdown, CSV), traces (CSV) and the figures to out/ (or $1). The study is computed once,
# in C++ (nanfsmc::studies, through the Python module); Python only draws the figures.
# The C++ example build/examples/02_paper_reproduction runs the same study without Python.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
out="${1:-out}"
bash scripts/setup.sh
py="$root/.venv/bin/python"
# pip only when the package's sources changed since the last install (scripts/install_package.sh);
# then incremental: scikit-build-core keeps its CMake build in build-py/.
bash scripts/install_package.sh
"$py" -m nanfsmc paper --out "$out"
