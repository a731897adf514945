# SPDX-License-Identifier: BSD-3-Clause
# Sourced by the top-level scripts: run a named stage with an announcement and its wall time, and
# print every stage's time at the end (stage_summary), so the cost of each part is visible.
#   stage NAME "what it does" CMD...       a failure stops the script with a message naming the stage
#   stage_soft NAME "what it does" CMD...  a failure is reported and returned (the caller goes on)
_stage_names=() _stage_times=() _stage_results=()
_stage_run() {
  local hard="$1" name="$2" what="$3" t0 rc=0
  shift 3
  echo "==> [$name] $what"
  t0=$(date +%s)
  "$@" || rc=$?
  _stage_names+=("$name"); _stage_times+=($(( $(date +%s) - t0 ))); _stage_results+=("$([ $rc -eq 0 ] && echo ok || echo "FAILED (exit $rc)")")
  if [ $rc -ne 0 ]; then
    echo "==> [$name] FAILED: \`$*\` exited with code $rc" >&2
    if [ "$hard" = 1 ]; then stage_summary >&2; exit $rc; fi
  fi
  return $rc
}
stage() { _stage_run 1 "$@"; }
stage_soft() { _stage_run 0 "$@"; }
stage_summary() {
  local i total=0
  echo "==> wall time per stage:"
  for i in "${!_stage_names[@]}"; do
    printf '    %-12s %5d s  %s\n' "${_stage_names[$i]}" "${_stage_times[$i]}" "${_stage_results[$i]}"
    total=$(( total + _stage_times[i] ))
  done
  printf '    %-12s %5d s\n' total "$total"
}
