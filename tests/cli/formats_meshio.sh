#!/usr/bin/env bash
# mesh-convert output is read by meshio (Debian python3-meshio), with points,
# cells and point/cell/field data as written in a hand-made legacy .vtk.
source "${BASH_SOURCE%/*}/helpers/common.sh"
$PY -c "import meshio" 2>/dev/null || skip "skipped: python3-meshio not installed"

cat > in.vtk <<'VTK'
# vtk DataFile Version 4.2
hand written reference
ASCII
DATASET UNSTRUCTURED_GRID
FIELD FieldData 2
GA 1 1 double
24.5
zoom 1 1 double
1.25
POINTS 5 double
0 0 0 1 0 0 0 1 0
0 0 1 1.25 1.5 1.75
CELLS 2 10
4 0 1 2 3
4 1 2 3 4
CELL_TYPES 2
10 10
POINT_DATA 5
SCALARS distance_to_surface double
LOOKUP_TABLE default
0.1 0.2 0.3 0.4 0.5
VECTORS velocity double
1 0 0 0 1 0 0 0 1 -1 0 0 0.5 0.25 0.125
CELL_DATA 2
FIELD FieldData 1
growth_mask 1 2 int
0 1
VTK

$BIN/mesh-convert in.vtk -o out.vtu -q
$BIN/mesh-convert in.vtk -o out.vtk -q
for f in out.vtu out.vtk; do
  $PY - "$f" <<'PY' || fail "meshio check of $f"
import sys, meshio, numpy as np
m = meshio.read(sys.argv[1])
pts = np.array([[0,0,0],[1,0,0],[0,1,0],[0,0,1],[1.25,1.5,1.75]], float)
assert np.array_equal(m.points, pts), m.points
t = m.cells_dict["tetra"]
assert np.array_equal(t, [[0,1,2,3],[1,2,3,4]]), t
assert np.array_equal(np.ravel(m.point_data["distance_to_surface"]), [0.1,0.2,0.3,0.4,0.5])
v = m.point_data["velocity"]
assert v.shape == (5, 3) and v[4,2] == 0.125 and v[3,0] == -1, v
g = np.ravel(m.cell_data["growth_mask"][0])
assert np.array_equal(g, [0, 1]) and g.dtype.kind == "i", g
# meshio 5.0 keeps legacy dataset-level FIELD data (written after DATASET, where
# VTK puts it) in an internal dict, not in field_data: check .vtu only.
if sys.argv[1].endswith(".vtu"):
    assert float(np.ravel(m.field_data["GA"])[0]) == 24.5, m.field_data
    assert float(np.ravel(m.field_data["zoom"])[0]) == 1.25, m.field_data
print(sys.argv[1], "ok")
PY
done

# A meshio-written .vtu (UInt32 headers) through mesh-convert and back to meshio.
$PY - <<'PY'
import meshio, numpy as np
rng = np.random.default_rng(1)
pts = rng.random((30, 3))
tri = np.array([[i, i + 1, i + 2] for i in range(28)])
m = meshio.Mesh(pts, [("triangle", tri)], point_data={"k": rng.random(30)})
meshio.write("meshio.vtu", m)
PY
$BIN/mesh-convert meshio.vtu -o ours.vtu -q
$PY - <<'PY' || fail "meshio round trip"
import meshio, numpy as np
a = meshio.read("meshio.vtu"); b = meshio.read("ours.vtu")
assert np.array_equal(a.points, b.points)
assert np.array_equal(a.point_data["k"], b.point_data["k"])
# orientation repair may flip triangles of this open strip as a whole:
ta, tb = a.cells_dict["triangle"], b.cells_dict["triangle"]
assert np.array_equal(np.sort(ta, axis=1), np.sort(tb, axis=1))
PY

if [ ! -f "$SHARED/data/brain_simp_red.mesh" ]; then
  echo "formats_meshio: ok (brain_simp_red.mesh absent: real-data part not run)"
  exit 0
fi
$BIN/mesh-convert "$SHARED/data/brain_simp_red.mesh" -o brain.vtu -q
$PY - <<'PY' || fail "meshio check of brain.vtu"
import meshio, numpy as np
m = meshio.read("brain.vtu")
assert len(m.points) == 8622, len(m.points)
t = m.cells_dict["tetra"]
assert len(t) == 42981, len(t)
p = m.points
a, b, c, d = (p[t[:, i]] for i in range(4))
vol = np.einsum("ij,ij->i", np.cross(b - a, c - a), d - a) / 6
assert vol.min() > 0, vol.min()
PY
echo "formats_meshio: ok"
