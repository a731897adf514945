#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Soak benchmark (not a CI test): 24 h of simulated time at 100 Hz on the calibrated rig,
# faithful paper preset vs robust preset; writes build/soak/soak.csv and build/soak/soak.png.
#   bash scripts/soak.sh [hours=24] [seed=1]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
hours="${1:-24}"
seed="${2:-1}"
build="${BUILD_DIR:-$root/build}"
[ -f "$build/CMakeCache.txt" ] || cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DNANFSMC_BUILD_TESTS=ON >/dev/null
cmake --build "$build" -j 2 --target soak
out="$build/soak"
mkdir -p "$out"
"$build/tests/soak" "$hours" "$out/soak.csv" "$seed"
py="$root/.venv/bin/python"
[ -x "$py" ] || py=python3
"$py" scripts/soak_plot.py "$out/soak.csv" "$out/soak.png"
