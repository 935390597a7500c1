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

# Options: spacing in mm (1 model unit = 59 mm), node distances, basal mask.
"$BIN/mesh-prep" --surface-spacing-mm 5.9 --distance node --growth-mask basal -o mm.vtu \
  --report mm.json -q
$PY - <<'PY' || fail "--surface-spacing-mm 5.9 should give a near 0.1 model units"
import json
r = json.load(open("mm.json"))
assert abs(r["mesh_spacing_model"] - 0.1) < 0.015, r["mesh_spacing_model"]
PY
expect_error 2 'excludes|--surface-spacing' -- "$BIN/mesh-prep" --surface-spacing 0.1 --surface-spacing-mm 3 -o y.vtu
