#!/usr/bin/env bash
# run.sh BIN NAME SURFACE OUTDIR REPS N...: one spangy JSON per (N, repeat),
# OUTDIR/NAME-N<N>-r<rep>.json. Existing files are kept (the grid resumes
# after an interruption). Runs one at a time: timings are wall clock.
# SPANGY_OPTS (environment) adds spangy options. A failed run leaves
# OUTDIR/NAME-N<N>.failed with spangy's message and the grid goes on (the
# failures are results too); exit status 1 at the end if any failed.
set -euo pipefail
bin=$1 name=$2 surface=$3 out=$4 reps=$5
shift 5
mkdir -p "$out"
failed=0
for n in "$@"; do
  for r in $(seq 1 "$reps"); do
    f="$out/$name-N$n-r$r.json"
    [ -s "$f" ] && continue
    [ -s "$out/$name-N$n.failed" ] && { failed=1; continue; }
    echo "spangy $name N=$n run $r" >&2
    load=$(cut -d' ' -f1 /proc/loadavg)
    # CPU seconds (user + sys, worker processes included) beside the wall
    # clock: less sensitive to other jobs on the machine than wall time.
    if ! /usr/bin/time -f '{"wall_s": %e, "user_s": %U, "sys_s": %S, "max_rss_kb": %M}' \
      -o "$f.time" "$bin/spangy" -q --threads 2 "$surface" --eigenpairs "$n" ${SPANGY_OPTS:-} \
      -o "$f.tmp" -f 2> "$f.err"; then
      grep -v '^Command exited' "$f.err" > "$out/$name-N$n.failed" || true
      cat "$out/$name-N$n.failed" >&2
      rm -f "$f.tmp" "$f.time" "$f.err"
      failed=1
      continue
    fi
    jq --slurpfile t "$f.time" --arg load "$load" \
      '. + {process: $t[0], load_before: ($load | tonumber)}' "$f.tmp" > "$f.tmp2"
    rm -f "$f.tmp" "$f.time" "$f.err"
    mv "$f.tmp2" "$f"
  done
done
exit $failed
