#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The logic of scripts/setup.sh, tested without touching the machine: fake dpkg-query, apt-get, sudo
# and python3 come first on PATH and record what they are asked; setup.sh runs on a copy of the
# tree in a temporary folder.
#
#   bash tests/scripts/test_setup.sh [path/to/setup.sh]      (default: the tree's scripts/setup.sh)
#
# Checks: the packages reported missing are installed with one `apt-get install` naming exactly
# them, after one `apt-get update`; nothing is installed and nothing updated when all are present; a
# failing apt-get stops setup with a non-zero exit and a message naming the packages; a second run
# is a no-op; the main purpose installs none of the test-only packages; an unknown purpose is refused.
# The fake dpkg-query behaves as the real one: asked for named packages, it exits 1 when one of them
# is not installed.
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
setup="${1:-$here/../../scripts/setup.sh}"
setup="$(cd "$(dirname "$setup")" && pwd)/$(basename "$setup")"
tree_root="$(cd "$(dirname "$setup")/.." && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fails=0 passes=0

# --- the fakes ------------------------------------------------------------------------------------
fake="$work/bin"
mkdir -p "$fake"
cat >"$fake/dpkg-query" <<'EOF'
#!/usr/bin/env bash
# Fake dpkg-query -W [-f=FORMAT] [PACKAGE...] over the list in $FAKE_INSTALLED (one name a line).
fmt='${Package}\t${Version}\n'
args=()
for a in "$@"; do
  case "$a" in
    -W|--show) ;;
    -f=*|--showformat=*) fmt="${a#*=}" ;;
    *) args+=("$a") ;;
  esac
done
echo "dpkg-query $*" >>"$FAKE_LOG"
line() {  # line NAME STATUS
  local s="$fmt"
  s="${s//'${Package}'/$1}"; s="${s//'${db:Status-Abbrev}'/$2}"; s="${s//'${Version}'/1.0}"
  printf "${s//%/%%}"
}
if [ ${#args[@]} -eq 0 ]; then
  while read -r p; do [ -z "$p" ] || line "$p" "ii "; done <"$FAKE_INSTALLED"
  line some-removed-package "rc "
  exit 0
fi
rc=0
for p in "${args[@]}"; do
  if grep -qx "$p" "$FAKE_INSTALLED"; then line "$p" "ii "; else echo "dpkg-query: no packages found matching $p" >&2; rc=1; fi
done
exit $rc
EOF
cat >"$fake/apt-get" <<'EOF'
#!/usr/bin/env bash
echo "apt-get $*" >>"$FAKE_LOG"
[ "${FAKE_APT_FAIL:-0}" = 1 ] && [ "${1:-}" != update ] && { echo "E: Unable to locate package" >&2; exit 100; }
if [ "$1" = install ]; then
  for a in "$@"; do case "$a" in install|-*) ;; *) echo "$a" >>"$FAKE_INSTALLED" ;; esac; done
fi
exit 0
EOF
cat >"$fake/sudo" <<'EOF'
#!/usr/bin/env bash
echo "sudo $*" >>"$FAKE_LOG"
exec "$@"
EOF
# python3 -m venv DIR makes DIR/bin/python, a fake that records its pip calls
cat >"$fake/python3" <<'EOF'
#!/usr/bin/env bash
if [ "$1" = -m ] && [ "$2" = venv ]; then
  mkdir -p "$3/bin"
  printf '#!/usr/bin/env bash\necho "venv-python $*" >>"$FAKE_LOG"\n' >"$3/bin/python"
  chmod +x "$3/bin/python"
  echo "python3 -m venv $3" >>"$FAKE_LOG"
  exit 0
fi
exit 1
EOF
chmod +x "$fake"/*

# a copy of the tree's setup and requirement files; setup.sh makes .venv beside them
tree="$work/tree"
mkdir -p "$tree/scripts" "$tree/python"
cp "$setup" "$tree/scripts/setup.sh"
cp "$tree_root"/python/requirements-*.txt "$tree/python/" 2>/dev/null || true

export FAKE_LOG="$work/log" FAKE_INSTALLED="$work/installed"
export PATH="$fake:$PATH" PYTHON="$fake/python3"

run_setup() {  # run_setup [purposes...]: output in $work/out, exit code in $rc
  : >"$FAKE_LOG"
  rc=0
  bash "$tree/scripts/setup.sh" "$@" >"$work/out" 2>&1 || rc=$?
}
check() {  # check "what" CONDITION...
  local what="$1"; shift
  if "$@"; then passes=$((passes + 1)); echo "ok   $what"
  else fails=$((fails + 1)); echo "FAIL $what"; echo "  --- setup output:"; sed 's/^/  | /' "$work/out"
       echo "  --- calls:"; sed 's/^/  | /' "$FAKE_LOG"; fi
}
count() { grep -c -- "$1" "$FAKE_LOG" || true; }
installs() { grep -E '^apt-get install' "$FAKE_LOG" | sed 's/^apt-get install //' | tr ' ' '\n' | grep -v '^-' | grep -v '^$' | sort | tr '\n' ' '; }
sorted() { printf '%s\n' "$@" | sort | tr '\n' ' '; }

main_debs=(g++ cmake ninja-build libeigen3-dev python3-venv python3-dev)
test_only=(libgtest-dev libbenchmark-dev libcli11-dev clang libclang-rt-14-dev gcc-arm-none-eabi qemu-system-arm)

# 1. two of the main packages missing: one update, one install naming exactly them
printf '%s\n' g++ ninja-build python3-venv python3-dev >"$FAKE_INSTALLED"
run_setup main
check "missing packages: setup exits 0" [ "$rc" -eq 0 ]
check "missing packages: one apt-get update" [ "$(count '^apt-get update')" -eq 1 ]
check "missing packages: one apt-get install" [ "$(count '^apt-get install')" -eq 1 ]
check "missing packages: the install names exactly cmake and libeigen3-dev" [ "$(installs)" = "$(sorted cmake libeigen3-dev)" ]
check "missing packages: the main job installs no test-only package" \
  bash -c "! grep -qwE '$(IFS='|'; echo "${test_only[*]}")' '$FAKE_LOG'"
check "missing packages: the venv is created and the main requirements installed" \
  bash -c "grep -q 'python3 -m venv' '$FAKE_LOG' && grep -q 'venv-python -m pip install.*requirements-main.txt' '$FAKE_LOG'"
check "missing packages: setup says what it installs" grep -q "installing Debian packages: cmake libeigen3-dev" "$work/out"

# 2. a second run: nothing installed, no update, no pip
run_setup main
check "second run: exits 0" [ "$rc" -eq 0 ]
check "second run: no apt-get at all" [ "$(count '^apt-get')" -eq 0 ]
check "second run: no pip" [ "$(count 'pip install')" -eq 0 ]

# 3. everything present (main + test): no update, no install
printf '%s\n' "${main_debs[@]}" libgtest-dev libbenchmark-dev libcli11-dev clang libclang-rt-14-dev \
  gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib qemu-system-arm >"$FAKE_INSTALLED"
rm -rf "$tree/.venv"
run_setup test
check "all present: exits 0" [ "$rc" -eq 0 ]
check "all present: no apt-get update" [ "$(count '^apt-get update')" -eq 0 ]
check "all present: no apt-get install" [ "$(count '^apt-get install')" -eq 0 ]
check "test purpose: the dev requirements are installed too" grep -q 'requirements-dev.txt' "$FAKE_LOG"

# 4. the test purpose with its packages missing: one update; each install names only missing ones
printf '%s\n' "${main_debs[@]}" clang >"$FAKE_INSTALLED"
run_setup test
check "test purpose: one apt-get update" [ "$(count '^apt-get update')" -eq 1 ]
check "test purpose: the installs name exactly the missing packages" \
  [ "$(installs)" = "$(sorted libgtest-dev libbenchmark-dev libcli11-dev libclang-rt-14-dev gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib qemu-system-arm)" ]

# 5. a failing apt-get: non-zero exit and a message naming the packages
printf '%s\n' g++ ninja-build python3-venv python3-dev >"$FAKE_INSTALLED"
FAKE_APT_FAIL=1 run_setup main
check "failing apt-get: setup exits non-zero" [ "$rc" -ne 0 ]
check "failing apt-get: the message names the packages" grep -qE "FAILED.*cmake libeigen3-dev" "$work/out"

# 6. not root: apt-get goes through sudo (only testable when this test runs as root, the fake sudo
# is then not needed; as a non-root user the real id is non-zero and sudo is used)
if [ "$(id -u)" -ne 0 ]; then
  printf '%s\n' g++ ninja-build python3-venv python3-dev >"$FAKE_INSTALLED"
  run_setup main
  check "not root: apt-get through sudo" [ "$(count '^sudo apt-get install')" -eq 1 ]
fi

# 7. an unknown purpose is refused with its name
run_setup mian
check "unknown purpose: refused" [ "$rc" -ne 0 ]
check "unknown purpose: named" grep -q "mian" "$work/out"

echo "$passes passed, $fails failed"
[ "$fails" -eq 0 ]
