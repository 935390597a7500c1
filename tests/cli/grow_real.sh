#!/usr/bin/env bash
# grow: a short real run of the default brain, 22 -> 26 GW at coarse
# resolution, with contact and the midplane constraint, ends without
# inverted tets and with a larger volume.
source "${BASH_SOURCE%/*}/helpers/common.sh"
"$BIN/mesh-prep" -q -o s22.vtu --surface-spacing 0.12 --interior-spacing 0.3
"$BIN/grow" s22.vtu --to-ga 26 -o s26.vtu 2>err.txt || { cat err.txt >&2; fail "grow failed"; }
grep -Eq "steps in .* s \(.* steps/s, .* ns per tet-step\), 0 inverted tets" err.txt \
  || { cat err.txt >&2; fail "summary missing or inverted tets"; }
# Hi/a is 0.36 on this coarse test mesh: grow's resolution warning is expected.
grep -v "initial cortical thickness" err.txt | grep -q "warning" && { cat err.txt >&2; fail "unexpected warning"; }
if [ -x "$BIN/surface-extract" ] && [ -x "$BIN/gi" ]; then
  "$BIN/surface-extract" -q s22.vtu -o a22.vtu
  "$BIN/surface-extract" -q s26.vtu -o a26.vtu
  a22=$("$BIN/gi" a22.vtu --format line | sed 's/.*area_mm2=\([0-9.e+]*\).*/\1/')
  a26=$("$BIN/gi" a26.vtu --format line | sed 's/.*area_mm2=\([0-9.e+]*\).*/\1/')
  awk -v a="$a22" -v b="$a26" 'BEGIN { exit !(b > 1.3 * a) }' || fail "area $a22 -> $a26 mm2 did not grow"
fi
exit 0
