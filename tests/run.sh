#!/usr/bin/env bash
# Runs every unit-test binary (GoogleTest) and every command-line test script
# (tests/cli/*.sh: golden and failure tests), then prints one closing line
# "total: N passed, N failed, N skipped". Exit status 1 when anything failed.
# A script exits 0 for pass, 77 for skip (data absent), anything else for fail.
set -u
BUILD=${BUILD:-build}
root=$(cd "$(dirname "$0")/.." && pwd)
export FOLDKIT_BIN="$root/$BUILD/bin"
export FOLDKIT_SHARED="${FOLDKIT_SHARED:-$root/../shared}"
logdir="$root/$BUILD/test-logs"
rm -rf "$logdir"; mkdir -p "$logdir"
pass=0 fail=0 skip=0
failed=()

for t in "$root/$BUILD"/unit/*; do
  [ -x "$t" ] || continue
  name=$(basename "$t")
  log="$logdir/$name.log"
  "$t" --gtest_color=no >"$log" 2>&1
  rc=$?
  p=$(sed -n 's/^\[  PASSED  \] \([0-9]*\) test.*/\1/p' "$log" | tail -n1)
  f=$(sed -n 's/^\[  FAILED  \] \([0-9]*\) test.*/\1/p' "$log" | tail -n1)
  s=$(sed -n 's/^\[  SKIPPED \] \([0-9]*\) test.*/\1/p' "$log" | tail -n1)
  p=${p:-0}; f=${f:-0}; s=${s:-0}
  if [ $rc -ne 0 ] && [ "$f" -eq 0 ]; then f=1; fi  # crashed before gtest's summary
  pass=$((pass + p)); fail=$((fail + f)); skip=$((skip + s))
  printf '%-28s %4d passed %3d failed %3d skipped\n' "$name" "$p" "$f" "$s"
  if [ "$f" -gt 0 ]; then failed+=("$name"); grep -E '^\[  FAILED  \]|Failure|error' "$log" | head -n 20; fi
done

for t in "$root"/tests/cli/*.sh; do
  [ -f "$t" ] || continue
  name=cli/$(basename "$t" .sh)
  log="$logdir/$(basename "$t" .sh).log"
  work=$(mktemp -d)
  (cd "$work" && timeout 600 bash "$t") >"$log" 2>&1
  rc=$?
  rm -rf "$work"
  if [ $rc -eq 0 ]; then pass=$((pass + 1)); r=passed
  elif [ $rc -eq 77 ]; then skip=$((skip + 1)); r="skipped ($(tail -n1 "$log"))"
  else fail=$((fail + 1)); r="FAILED (exit $rc)"; failed+=("$name"); fi
  printf '%-28s %s\n' "$name" "$r"
  [ $rc -ne 0 ] && [ $rc -ne 77 ] && tail -n 15 "$log"
done

[ ${#failed[@]} -gt 0 ] && echo "failing: ${failed[*]} (logs in $logdir)"
echo "total: $pass passed, $fail failed, $skip skipped"
[ $fail -eq 0 ]
