#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The Python distributions, for users without a compiler:
#
#   bash scripts/build_dist.sh [--no-check] [--no-build]
#
#  1. the sdist and, built from it, the binary wheel (python -m build; the wheel's compile proves the
#     sdist holds everything the build needs);
#  2. the wheel repaired by auditwheel into a manylinux wheel that bundles the shared libraries it
#     links (auditwheel picks the oldest manylinux policy the binary satisfies);
#  3. unless --no-check: the sdist unpacked into a temporary folder, the repaired wheel installed
#     with the test packages into a temporary venv, and the Python tests run from the unpacked
#     sdist's own tree (so nothing they need is missing from it).
# --no-build repairs and checks the sdist and wheel already in dist/raw (from an earlier run).
# Writes dist/nanfsmc-<version>.tar.gz and dist/nanfsmc-<version>-<tags>.manylinux*.whl.
# Installs what it needs (scripts/setup.sh main, then build, auditwheel and patchelf into .venv).
set -Eeuo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
check=1 build=1
for a in "$@"; do
  case "$a" in
    --no-check) check=0 ;;
    --no-build) build=0 ;;
    *) echo "usage: bash scripts/build_dist.sh [--no-check] [--no-build]" >&2; exit 2 ;;
  esac
done
# shellcheck source=scripts/stages.sh
source scripts/stages.sh
stage setup "Debian packages and .venv for the build (scripts/setup.sh main)" bash scripts/setup.sh main
py="$root/.venv/bin/python"
export PATH="$root/.venv/bin:$PATH"  # auditwheel runs the patchelf that pip installs there
stage tools "build, auditwheel, patchelf into .venv" \
  "$py" -m pip install --progress-bar off "build>=1.0" "auditwheel>=6.0" "patchelf>=0.17"

if [ $build -eq 1 ]; then
  rm -rf dist/raw
  mkdir -p dist/raw
  # --no-isolation: the build dependencies are those of .venv (scripts/setup.sh); the wheel is
  # compiled from the unpacked sdist's tree, not from the incremental build-py/ of this checkout
  stage build "sdist, then the wheel from the sdist (compiles the module: a few minutes)" \
    "$py" -m build --no-isolation --outdir dist/raw .
fi
sdist="$(ls dist/raw/nanfsmc-*.tar.gz)"
wheel="$(ls dist/raw/nanfsmc-*.whl)"
rm -f dist/nanfsmc-*
stage repair "auditwheel repair $(basename "$wheel")" \
  "$py" -m auditwheel repair --wheel-dir dist "$wheel"
cp "$sdist" dist/
repaired="$(ls dist/nanfsmc-*manylinux*.whl)"
echo "build_dist: $(basename "$sdist") and $(basename "$repaired") in dist/"
"$py" -m auditwheel show "$repaired"

if [ $check -eq 1 ]; then
  tmp="$(mktemp -d)"
  trap 'rm -rf "$tmp"' EXIT
  tar -C "$tmp" -xzf "$sdist"
  tree="$(ls -d "$tmp"/nanfsmc-*)"
  stage venv "a clean venv with the repaired wheel and the test packages" \
    bash -c "'$py' -m venv '$tmp/venv' && '$tmp/venv/bin/python' -m pip install --progress-bar off '$repaired[plots,studies,control]' -r '$tree/python/requirements-dev.txt'"
  # from the unpacked sdist's folder, with the installed wheel (not the sdist's python/ sources)
  stage pytest "the Python tests from the unpacked sdist against the installed wheel" \
    bash -c "cd '$tree' && '$tmp/venv/bin/python' -m pytest -q -p no:cacheprovider --import-mode=importlib tests/python"
fi
stage_summary
