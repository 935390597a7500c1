#!/usr/bin/env bash
# grow: the time-step limit. On this mesh (surface spacing 0.2) the largest
# stable --dt-scale measured for 22 -> 26 GW is 13 (14.3 blows up;
# results/stability/grow.md). Just inside the limit grow runs; just beyond it,
# with every step taken whole (--max-substep-level 0; grow_substep.sh has the
# same run sub-stepped), it stops with the numerical-failure error naming
# step, GA, quantity and limit and writes nothing; far beyond it (above the
# mesh's stability bound) grow refuses before the first step.
source "${BASH_SOURCE%/*}/helpers/common.sh"
"$BIN/mesh-prep" -q -o s22.vtu --surface-spacing 0.2 --interior-spacing 0.4
"$BIN/grow" -q s22.vtu --to-ga 26 -o ok.vtu --dt-scale 12 --threads 1
[ -s ok.vtu ] || fail "no output inside the stability limit"
expect_error 1 "numerical failure at step [0-9]+ \(GA 2[0-9.]+\): .* exceeds the limit" -- \
  "$BIN/grow" s22.vtu --to-ga 26 -o x.vtu --dt-scale 14.8 --threads 1 --max-substep-level 0
[ -e x.vtu ] && fail "output written after a blow-up"
grep -q "warning: --dt-scale 14.8 is above the stable dt-scale estimated" err.txt ||
  fail "no warning before the blow-up"
expect_error 1 "dt-scale 50 is beyond the stability bound of this mesh, [0-9.]+, set by its thinnest tet [0-9]+" -- \
  "$BIN/grow" s22.vtu --to-ga 26 -o x.vtu --dt-scale 50
grep -q "numerical failure" err.txt && fail "refusal came after stepping"
[ -e x.vtu ] && fail "output written after a refusal"
exit 0
