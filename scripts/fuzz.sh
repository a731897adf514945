#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Builds the libFuzzer harnesses with clang++ (ASan + UBSan) and runs each for a bounded time:
# tests/fuzz/fuzz_step.cpp (the controllers' configure and step) on a copy of the committed seed
# corpus tests/fuzz/corpus, then tests/fuzz/fuzz_fmu.cpp and tests/fuzz/fuzz_fmu3.cpp (the FMU's
# FMI 2.0 and FMI 3.0 C API, fmu/src/fmu.cpp) for a third of that time each (at least 10 s) from
# an empty corpus.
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

# The FMU's C API: fmu/src/fmu.cpp compiled into the harness with the field tables (studies).
secs_fmu=$(( secs / 3 > 10 ? secs / 3 : 10 ))
"$cxx" -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all \
  -Iinclude -Istudies/include -Itests/fuzz/fmu -Ifmu/src -isystem fmu/third_party/fmi2 -isystem "$eigen" \
  tests/fuzz/fuzz_fmu.cpp studies/src/params.cpp -o "$out/fuzz_fmu"
work_fmu="$out/corpus_fmu"
rm -rf "$work_fmu"
mkdir -p "$work_fmu"
"$out/fuzz_fmu" -max_total_time="$secs_fmu" -print_final_stats=1 -artifact_prefix="$out/fmu-" "$work_fmu" 2>&1 |
  tee "$out/fuzz_fmu.log" | grep -E "^(stat::|==|SUMMARY|Done)" || true
grep -q "^Done" "$out/fuzz_fmu.log"

# The same FMU built for FMI 3.0 (tests/fuzz/fmu3/fmu_config.hpp), its C API.
"$cxx" -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all \
  -Iinclude -Istudies/include -Itests/fuzz/fmu3 -Ifmu/src -isystem fmu/third_party/fmi3 -isystem "$eigen" \
  tests/fuzz/fuzz_fmu3.cpp studies/src/params.cpp -o "$out/fuzz_fmu3"
work_fmu3="$out/corpus_fmu3"
rm -rf "$work_fmu3"
mkdir -p "$work_fmu3"
"$out/fuzz_fmu3" -max_total_time="$secs_fmu" -print_final_stats=1 -artifact_prefix="$out/fmu3-" "$work_fmu3" 2>&1 |
  tee "$out/fuzz_fmu3.log" | grep -E "^(stat::|==|SUMMARY|Done)" || true
grep -q "^Done" "$out/fuzz_fmu3.log"
