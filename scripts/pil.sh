#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Processor-in-the-loop over the full benchmark 2 (Sec. IV.B, 800 s = 80 000 samples at 100 Hz) on the
# calibrated rig: the Cortex-M4F application (firmware/app/) under qemu-system-arm against the
# desktop run of the same controller; prints the comparison and the instructions per step, writes
# build/pil/benchmark2.csv and plots PIL against desktop in build/pil/benchmark2.png (a few minutes:
# each sample is a round trip through QEMU's serial link).
#   bash scripts/pil.sh [--samples N] [--icount-shift N]   (more options: build/tests/pil_host --help)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
build="${BUILD_DIR:-$root/build}"
for tool in arm-none-eabi-g++ qemu-system-arm; do
  command -v "$tool" >/dev/null 2>&1 || { echo "pil: $tool not found (bash scripts/setup.sh test installs it)"; exit 2; }
done
[ -f "$build/CMakeCache.txt" ] || cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DNANFSMC_BUILD_TESTS=ON >/dev/null
cmake --build "$build" -j 2 --target pil_host pil_firmware
out="$build/pil"
mkdir -p "$out"
"$build/tests/pil_host" --qemu "$(command -v qemu-system-arm)" --elf "$out/pil_app.elf" --scenario benchmark2 \
  --csv "$out/benchmark2.csv" "$@"
py="$root/.venv/bin/python"
[ -x "$py" ] || py=python3
"$py" scripts/pil_plot.py "$out/benchmark2.csv" "$out/benchmark2.png"
