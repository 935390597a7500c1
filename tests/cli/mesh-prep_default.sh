#!/usr/bin/env bash
# mesh-prep on the default brain: state written, summary figures in range,
# meshio reads the state, and a second run gives the same bytes.
source "${BASH_SOURCE%/*}/helpers/common.sh"
"$BIN/mesh-prep" -o state.vtu --report report.json 2>err.txt || { cat err.txt; fail "mesh-prep failed"; }
[ -s state.vtu ] || fail "no state.vtu"
grep -Eq 'nodes, [0-9]+ tets' err.txt || fail "summary lacks the tet count"
grep -q 'ml at BLL 59 mm' err.txt || fail "summary lacks the volume"
$PY - <<'PY' || fail "report out of range"
import json
r = json.load(open("report.json"))
assert abs(r["volume_ml"] - 58.0) <= 3.0, r["volume_ml"]
assert abs(r["bll_mm"] - 59.0) < 1e-6, r["bll_mm"]
assert 20000 <= r["tets"] <= 60000, r["tets"]
assert r["surface_euler_characteristic"] == 2
assert r["min_dihedral_deg"] > 10.0, r["min_dihedral_deg"]
assert r["hemispheres"] == 2
assert abs(r["long_axis"][0]) > 0.999
PY
# python3-meshio is installed by scripts/deps.sh: its absence is a failure.
$PY -c "import meshio" || fail "python3-meshio is missing (scripts/deps.sh installs it)"
{
  $PY - <<'PY' || fail "meshio cannot read the state"
import meshio, json
m = meshio.read("state.vtu")
r = json.load(open("report.json"))
tets = m.cells_dict["tetra"]
assert len(tets) == r["tets"], (len(tets), r["tets"])
assert len(m.points) == r["nodes"]
for k in ("reference_position", "velocity", "distance_to_surface"):
    assert k in m.point_data, k
for k in ("tet_normal", "growth_mask"):
    assert k in m.cell_data, k
PY
}
# Determinism (a coarser mesh keeps the test short): same bytes on a rerun
# and for any --threads.
"$BIN/mesh-prep" -q --surface-spacing 0.08 -o a.vtu
"$BIN/mesh-prep" -q --surface-spacing 0.08 -o b.vtu
same_data a.vtu b.vtu || fail "two runs differ"
"$BIN/mesh-prep" -q --surface-spacing 0.08 --threads 1 -o c.vtu
same_data a.vtu c.vtu || fail "--threads 1 differs"
