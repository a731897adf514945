#!/usr/bin/env bash
# The whole test suite: C++ (GoogleTest via ctest, including the install/find_package consumer)
# and Python (pytest on the package installed from this tree with pip, which builds the module;
# so the CMake build here leaves NANFSMC_BUILD_PYTHON off), then the C++ suite under ASan + UBSan
# (scripts/sanitize.sh) and the libFuzzer harness (scripts/fuzz.sh). Installs what it lacks.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
bash scripts/setup.sh
py="$root/.venv/bin/python"
build="${BUILD_DIR:-$root/build}"

cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DNANFSMC_BUILD_TESTS=ON -DNANFSMC_BUILD_EXAMPLES=ON -DNANFSMC_BUILD_BENCHMARKS=ON \
  -DNANFSMC_BUILD_PYTHON=OFF \
  -DNANFSMC_PYTHON="$py" >/dev/null
cmake --build "$build" -j 2

have_python=0
if [ -f pyproject.toml ]; then
  have_python=1
  echo "test: pip install . (builds the pybind11 module with scikit-build-core; skipped when the sources are unchanged)"
  bash scripts/install_package.sh
fi

status=0
ctest --test-dir "$build" -j 2 --output-on-failure -LE python || status=1
# Reliability: the C++ suite under ASan + UBSan (own build dir), then the libFuzzer harness for a
# bounded time (NANFSMC_FUZZ_SECONDS, default 60). NANFSMC_SKIP_SANITIZERS=1 skips both.
if [ "${NANFSMC_SKIP_SANITIZERS:-0}" != 1 ]; then
  bash scripts/sanitize.sh || status=1
  bash scripts/fuzz.sh "${NANFSMC_FUZZ_SECONDS:-60}" || status=1
fi
if [ $have_python -eq 1 ]; then
  export NANFSMC_CPP_REPRODUCTION="$build/examples/02_paper_reproduction"
  "$py" -m pytest -q tests/python || status=1
fi
exit $status
