#!/usr/bin/env bash
# make demo BRAIN=file: a user's brain through the demo pipeline. The file is
# a prerequisite (editing it rebuilds from mesh-prep), the run and result
# folders carry its name, and the tables name the brain. A missing file is
# refused before anything runs.
source "${BASH_SOURCE%/*}/helpers/common.sh"
root=$(cd "${BASH_SOURCE%/*}/../.." && pwd)
# A small closed surface of our own, in mm, away from the origin.
"$BIN/shape-gen" icosphere --subdivisions 2 --radius 30 -q -o ball.off
awk 'NR > 2 && NF == 3 { $1 += 100; $2 -= 50 } { print }' ball.off > my_brain.off
demo() {
  make --no-print-directory -C "$root" -f pipelines/demo.mk BIN="$BIN" \
    W= R= GA="22 22.5 23" PICTURES="23" SPANGY_OPTS="--eigenpairs 60" \
    PREP_OPTS="--surface-spacing 0.15 --interior-spacing 0.4" GROW_OPTS="--threads 1" "$@"
}
# W and R left to their defaults would land in the repository's build/;
# point the defaults' parent there at this test's folder instead.
demo_here() {
  make --no-print-directory -C "$root" -f pipelines/demo.mk BIN="$BIN" \
    GA="22 22.5 23" PICTURES="23" SPANGY_OPTS="--eigenpairs 60" \
    PREP_OPTS="--surface-spacing 0.15 --interior-spacing 0.4" GROW_OPTS="--threads 1" \
    W="$PWD/work/demo-my_brain" R="$PWD/res/demo-my_brain" BRAIN="$PWD/my_brain.off" "$@"
}
# The default folder names follow the brain (dry run: nothing is written).
make --no-print-directory -C "$root" -f pipelines/demo.mk BIN="$BIN" BRAIN="$PWD/my_brain.off" \
  -n all > dry.txt 2>&1 || { cat dry.txt; fail "dry run with BRAIN failed"; }
grep -q " -o build/work/demo-my_brain/state-GA22.vtu" dry.txt || fail "default run folder is not named after the brain"
grep -q "build/demo-my_brain/table.md" dry.txt || fail "default result folder is not named after the brain"

demo_here > make1.log 2>&1 || { cat make1.log; fail "demo with BRAIN failed"; }
grep -q "mesh-prep: my_brain" make1.log || fail "mesh-prep did not name the brain"
[ -s work/demo-my_brain/state-GA23.vtu ] || fail "no grown state"
head -n1 res/demo-my_brain/table.md | grep -q "^Brain: my_brain (" || fail "table.md does not name the brain"
grep -q "^brain: my_brain" res/demo-my_brain/table.txt || fail "table.txt does not name the brain"
grep -q "my_brain" res/demo-my_brain/brain.txt || fail "brain.txt does not name the brain"
# The state came from this surface: its normalisation centre is the input's
# centroid (about 100, -50, 0), not the built-in brain's.
"$BIN/surface-extract" work/demo-my_brain/state-GA22.vtu --frame subject -q -o subj.off
awk 'NR > 2 && NF == 3 { x += $1; y += $2; n++ } END { exit !(n > 0 && x/n > 95 && x/n < 105 && y/n < -45 && y/n > -55) }' subj.off ||
  fail "the pipeline's state is not the given brain"
# Nothing to do on a second run; editing the brain rebuilds from mesh-prep.
demo_here -n > again.txt 2>&1
grep -E "$BIN/(mesh-prep|grow)" again.txt && fail "a second make would rerun mesh-prep or grow"
sleep 1; touch my_brain.off
demo_here -n > touched.txt 2>&1
grep -q "$BIN/mesh-prep" touched.txt || fail "editing BRAIN does not rebuild the reference state"
# A missing file is refused before anything runs.
rc=0; demo BRAIN="$PWD/nope.off" > missing.log 2>&1 || rc=$?
[ $rc -ne 0 ] && grep -q "BRAIN=.*nope.off: no such file" missing.log || fail "missing BRAIN not refused clearly"
echo "pipeline with BRAIN ok"
