#!/usr/bin/env bash
# grow: an unstable time step is caught as a numerical failure naming step,
# GA, quantity and limit; nothing is written.
source "${BASH_SOURCE%/*}/helpers/common.sh"
"$BIN/mesh-prep" -q -o s22.vtu --surface-spacing 0.2 --interior-spacing 0.4
expect_error 1 "numerical failure at step [0-9]+ \(GA 2[0-9.]+\): .* exceeds the limit" -- \
  "$BIN/grow" s22.vtu --to-ga 26 -o x.vtu --dt-scale 50
[ -e x.vtu ] && fail "output written after a blow-up"
exit 0
