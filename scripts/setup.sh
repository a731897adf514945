#!/usr/bin/env bash
# Installs what the build and the tests need, if it is missing, and can be run again:
#  - Debian packages (compilers, CMake, Ninja, Eigen 3.4, GoogleTest, Google Benchmark, Python venv,
#    clang with its sanitizer/fuzzer runtimes)
#  - a Python virtual environment .venv with the pinned-by-name Python packages
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

# clang + libclang-rt-14-dev: the libFuzzer harness and the clang++ strict-warnings check
debs=(g++ cmake ninja-build libeigen3-dev libgtest-dev libbenchmark-dev libcli11-dev python3-venv python3-dev
      clang libclang-rt-14-dev)
missing=()
for p in "${debs[@]}"; do
  dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing Debian packages: ${missing[*]}"
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}"
fi

py="${PYTHON:-python3}"
venv="$root/.venv"
if [ ! -x "$venv/bin/python" ]; then
  echo "setup: creating $venv"
  "$py" -m venv "$venv"
fi
stamp="$venv/.nanfsmc-requirements"
reqs="$root/python/requirements-dev.txt"
if [ ! -f "$stamp" ] || ! cmp -s "$reqs" "$stamp"; then
  "$venv/bin/python" -m pip install -q --upgrade pip
  "$venv/bin/python" -m pip install -q -r "$reqs"
  cp "$reqs" "$stamp"
fi
