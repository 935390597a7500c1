#!/usr/bin/env bash
# mesh-prep --half: one hemisphere, hemispheres = 1, half the volume.
source "${BASH_SOURCE%/*}/helpers/common.sh"
"$BIN/mesh-prep" --half --surface-spacing 0.08 -o half.vtu --report r.json -q
$PY - <<'PY' || fail "half brain report out of range"
import json
r = json.load(open("r.json"))
assert r["hemispheres"] == 1
assert abs(r["volume_ml"] - 29.0) <= 2.5, r["volume_ml"]
assert r["surface_euler_characteristic"] == 2
PY
expect_error 2 'half' -- "$BIN/mesh-prep" --half --hemispheres 2 -o x.vtu
[ ! -e x.vtu ] || fail "output left behind"
