#!/usr/bin/env bash
# grow: an out-of-range model parameter is a usage error (exit 2) naming the
# option and its value; NaN is refused by the option parser.
source "${BASH_SOURCE%/*}/helpers/common.sh"
"$BIN/mesh-prep" -q -o s22.vtu --surface-spacing 0.2 --interior-spacing 0.4
expect_error 2 "--mu-grey -1: must be positive and finite" -- \
  "$BIN/grow" s22.vtu --to-ga 23 --mu-grey -1 -o x.vtu
expect_error 2 "--damping -0.5: must be >= 0" -- \
  "$BIN/grow" s22.vtu --to-ga 23 --damping -0.5 -o x.vtu
expect_error 2 "--thickening-mm -1: must be >= 0" -- \
  "$BIN/grow" s22.vtu --to-ga 23 --thickening-mm -1 -o x.vtu
expect_error 2 "to-ga" -- "$BIN/grow" s22.vtu --to-ga nan -o x.vtu
[ -e x.vtu ] && fail "an output was written on error"
exit 0
