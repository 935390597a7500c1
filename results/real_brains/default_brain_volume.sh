#!/usr/bin/env bash
# The built-in brain's volume under the Wang BLL within 10% of the study's
# fit from 22 to 34 GW at the demo's resolution (spacing 0.05, Hi 2.48 mm,
# contact on, dt-scale 3): volume-fit --check 0.10. Meant for tests/cli once
# a default shape passes; the current shape fails (35.6% at 34 GW,
# results/real_brains/BUILTIN.md). Run as a tests/cli script:
#   mkdir -p /tmp/x && cd /tmp/x && FOLDKIT_BIN=<worktree>/build/bin bash <this file>
set -euo pipefail
BIN=${FOLDKIT_BIN:?FOLDKIT_BIN not set}
fail() { echo "FAIL: $*" >&2; exit 1; }
"$BIN/mesh-prep" -q -o s22.vtu || fail "mesh-prep failed"
prev=22
surfaces=()
"$BIN/surface-extract" s22.vtu -q -o surf22.vtu
surfaces+=(surf22.vtu)
for g in 26 30 34; do
  "$BIN/grow" s$prev.vtu --to-ga $g --thickness-mm 2.48 --dt-scale 3 -q -o s$g.vtu || fail "grow $prev -> $g failed"
  "$BIN/surface-extract" s$g.vtu -q -o surf$g.vtu
  surfaces+=(surf$g.vtu)
  prev=$g
done
"$BIN/volume-fit" "${surfaces[@]}" --check 0.10 -o fit.json 2>err.txt || { cat err.txt >&2; fail "volume under the Wang BLL is not within 10% of the study's fit"; }
echo "default brain volume within 10% of the study's fit, 22 to 34 GW"
