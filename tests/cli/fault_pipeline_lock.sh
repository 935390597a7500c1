#!/usr/bin/env bash
# Faults: a second pipeline started on the work folder of a running one
# stops at once with a clear message (pipelines/lock.mk) and leaves the
# first one's run intact; once the first has finished, the folder is free.
source "${BASH_SOURCE%/*}/helpers/common.sh"
# run WORKDIR RESULTS: the small demo pipeline, pictures at GA 23 only.
run() { demo_pipeline "$@" PICTURES=23; }
run w r1 >first.log 2>&1 &
first=$!
for _ in $(seq 200); do [ -s w/.lock-all.owner ] && break; sleep 0.05; done
[ -s w/.lock-all.owner ] || { kill "$first" 2>/dev/null || true; fail "the first pipeline took no lock"; }
rc=0
run w r2 >second.log 2>&1 || rc=$?
cat second.log
[ $rc -eq 2 ] || { kill "$first" 2>/dev/null || true; fail "the second pipeline exited $rc, expected 2 (make's error)"; }
grep -q "is in use by another pipeline" second.log || { kill "$first" 2>/dev/null || true; fail "no clear refusal"; }
grep -q "held by make pid $first\b\|held by make pid [0-9]" second.log || fail "the holder is not named"
[ ! -e r2 ] || fail "the refused pipeline wrote results"
wait "$first" || { cat first.log; fail "the first pipeline failed beside the refused one"; }
[ -s r1/table.csv ] || fail "the first pipeline's table is missing"
# Released with the first make: the same folder runs again (nothing to do).
for _ in $(seq 50); do [ -e w/.lock-all.owner ] || break; sleep 0.1; done
run w r1 >third.log 2>&1 || { cat third.log; fail "the folder stayed locked after the first pipeline"; }
exit 0
