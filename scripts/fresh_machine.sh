#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The quick start tried on a fresh machine, not assumed:
#
#   bash scripts/fresh_machine.sh reproduce|test|wheel [--reuse-dist]
#
# builds (once; cached as a tarball) a minimal Debian 12 root with debootstrap, clones this checkout's
# committed HEAD into it and runs, as root inside it with chroot:
#   reproduce  bash scripts/reproduce.sh      (the README's main command)
#   test       bash scripts/test.sh           (the README's test command)
#   wheel      the wheel of scripts/build_dist.sh (built here, on the host), installed with pip into a
#              venv on a root that has only python3-venv (no compiler, no CMake, no Eigen), with the
#              extras the examples use (plots, studies, identify: wheels from PyPI), then
#              `python -m nanfsmc paper --quick` and the Python examples
# (wheel --reuse-dist: the wheel already in dist/, from an earlier scripts/build_dist.sh)
# and prints PASS or FAIL with the wall time. The root differs from the host only in what is
# installed: it gets the host's network settings (resolv.conf, hosts, apt sources and apt
# configuration), certificate authorities (/usr/local/share/ca-certificates and the system bundle)
# and pip configuration, as a new machine of the same site would have.
#
# Environment: NANFSMC_FRESH_CACHE (default ~/.cache/nanfsmc) holds the root tarball;
# NANFSMC_FRESH_KEEP=1 keeps the root after the run (its path is printed). Needs root (debootstrap,
# chroot, mount); installs debootstrap on the host if it is missing.
set -Eeuo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
mode="${1:-}"
case "$mode" in
  reproduce|test|wheel) ;;
  *) echo "usage: bash scripts/fresh_machine.sh reproduce|test|wheel" >&2; exit 2 ;;
esac
[ "$(id -u)" -eq 0 ] || { echo "fresh_machine: needs root (debootstrap, chroot, mount)" >&2; exit 1; }
step="start"
trap 'rc=$?; echo "fresh_machine: FAILED in step \"$step\": \`$BASH_COMMAND\` exited with code $rc" >&2; exit $rc' ERR
say() { echo "fresh_machine: $*"; }

suite=bookworm
mirror="$(sed -n 's/^URIs: *\(http[^ ]*\/debian\)$/\1/p' /etc/apt/sources.list.d/debian.sources 2>/dev/null | head -n 1)"
mirror="${mirror:-http://deb.debian.org/debian}"
cache="${NANFSMC_FRESH_CACHE:-$HOME/.cache/nanfsmc}"
tarball="$cache/debian12-minbase.tar"
mkdir -p "$cache"

if ! command -v debootstrap >/dev/null; then
  step="install debootstrap on the host"
  say "installing debootstrap on the host"
  apt-get update
  DEBIAN_FRONTEND=noninteractive apt-get install -y debootstrap
fi

if [ ! -f "$tarball" ]; then
  step="debootstrap"
  say "building a minimal Debian 12 root with debootstrap from $mirror (about 2-4 min, once; cached as $tarball)"
  tmp_root="$(mktemp -d /tmp/nanfsmc-debootstrap.XXXXXX)"
  debootstrap --variant=minbase "$suite" "$tmp_root" "$mirror"
  rm -rf "$tmp_root"/var/cache/apt/archives/*.deb
  tar -C "$tmp_root" -cf "$tarball.part" .
  mv "$tarball.part" "$tarball"
  rm -rf "$tmp_root"
fi

chroot_dir="$(mktemp -d /tmp/nanfsmc-fresh-$mode.XXXXXX)"
mounted=()
cleanup() {
  local m
  for ((i=${#mounted[@]}-1; i>=0; i--)); do umount -l "${mounted[$i]}" 2>/dev/null || true; done
  if [ "${NANFSMC_FRESH_KEEP:-0}" = 1 ]; then say "root kept in $chroot_dir"; else rm -rf "$chroot_dir"; fi
}
trap cleanup EXIT
step="unpack the root"
say "unpacking the root into $chroot_dir"
tar -C "$chroot_dir" -xf "$tarball"

step="copy the site's network, certificate and pip settings"
cp /etc/resolv.conf "$chroot_dir/etc/resolv.conf"
cp /etc/hosts "$chroot_dir/etc/hosts"
[ ! -d /etc/apt/sources.list.d ] || { rm -f "$chroot_dir"/etc/apt/sources.list.d/*; cp /etc/apt/sources.list.d/*.sources "$chroot_dir/etc/apt/sources.list.d/" 2>/dev/null || true; }
[ ! -f /etc/apt/sources.list ] || cp /etc/apt/sources.list "$chroot_dir/etc/apt/sources.list"
[ -f /etc/apt/sources.list ] || rm -f "$chroot_dir/etc/apt/sources.list"
[ ! -d /etc/apt/apt.conf.d ] || cp /etc/apt/apt.conf.d/* "$chroot_dir/etc/apt/apt.conf.d/" 2>/dev/null || true
mkdir -p "$chroot_dir/usr/local/share/ca-certificates" "$chroot_dir/etc/ssl/certs"
cp -r /usr/local/share/ca-certificates/. "$chroot_dir/usr/local/share/ca-certificates/" 2>/dev/null || true
cp /etc/ssl/certs/ca-certificates.crt "$chroot_dir/etc/ssl/certs/ca-certificates.crt"
[ ! -f /etc/pip.conf ] || cp /etc/pip.conf "$chroot_dir/etc/pip.conf"

step="mount /proc, /sys, /dev"
for m in proc sys dev dev/pts dev/shm; do
  mkdir -p "$chroot_dir/$m"
  case "$m" in
    proc) mount -t proc proc "$chroot_dir/proc" ;;
    sys) mount -t sysfs sys "$chroot_dir/sys" ;;
    dev/shm) mount -t tmpfs tmpfs "$chroot_dir/dev/shm" ;;
    *) mount --bind "/$m" "$chroot_dir/$m" ;;
  esac
  mounted+=("$chroot_dir/$m")
done

in_root() {  # run a shell command as root inside the fresh root, with a plain environment
  chroot "$chroot_dir" /usr/bin/env -i HOME=/root PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
    LANG=C.UTF-8 TERM="${TERM:-dumb}" ${CI:+CI=$CI} /bin/bash -c "$1"
}

case "$mode" in
  reproduce|test)
    step="clone the checkout"
    say "cloning $(git -C "$root" rev-parse --short HEAD) of $root into the root's /root/nanfsmc"
    git clone -q --no-hardlinks "$root" "$chroot_dir/root/nanfsmc"
    # a user who cloned the repository has git; nothing else is installed
    step="install git in the root"
    say "installing git in the root (a user who cloned has it)"
    in_root "apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends git >/dev/null"
    cmd="bash scripts/reproduce.sh"
    [ "$mode" = reproduce ] || cmd="bash scripts/test.sh"
    step="$cmd in the fresh root"
    say "running \`$cmd\` in the fresh root"
    t0=$(date +%s)
    rc=0
    in_root "cd /root/nanfsmc && $cmd" || rc=$?
    if [ $rc -eq 0 ] && [ "$mode" = reproduce ]; then
      # the quick start can be run again: the second run installs nothing and rebuilds nothing
      t_first=$(( $(date +%s) - t0 ))
      say "first run passed in $t_first s; running \`$cmd\` again (it must install and rebuild nothing)"
      t_again=$(date +%s)
      in_root "cd /root/nanfsmc && $cmd" >"$chroot_dir/root/again.log" 2>&1 || rc=$?
      grep -E '^(setup|install):' "$chroot_dir/root/again.log" || true
      if [ $rc -eq 0 ] && grep -qE 'installing|compiles the module' "$chroot_dir/root/again.log"; then
        say "the second run installed or rebuilt something"; rc=1
      fi
      say "second run: exit $rc in $(( $(date +%s) - t_again )) s"
    fi
    ;;
  wheel)
    step="build the wheel on the host"
    if [ "${2:-}" = --reuse-dist ] && compgen -G "$root/dist/nanfsmc-*manylinux*.whl" >/dev/null; then
      say "using the wheel already in dist/ (--reuse-dist)"
    else
      say "building the sdist and the wheel on the host (scripts/build_dist.sh)"
      bash "$root/scripts/build_dist.sh"
    fi
    wheel="$(ls -t "$root"/dist/nanfsmc-*manylinux*.whl | head -n 1)"
    mkdir -p "$chroot_dir/root/dist" "$chroot_dir/root/examples"
    cp "$wheel" "$chroot_dir/root/dist/"
    cp "$root"/examples/*.py "$chroot_dir/root/examples/"
    step="pip install the wheel in the fresh root"
    say "installing $(basename "$wheel") in the fresh root (only python3-venv from Debian; no compiler, CMake or Eigen)"
    t0=$(date +%s)
    rc=0
    in_root "set -e
      apt-get update
      DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends python3-venv
      for tool in cc gcc g++ c++ cmake; do if command -v \$tool >/dev/null; then echo \"fresh_machine: \$tool is on this root\" >&2; exit 1; fi; done
      test ! -e /usr/include/eigen3 || { echo 'fresh_machine: Eigen is on this root' >&2; exit 1; }
      python3 -m venv /root/venv
      /root/venv/bin/pip install --progress-bar off \"/root/dist/$(basename "$wheel")[plots,studies,identify]\"
      cd /root
      /root/venv/bin/python -m nanfsmc paper --quick --out /root/quick
      for ex in examples/*.py; do echo \"fresh_machine: running \$ex\"; /root/venv/bin/python \"\$ex\"; done" || rc=$?
    ;;
esac
t1=$(date +%s)
if [ $rc -eq 0 ]; then
  say "PASS: $mode on a fresh Debian 12 root in $((t1 - t0)) s${t_first:+ (first run $t_first s)}"
else
  say "FAIL: $mode on a fresh Debian 12 root (exit $rc) after $((t1 - t0)) s"
fi
exit $rc
