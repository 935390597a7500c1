#!/usr/bin/env bash
# Runs a pipeline fragment with an overall progress line per step
# (docs/design.md section 2.3):
#   [demo 3/17, 01:02 elapsed, ETA 04:40] grow 24 -> 26 GW (Hi 2.48 mm)
#   scripts/pipeline.sh pipelines/demo.mk [make arguments...]
# It counts the steps make will run (make -n: the recipes calling
# scripts/progress.sh, only those whose targets are out of date), then runs
# make with FOLDKIT_PROGRESS pointing at a folder holding the total, the start
# time and the count so far; scripts/progress.sh prints each line. The ETA
# is by step count: the mean time of the steps started so far times the steps
# left (steps differ in cost, so it settles as the run goes).
set -euo pipefail
mk=${1:?usage: pipeline.sh MAKEFILE [make arguments...]}
shift
make=${MAKE:-make}
name=$(basename "$mk" .mk)
total=$("$make" --no-print-directory -n -f "$mk" "$@" 2>/dev/null | grep -c 'scripts/progress\.sh step ' || true)
dir=$(mktemp -d "${TMPDIR:-/tmp}/foldkit-progress.XXXXXX")
trap 'rm -rf "$dir"' EXIT
echo "$total" >"$dir/total"
date +%s >"$dir/start"
echo 0 >"$dir/count"
echo "[$name] $total steps to run"
rc=0
FOLDKIT_PROGRESS=$dir "$make" --no-print-directory -f "$mk" "$@" || rc=$?
elapsed=$(($(date +%s) - $(cat "$dir/start")))
printf '[%s %s/%s] %s in %02d:%02d\n' "$name" "$(cat "$dir/count")" "$total" \
  "$([ $rc -eq 0 ] && echo done || echo "failed (exit $rc)")" $((elapsed / 60)) $((elapsed % 60))
exit $rc
