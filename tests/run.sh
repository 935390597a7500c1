#!/usr/bin/env bash
# Runs every unit-test binary (GoogleTest) and every command-line test script
# (tests/cli/*.sh: golden and failure tests), then prints one closing line
# "total: N passed, N failed, N skipped". Exit status 1 when anything failed.
# A script exits 0 for pass, 77 for skip (data absent), anything else for fail.
# Then each fuzz target (tests/fuzz, mk/fuzz.mk) runs FUZZ_SMOKE_SECONDS
# (default 3; 0 skips them) on its seeds, when clang++ is installed (the
# test packages of scripts/deps.sh include it). `tests/run.sh unit` runs the
# unit tests only. In a sanitizer build (make test SANITIZE=...) every
# sanitizer report is written under $BUILD/test-logs/sanitizer/, and any
# report there fails the run, whatever the exit status of the test was.
set -u
BUILD=${BUILD:-build}
only=${1:-all}
root=$(cd "$(dirname "$0")/.." && pwd)
export FOLDKIT_BIN="$root/$BUILD/bin"
export FOLDKIT_SHARED="${FOLDKIT_SHARED:-$root/../shared}"
logdir="$root/$BUILD/test-logs"
rm -rf "$logdir"; mkdir -p "$logdir"
sanlog="$logdir/sanitizer"
mkdir -p "$sanlog"
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}log_path=$sanlog/asan"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:+$UBSAN_OPTIONS:}print_stacktrace=1:log_path=$sanlog/ubsan"
export TSAN_OPTIONS="${TSAN_OPTIONS:+$TSAN_OPTIONS:}log_path=$sanlog/tsan"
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
  [ "$only" = unit ] && break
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

fuzz_seconds=${FUZZ_SMOKE_SECONDS:-3}
if [ "$only" = unit ]; then
  :
elif [ "$fuzz_seconds" = 0 ]; then
  skip=$((skip + 1)); echo "fuzz                         skipped (FUZZ_SMOKE_SECONDS=0)"
elif ! command -v "${FUZZ_CXX:-clang++}" >/dev/null 2>&1; then
  fail=$((fail + 1)); failed+=(fuzz)
  echo "fuzz                         FAILED (clang++ missing: run scripts/deps.sh test)"
elif ! (cd "$root" && make -s -j2 fuzz-build) >"$logdir/fuzz-build.log" 2>&1; then
  fail=$((fail + 1)); failed+=(fuzz-build)
  echo "fuzz-build                   FAILED"; tail -n 15 "$logdir/fuzz-build.log"
else
  # libFuzzer writes its own reports: no sanitizer log files for these runs.
  read -r -a targets <<<"$(cd "$root" && make -s fuzz-list)"
  env -u ASAN_OPTIONS -u UBSAN_OPTIONS "$root/scripts/fuzz-run.sh" time "$fuzz_seconds" \
    "${targets[@]}" >"$logdir/fuzz.log" 2>&1
  for t in "${targets[@]}"; do
    line=$(awk -v t="$t" '$1 == t' "$logdir/fuzz.log")
    if [ -n "$line" ] && [ "$(awk '{print $8}' <<<"$line")" = ok ]; then
      pass=$((pass + 1)); r="passed ($(awk '{print $2 " runs, cov " $4}' <<<"$line"))"
    else
      fail=$((fail + 1)); failed+=("fuzz/$t"); r="FAILED: ${line:-no result}"
    fi
    printf '%-28s %s\n' "fuzz/$t" "$r"
  done
fi

if [ -n "$(ls -A "$sanlog")" ]; then
  fail=$((fail + 1)); failed+=(sanitizer-reports)
  echo "sanitizer reports in $sanlog:"; ls "$sanlog" | head; head -n 30 "$sanlog"/* | head -n 60
fi

[ ${#failed[@]} -gt 0 ] && echo "failing: ${failed[*]} (logs in $logdir)"
echo "total: $pass passed, $fail failed, $skip skipped"
[ $fail -eq 0 ]
