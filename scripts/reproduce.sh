#!/usr/bin/env bash
# The main job: the paper reproduction. Calibrates the rig on Table III, runs both benchmarks for
# NANFSMC, ANSMC and PID over seeds, prints Tables III-V side by side with the paper's and writes
# tables (Markdown, CSV), traces (CSV) and the figures to out/ (or $1).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
out="${1:-out}"
bash scripts/setup.sh
build="${BUILD_DIR:-$root/build-repro}"
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DNANFSMC_BUILD_TESTS=OFF >/dev/null
cmake --build "$build" -j 2 --target 02_paper_reproduction
"$build/examples/02_paper_reproduction" --out "$out"
if [ -f pyproject.toml ]; then
  py="$root/.venv/bin/python"
  "$py" -m pip install -q --no-build-isolation .
  "$py" -m nanfsmc paper --out "$out/figs"
fi
