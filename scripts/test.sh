#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The whole test suite: C++ (GoogleTest via ctest, including the install/find_package consumer)
# and Python (pytest on the package installed from this tree with pip, which builds the module;
# so the CMake build here leaves NANFSMC_BUILD_PYTHON off), then the C++ suite under ASan + UBSan
# (scripts/sanitize.sh), the libFuzzer harness (scripts/fuzz.sh) and the documentation site
# (scripts/docs.sh). Installs what it lacks (scripts/setup.sh test docs) and ends with the wall time
# of each stage.
set -Eeuo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
# shellcheck source=scripts/stages.sh
source scripts/stages.sh

stage setup "Debian packages and .venv (first run on a fresh machine: about 6 min)" \
  bash scripts/setup.sh test docs
py="$root/.venv/bin/python"
build="${BUILD_DIR:-$root/build}"

stage configure "CMake configure of $build" \
  cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DNANFSMC_BUILD_TESTS=ON -DNANFSMC_BUILD_EXAMPLES=ON -DNANFSMC_BUILD_BENCHMARKS=ON \
  -DNANFSMC_BUILD_PYTHON=OFF -DNANFSMC_PYTHON="$py"
stage build "C++ tests, examples, benchmarks and FMUs (first build: about 6 min on 2 cores)" \
  cmake --build "$build" -j 2
stage module "pip install . (builds the pybind11 module, about 3 min the first time; skipped when unchanged)" \
  bash scripts/install_package.sh

status=0
stage_soft ctest "the C++ suite (ctest, without the Python-labelled tests)" \
  ctest --test-dir "$build" -j 2 --output-on-failure -LE python || status=1
# Reliability: the C++ suite under ASan + UBSan (own build dir), then the libFuzzer harness for a
# bounded time (NANFSMC_FUZZ_SECONDS, default 60). NANFSMC_SKIP_SANITIZERS=1 skips both.
if [ "${NANFSMC_SKIP_SANITIZERS:-0}" != 1 ]; then
  stage_soft sanitizers "the C++ suite under ASan + UBSan (own build; about 8 min)" \
    bash scripts/sanitize.sh || status=1
  stage_soft fuzz "the libFuzzer harness for ${NANFSMC_FUZZ_SECONDS:-60} s" \
    bash scripts/fuzz.sh "${NANFSMC_FUZZ_SECONDS:-60}" || status=1
fi
stage_soft docs "the documentation site: Doxygen, Sphinx (-W), doctests, internal links, headless Chromium" \
  bash scripts/docs.sh || status=1
export NANFSMC_CPP_REPRODUCTION="$build/examples/02_paper_reproduction"
export NANFSMC_FMU_DIR="$build/fmu"  # the controller FMUs of the C++ build (tests/python/test_fmu.py)
stage_soft pytest "the Python suite (pytest)" \
  "$py" -m pytest -q --durations=15 tests/python || status=1
stage_summary
exit $status
