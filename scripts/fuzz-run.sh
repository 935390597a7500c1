#!/usr/bin/env bash
# fuzz-run.sh time SECONDS TARGET...   run each fuzz target for SECONDS
# fuzz-run.sh runs N TARGET...         run each for N executions
# Runs the libFuzzer targets built by `make fuzz-build` (mk/fuzz.mk) one after
# the other on their corpus $FUZZ_BUILD/corpus/<target> (kept between runs)
# plus the seeds: written by fuzz_seeds from our own writers, the committed
# ones in tests/fuzz/seeds/<target>/, and the repository's own JSON and CSV
# results for the json and volume_csv targets. Prints one line per target:
#   target  execs  exec/s  cov  ft  corpus  findings  status
# and exits 1 when a target found something (the input is saved in
# $FUZZ_BUILD/findings/<target>/; libFuzzer's report in
# $FUZZ_BUILD/logs/<target>.<mode>.<pid>.log, one per run, so a campaign and a
# test run side by side do not share a log).
set -u
mode=$1 amount=$2
shift 2
root=$(cd "$(dirname "$0")/.." && pwd)
B=${FUZZ_BUILD:-build-fuzz}
case $B in /*) ;; *) B=$root/$B ;; esac
seeds=$B/seeds
rm -rf "$seeds"
"$B/bin/fuzz_seeds" "$seeds" || { echo "fuzz-run: fuzz_seeds failed" >&2; exit 1; }
for d in "$root"/tests/fuzz/seeds/*/; do
  [ -d "$d" ] && mkdir -p "$seeds/$(basename "$d")" && cp "$d"* "$seeds/$(basename "$d")/"
done
mkdir -p "$seeds/json" "$seeds/volume_csv"
find "$root/results" -name '*.json' -size -64k -exec cp {} "$seeds/json/" \; 2>/dev/null
find "$root/results" -name 'table.csv' -size -64k | while read -r f; do
  cp "$f" "$seeds/volume_csv/$(basename "$(dirname "$f")")-table.csv"
done

case $mode in
  time) limit=-max_total_time=$amount ;;
  runs) limit=-runs=$amount ;;
  *) echo "fuzz-run: mode must be time or runs" >&2; exit 2 ;;
esac
status=0
printf '%-16s %10s %7s %6s %6s %7s %8s  %s\n' target execs exec/s cov ft corpus findings status
for t in "$@"; do
  bin=$B/bin/fuzz_$t
  corpus=$B/corpus/$t findings=$B/findings/$t log=$B/logs/$t.$mode.$$.log
  mkdir -p "$corpus" "$findings" "$B/logs" "$seeds/$t"
  dict=()
  [ -f "$root/tests/fuzz/$t.dict" ] && dict=(-dict="$root/tests/fuzz/$t.dict")
  case $t in gifti_*) dict=(-dict="$root/tests/fuzz/gifti.dict") ;; esac
  # -rss_limit_mb: a reader must not need 1 GB for a small input (the
  # machine is shared); -timeout: nor 10 s for one.
  "$bin" -artifact_prefix="$findings/" -rss_limit_mb=1024 -timeout=10 -print_final_stats=1 \
    "${dict[@]}" "$limit" "$corpus" "$seeds/$t" >"$log" 2>&1
  rc=$?
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n1)
  eps=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -n1)
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -n1 | cut -d' ' -f2)
  ft=$(grep -o 'ft: [0-9]*' "$log" | tail -n1 | cut -d' ' -f2)
  files=$(find "$corpus" -type f | wc -l)
  found=$(find "$findings" -type f | wc -l)
  if [ $rc -eq 0 ] && [ "$found" -eq 0 ]; then r=ok; else
    r="FOUND (exit $rc): $(grep -m1 -E 'ERROR|invariant violated|deadly signal|uncaught' "$log")"
    status=1
  fi
  printf '%-16s %10s %7s %6s %6s %7s %8s  %s\n' "$t" "${execs:-0}" "${eps:-0}" "${cov:-0}" \
    "${ft:-0}" "$files" "$found" "$r"
done
exit $status
