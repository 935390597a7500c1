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

# Interrupted during grow, then resumed: same final bytes. The tiny grow
# lasts about 40 ms, too short to be found and killed reliably while it
# runs, so the interrupted run takes its tools from a folder of links whose
# grow is a wrapper: it starts the real grow, stops it at once (SIGSTOP)
# and writes its pid; the test kills that pid (never a name pattern). So
# the kill lands at grow's start; kills at random points inside grow are
# tests/cli/fault_kill_resume.sh's.
mkdir -p wrap
for t in "$BIN"/*; do ln -sf "$t" wrap/; done
rm -f wrap/grow grow.pid
cat > wrap/grow <<WRAP
#!/bin/bash
"$BIN/grow" "\$@" &
g=\$!
kill -STOP \$g
echo \$g > "$PWD/grow.pid.tmp" && mv "$PWD/grow.pid.tmp" "$PWD/grow.pid"
wait \$g
WRAP
chmod +x wrap/grow
rm -rf w2 r2
demo_pipeline w2 r2 BIN="$PWD/wrap" > make2.log 2>&1 &
pid=$!
for _ in $(seq 1 1000); do [ -s grow.pid ] && break; sleep 0.01; done
[ -s grow.pid ] || { kill "$pid" 2>/dev/null; fail "the wrapped grow never started"; }
kill -KILL "$(cat grow.pid)"
if wait $pid; then fail "the pipeline went on after its grow was killed"; fi
[ -e w2/state-GA22.5.vtu ] && fail "a half-written state survived the kill"
demo_pipeline w2 r2 > make3.log 2>&1 || { cat make3.log; fail "resumed pipeline failed"; }
for f in state-GA23.vtu surface-GA23.vtu gi-GA23.json; do
  same_data w1/$f w2/$f || fail "$f differs between the interrupted and the continuous run"
done
# spangy's JSON holds wall-clock timings and its input path: all else must be equal.
"$BIN/json-diff" w1/spangy-GA23.json w2/spangy-GA23.json --rtol 0 --atol 0 --ignore timings_s --ignore surface \
  || fail "spangy results differ between the interrupted and the continuous run"
echo "pipeline ok"
