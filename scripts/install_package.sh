#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Installs the Python package of this tree into .venv (`pip install --no-build-isolation .`; the
# CMake build is kept in build-py/, so a changed tree recompiles only what changed), and skips pip
# altogether when the package's inputs are the ones last installed: a SHA-256 over the content and
# names of every file under CMakeLists.txt, pyproject.toml, README.md, cmake/, include/, src/,
# studies/ and python/ (tracked or untracked, not ignored), stored in .venv/.nanfsmc-installed
# after a successful install, with the installed dist-info still present. Even an unchanged
# `pip install .` reconfigures CMake, repacks and reinstalls the wheel (seconds); the check takes
# milliseconds. Outside a git checkout, or with NANFSMC_FORCE_INSTALL=1, pip always runs.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
py="$root/.venv/bin/python"
stamp="$root/.venv/.nanfsmc-installed"
inputs=(CMakeLists.txt pyproject.toml README.md cmake include src studies python)

tree_hash() {
  git -C "$root" rev-parse --is-inside-work-tree >/dev/null 2>&1 || return 0
  # a file deleted from the work tree but still in the index is simply missing from the sum
  { (cd "$root" && git ls-files -z -co --exclude-standard -- "${inputs[@]}" | xargs -0 sha256sum 2>/dev/null) || true; } \
    | sha256sum | cut -d' ' -f1
}

hash="$(tree_hash)"
if [ "${NANFSMC_FORCE_INSTALL:-0}" != 1 ] && [ -n "$hash" ] && [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$hash" ] &&
   compgen -G "$root/.venv/lib/python*/site-packages/nanfsmc-*.dist-info" >/dev/null; then
  echo "install: nanfsmc in .venv is built from these sources (unchanged since the last install): pip skipped"
  exit 0
fi
rm -f "$stamp"
echo "install: pip install . into .venv (compiles the module with CMake; its output follows)"
"$py" -m pip install -v --progress-bar off --no-build-isolation "$root"
if [ -n "$hash" ]; then echo "$hash" >"$stamp"; fi
