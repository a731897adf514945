#!/usr/bin/env bash
# Installs what the build and the tests need, if it is missing, and can be run again:
#  - Debian packages (compilers, CMake, Ninja, Eigen 3.4, GoogleTest, Google Benchmark, CLI11, Python venv,
#    clang with its sanitizer/fuzzer runtimes for the libFuzzer harness and the clang++ strict-warnings check)
#  - the Cortex-M4F firmware check (scripts/firmware_size.sh): gcc-arm-none-eabi, newlib, and QEMU
#    to count instructions (without recommends: the toolchain alone is large)
#  - a Python virtual environment .venv with the pinned-by-name Python packages
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

debs=(g++ cmake ninja-build libeigen3-dev libgtest-dev libbenchmark-dev libcli11-dev python3-venv python3-dev
      clang libclang-rt-14-dev)
fw_debs=(gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib qemu-system-arm)
sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
updated=0
install_missing() {  # install_missing <apt options...> -- <packages...>
  local opts=() missing=()
  while [ "$1" != "--" ]; do opts+=("$1"); shift; done
  shift
  # one dpkg-query for the whole list (a no-op run then costs one process, not one per package)
  local have
  have=" $(dpkg-query -W -f='${Package} ${db:Status-Abbrev}\n' "$@" 2>/dev/null | awk '$2 == "ii" {printf "%s ", $1}')"
  for p in "$@"; do
    [[ "$have" == *" $p "* ]] || missing+=("$p")
  done
  [ ${#missing[@]} -gt 0 ] || return 0
  echo "setup: installing Debian packages: ${missing[*]}"
  if [ $updated -eq 0 ]; then $sudo apt-get update -qq; updated=1; fi
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${opts[@]}" "${missing[@]}"
}
install_missing -- "${debs[@]}"
install_missing --no-install-recommends -- "${fw_debs[@]}"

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
