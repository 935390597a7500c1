#!/usr/bin/env bash
# Real meshes through every format they fit, deterministic bytes, stdin
# sniffing, and figures from the data README checked with meshio.
source "${BASH_SOURCE%/*}/helpers/common.sh"
mc=$BIN/mesh-convert
need_shared brain_simp_red.mesh
need_shared slam_example_mesh.gii
D=$SHARED/data

summary() { $mc "$1" -o /dev/null --mesh-format vtu --summary -q 2>&1; }
[ "$(summary "$D/sphere5.mesh")" = "6761 points 35497 cells tetrahedra" ] || fail "sphere5.mesh (CRLF)"
[ "$(summary "$D/lh.gii")" = "40962 points 81920 cells triangles" ] || fail "lh.gii"

# Tets: .mesh -> vtu -> vtk -> mesh -> vtu gives the same vtu bytes.
$mc "$D/brain_simp_red.mesh" -o a.vtu -q
$mc a.vtu -o b.vtk -q
$mc b.vtk -o c.mesh -q
$mc c.mesh -o d.vtu -q
same_data a.vtu d.vtu || fail "tet round trip through vtk and mesh changed the vtu bytes"
$mc "$D/brain_simp_red.mesh" -o a2.vtu -q --threads 1
same_data a.vtu a2.vtu || fail "vtu bytes differ between runs"

# Surfaces: gii -> vtu -> off -> vtk -> vtu exact; gii and stl keep float32 values.
$mc "$D/slam_example_mesh.gii" -o s.vtu -q
$mc s.vtu -o s.off -q
$mc s.off -o s.vtk -q
$mc s.vtk -o s2.vtu -q
same_data s.vtu s2.vtu || fail "surface round trip through off and vtk changed the vtu bytes"
$mc s.vtu -o s.gii -q
$mc s.gii -o s3.vtu -q
same_data s.vtu s3.vtu || fail "slam surface changed through gii (its coordinates are float32)"
$mc s.vtu -o s.stl -q
cat s.stl | $mc - -o s4.vtu -q   # binary STL sniffed on stdin
$PY - <<'PY' || fail "slam measures"
import meshio, numpy as np
for f in ["s.vtu", "s4.vtu"]:
    m = meshio.read(f)
    p, t = m.points, m.cells_dict["triangle"]
    assert len(p) == 2328 and len(t) == 4652, (f, len(p), len(t))
    a, b, c = (p[t[:, i]] for i in range(3))
    vol = np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6
    area = np.linalg.norm(np.cross(b - a, c - a), axis=1).sum() / 2
    assert abs(vol - 30652.09) < 0.01, (f, vol)
    assert abs(area - 6436.88) < 0.01, (f, area)
PY
cat "$D/lh.gii" | $mc - -o lh.vtu -q   # GIFTI sniffed on stdin
echo "formats_realdata: ok"
