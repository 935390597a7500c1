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
expect_error 2 "--contact-distance-mm -0.1: must be >= 0" -- \
  "$BIN/grow" s22.vtu --to-ga 23 --contact-distance-mm -0.1 -o x.vtu
[ -e x.vtu ] && fail "an output was written on error"
# The contact distance: 0.2 a by default; a fixed value (mm) is stored by
# the first segment, kept by the next and refused when it differs.
g() { "$BIN/grow" -q --threads 1 "$@"; }
g s22.vtu --to-ga 22.02 --report d.json -o d.vtu
jq -e '(.contact_distance / .mesh_spacing - 0.2 | fabs) < 1e-12' d.json > /dev/null ||
  fail "default contact distance is not 0.2 a: $(jq -c '[.contact_distance, .mesh_spacing]' d.json)"
g s22.vtu --to-ga 22.02 --contact-distance-mm 0.5 --report h1.json -o h1.vtu
jq -e '(.contact_distance * 59 - 0.5 | fabs) < 1e-12' h1.json > /dev/null ||
  fail "--contact-distance-mm 0.5 not applied: $(jq .contact_distance h1.json)"
g h1.vtu --to-ga 22.04 --report h2.json -o h2.vtu
[ "$(jq .contact_distance h1.json)" = "$(jq .contact_distance h2.json)" ] ||
  fail "the next segment did not keep the stored contact distance"
expect_error 1 "--contact-distance-mm 0.4 mm \(state: 0.5 mm\)" -- \
  "$BIN/grow" h1.vtu --to-ga 22.04 --contact-distance-mm 0.4 -o y.vtu
[ -e y.vtu ] && fail "an output was written on a refused parameter"
exit 0
