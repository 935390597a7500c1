#!/usr/bin/env bash
# grow: every bad input class gives its clear error and exit status, and no
# output file.
source "${BASH_SOURCE%/*}/helpers/common.sh"
"$BIN/mesh-prep" -q -o s22.vtu --surface-spacing 0.2 --interior-spacing 0.4
expect_error 2 "to-ga" -- "$BIN/grow" s22.vtu --to-ga 21 -o x.vtu
expect_error 2 "to-ga" -- "$BIN/grow" s22.vtu --to-ga 45 -o x.vtu
expect_error 2 "to-ga.*required|required" -- "$BIN/grow" s22.vtu -o x.vtu
"$BIN/grow" -q s22.vtu --to-ga 22.3 -o s223.vtu --thickness-mm 2.48
expect_error 1 "earlier than the state's GA 22.3" -- "$BIN/grow" s223.vtu --to-ga 22.1 -o x.vtu
expect_error 1 "parameters differ.*--thickness-mm 1.98 mm \(state: 2.48 mm\).*--override-params" -- \
  "$BIN/grow" s223.vtu --to-ga 22.4 -o x.vtu --thickness-mm 1.98
expect_error 1 "parameters differ.*--bulk" -- "$BIN/grow" s223.vtu --to-ga 22.4 -o x.vtu --bulk 7
[ -e x.vtu ] && fail "an output was written on error"
# Same values as stored are accepted; an explicit override is allowed.
"$BIN/grow" -q s223.vtu --to-ga 22.35 -o ok.vtu --thickness-mm 2.48 --bulk 5
"$BIN/grow" s223.vtu --to-ga 22.35 -o ok2.vtu --thickness-mm 1.98 --override-params 2>err.txt
grep -q "overriding" err.txt || fail "no override warning"
# A state without its velocity array.
sed '/Name="velocity"/,/<\/DataArray>/d' s22.vtu > novel.vtu
expect_error 1 "velocity" -- "$BIN/grow" novel.vtu --to-ga 22.1 -o x.vtu
expect_error 1 "" -- "$BIN/grow" missing.vtu --to-ga 22.1 -o x.vtu
# Existing output without --force.
expect_error 2 "exists" -- "$BIN/grow" s22.vtu --to-ga 22.1 -o s223.vtu
[ -e x.vtu ] && fail "an output was written on error"
exit 0
