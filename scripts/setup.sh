#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Installs what one purpose needs, if it is missing; can be run again (a second run installs nothing).
#
#   bash scripts/setup.sh [main] [test] [docs]      (no argument: main)
#
#   main  the paper reproduction: g++, CMake, Ninja, Eigen 3.4, Python venv + headers; .venv with
#         python/requirements-main.txt (the module's build: pybind11, scikit-build-core; the
#         figures: numpy, matplotlib, tqdm)
#   test  main + GoogleTest, Google Benchmark, CLI11, clang and its sanitizer/fuzzer runtimes,
#         the Cortex-M4F toolchain (gcc-arm-none-eabi, newlib) and QEMU (without recommends: the
#         toolchain alone is large); .venv with python/requirements-dev.txt (extras, test and stub tools)
#   docs  main + Doxygen and Chromium (the docs' browser test); .venv with python/requirements-docs.txt
#
# Every step says what it does before it does it; a failing step stops setup with a message that
# names the step, the command and its exit code. Debian packages are found missing by listing the
# whole dpkg database (dpkg-query -W with no package names exits 0), never by a command whose
# non-zero exit is the normal case.
set -Eeuo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

step="start"
trap 'rc=$?; echo "setup: FAILED in step \"$step\": \`$BASH_COMMAND\` exited with code $rc" >&2; exit $rc' ERR
say() { echo "setup: $*"; }

purposes=("$@")
[ ${#purposes[@]} -gt 0 ] || purposes=(main)
want_test=0 want_docs=0
for p in "${purposes[@]}"; do
  case "$p" in
    main) ;;
    test) want_test=1 ;;
    docs) want_docs=1 ;;
    *) echo "setup: unknown purpose '$p' (expected main, test or docs)" >&2; exit 2 ;;
  esac
done

# --- Debian packages -------------------------------------------------------------------------
debs=(g++ cmake ninja-build libeigen3-dev python3-venv python3-dev)
debs_norec=()
if [ $want_test -eq 1 ]; then
  debs+=(libgtest-dev libbenchmark-dev libcli11-dev clang libclang-rt-14-dev)
  debs_norec+=(gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib qemu-system-arm)
fi
if [ $want_docs -eq 1 ]; then
  debs+=(doxygen)
  debs_norec+=(chromium)
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "setup: not root and no sudo: cannot install Debian packages" >&2; exit 1; }
  sudo="sudo"
fi

step="find missing Debian packages"
command -v dpkg-query >/dev/null || { echo "setup: dpkg-query not found: this setup needs Debian or Ubuntu" >&2; exit 1; }
# every installed package of the database, once ("ii" = wanted and installed)
installed=" $(dpkg-query -W -f='${db:Status-Abbrev} ${Package}\n' | awk '$1 == "ii" {printf "%s ", $2}') "
missing_of() {  # prints the packages of "$@" that are not installed
  local p
  for p in "$@"; do [[ "$installed" == *" $p "* ]] || printf '%s\n' "$p"; done
}
mapfile -t missing < <(missing_of "${debs[@]}")
mapfile -t missing_norec < <(missing_of ${debs_norec[@]+"${debs_norec[@]}"})

if [ ${#missing[@]} -gt 0 ] || [ ${#missing_norec[@]} -gt 0 ]; then
  step="apt-get update"
  say "updating the Debian package lists (apt-get update; about 10-30 s)"
  DEBIAN_FRONTEND=noninteractive $sudo apt-get update
  apt_install() {  # apt_install <options...> -- <packages...>
    local opts=()
    while [ "$1" != "--" ]; do opts+=("$1"); shift; done
    shift
    step="apt-get install $*"
    say "installing Debian packages: $* (about 1-3 min on a fresh machine)"
    if ! DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y ${opts[@]+"${opts[@]}"} "$@"; then
      echo "setup: FAILED to install the Debian packages: $* (apt-get install exited non-zero; see its output above)" >&2
      exit 1
    fi
  }
  [ ${#missing[@]} -eq 0 ] || apt_install -- "${missing[@]}"
  [ ${#missing_norec[@]} -eq 0 ] || apt_install --no-install-recommends -- "${missing_norec[@]}"
else
  say "Debian packages: all present (${debs[*]}${debs_norec[*]+ ${debs_norec[*]}})"
fi

# --- the Python virtual environment ----------------------------------------------------------
py="${PYTHON:-python3}"
venv="$root/.venv"
if [ ! -x "$venv/bin/python" ]; then
  step="create $venv"
  say "creating the Python virtual environment $venv with $py (a few seconds)"
  "$py" -m venv "$venv"
fi
reqs=("$root/python/requirements-main.txt")
[ $want_test -eq 0 ] || reqs+=("$root/python/requirements-dev.txt")
[ $want_docs -eq 0 ] || reqs+=("$root/python/requirements-docs.txt")
for req in "${reqs[@]}"; do
  stamp="$venv/.nanfsmc-$(basename "$req" .txt)"
  if [ -f "$stamp" ] && cmp -s "$req" "$stamp"; then
    say "Python packages of $(basename "$req"): installed"
    continue
  fi
  step="pip install -r $(basename "$req")"
  say "installing the Python packages of python/$(basename "$req") into .venv (about 1-2 min on a fresh machine)"
  "$venv/bin/python" -m pip install --progress-bar off --upgrade pip
  "$venv/bin/python" -m pip install --progress-bar off -r "$req"
  cp "$req" "$stamp"
done
step="done"
say "ready for: ${purposes[*]}"
