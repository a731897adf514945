#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Builds the libFuzzer harness tests/fuzz/fuzz_step.cpp with clang++ (ASan + UBSan) and runs it
# for a bounded time on a copy of the committed seed corpus tests/fuzz/corpus.
#   bash scripts/fuzz.sh [seconds=60]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
secs="${1:-60}"
out="${FUZZ_BUILD_DIR:-$root/build-fuzz}"
mkdir -p "$out"
cxx="${CLANGXX:-clang++}"
eigen="$(pkg-config --cflags-only-I eigen3 2>/dev/null | sed -e 's/-I//' -e 's/[[:space:]]*$//' || true)"
[ -n "$eigen" ] || eigen=/usr/include/eigen3
"$cxx" -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all \
  -Iinclude -isystem "$eigen" tests/fuzz/fuzz_step.cpp -o "$out/fuzz_step"
work="$out/corpus"
rm -rf "$work"
mkdir -p "$work"
"$out/fuzz_step" -max_total_time="$secs" -print_final_stats=1 -artifact_prefix="$out/" "$work" tests/fuzz/corpus 2>&1 |
  tee "$out/fuzz.log" | grep -E "^(stat::|==|SUMMARY|Done)" || true
grep -q "^Done" "$out/fuzz.log"
