#!/usr/bin/env bash
# mesh-prep with a real cortical surface (GIFTI, slam's example mesh): the
# tetrahedralised solid keeps the surface's enclosed volume (30652.09 mm^3,
# data/README.md) to within 2%.
source "${BASH_SOURCE%/*}/helpers/common.sh"
need_shared slam_example_mesh.gii
"$BIN/mesh-prep" "$SHARED/data/slam_example_mesh.gii" --surface-spacing 0.05 -o s.vtu \
  --report r.json -q
$PY - <<'PY' || fail "slam surface meshed wrongly"
import json
r = json.load(open("r.json"))
v = r["volume_input_units3"]
assert abs(v / 30652.09 - 1) < 0.02, v
assert r["surface_euler_characteristic"] == 2
assert r["min_dihedral_deg"] > 10.0, r["min_dihedral_deg"]
PY
