# The demo pipeline on a tiny mesh: two short grow segments, every tool once.
# Checks that each output exists, parses and holds sane values, that a second
# make has nothing to do, and that a run killed during grow and resumed ends
# with the same bytes as an uninterrupted run.
source "${BASH_SOURCE%/*}/helpers/common.sh"
demo_pipeline w1 r1 > make1.log 2>&1 || { cat make1.log; fail "demo pipeline failed"; }

for f in w1/state-GA23.vtu w1/surface-GA23.vtu w1/gi-GA23.json w1/spangy-GA23.json \
         r1/table.csv r1/table.md r1/volume_fit.json r1/volume.png r1/surface-GA23.png; do
  [ -s "$f" ] || fail "$f missing or empty"
done
# Sane values from the table: volume grows, GI >= 0.95, powers non-negative.
awk -F, 'NR == 1 { next }
  { ga[NR] = $2; vol[NR] = $3; if ($6 < 0.95) bad = bad " gi " $6
    for (k = 7; k <= 13; ++k) if ($k != "" && $k < 0) bad = bad " power " $k }
  END { for (i = 3; i <= NR; ++i) if (vol[i] <= vol[i-1]) bad = bad " volume " vol[i]
        if (NR != 4) bad = bad " rows " NR - 1
        if (bad != "") { print "bad table:" bad; exit 1 } }' <(grep -v '^#' r1/table.csv) || fail "table values"
head -c 8 r1/volume.png | od -An -tx1 | grep -q "89 50 4e 47" || fail "volume.png is not a PNG"
grep -q '"volume_fit"' r1/volume_fit.json || fail "volume_fit.json lacks volume_fit"

# A second make does nothing (only the phony 'all' prints the table).
demo_pipeline w1 r1 -n > again.txt 2>&1 || { cat again.txt; fail "make -n on the finished run failed"; }
if grep -E "$BIN/" again.txt; then fail "second make would run tools again"; fi

# A longer GA list on a finished run builds just the new state and the
# tables (with all targets secondary, make once skipped the missing files).
demo_pipeline w1 r1 GA="22 22.5 23 23.5" > extend.log 2>&1 || { cat extend.log; fail "extended pipeline failed"; }
[ -s w1/state-GA23.5.vtu ] || fail "a longer GA list did not grow the new state"
grep -q "grow 22 -> 22.5" extend.log && fail "a longer GA list re-ran an existing segment"
grep -q "^23.5\b\|,23.5," r1/table.csv || fail "table.csv lacks the new state"
demo_pipeline w1 r1 > shorten.log 2>&1 || { cat shorten.log; fail "make back to the short list failed"; }

# Interrupted during grow, then resumed: same final bytes.
# The tiny grow lasts a fraction of a second, so the kill can miss it on a
# busy machine: then start over (at most 5 tries) rather than pass untested.
# The grow to end is found among this pipeline's own descendants (by parent
# pid) and killed by its pid: never by a name pattern, which could hit another
# run's grow on the same machine.
grow_of() {  # grow_of PID: pid of a grow below PID writing w2's first segment
  local c
  for c in $(pgrep -P "$1"); do
    if [ "$(cat /proc/$c/comm 2>/dev/null)" = grow ] &&
       tr '\0' ' ' < /proc/$c/cmdline 2>/dev/null | grep -q "w2/state-GA22.vtu"; then
      echo "$c"; return 0
    fi
    grow_of "$c" && return 0
  done
  return 1
}
killed=0
for try in 1 2 3 4 5; do
  rm -rf w2 r2
  demo_pipeline w2 r2 > make2.log 2>&1 &
  pid=$!
  gpid=
  for _ in $(seq 1 400); do gpid=$(grow_of $pid) && break; sleep 0.02; done
  # The grow may end between finding and killing it: a failed kill is a
  # miss (the next try starts over), not the end of this test (under set -e
  # the last command of an && list would end it, silently).
  if [ -n "$gpid" ]; then kill "$gpid" 2>/dev/null || true; fi
  if ! wait $pid; then killed=1; break; fi
done
[ $killed -eq 1 ] || fail "could not interrupt the pipeline during grow in 5 tries"
[ -e w2/state-GA22.5.vtu ] && fail "a half-written state survived the kill"
demo_pipeline w2 r2 > make3.log 2>&1 || { cat make3.log; fail "resumed pipeline failed"; }
for f in state-GA23.vtu surface-GA23.vtu gi-GA23.json; do
  same_data w1/$f w2/$f || fail "$f differs between the interrupted and the continuous run"
done
# spangy's JSON holds wall-clock timings and its input path: all else must be equal.
"$BIN/json-diff" w1/spangy-GA23.json w2/spangy-GA23.json --rtol 0 --atol 0 --ignore timings_s --ignore surface \
  || fail "spangy results differ between the interrupted and the continuous run"
echo "pipeline ok"
