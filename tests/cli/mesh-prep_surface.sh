#!/usr/bin/env bash
# mesh-prep with a closed surface as INPUT (the boundary of a default brain,
# written as .off), and a rejection of each bad surface class.
source "${BASH_SOURCE%/*}/helpers/common.sh"
"$BIN/mesh-prep" -q --surface-spacing 0.1 -o coarse.vtu
"$BIN/surface-extract" coarse.vtu -o surf.off -q 2>/dev/null || {
  # No surface-extract yet: write the boundary with python from the state.
  $PY - <<'PY' || skip "skipped: cannot extract a surface (no surface-extract, no meshio)"
import meshio, numpy as np
m = meshio.read("coarse.vtu")
t = m.cells_dict["tetra"]
faces = {}
for tet in t:
    for f in ((0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)):
        tri = tuple(tet[list(f)])
        faces.setdefault(tuple(sorted(tri)), []).append(tri)
b = [v[0] for v in faces.values() if len(v) == 1]
with open("surf.off", "w") as o:
    o.write("OFF\n%d %d 0\n" % (len(m.points), len(b)))
    for p in m.points: o.write("%.17g %.17g %.17g\n" % tuple(p))
    for f in b: o.write("3 %d %d %d\n" % f)
PY
}
"$BIN/mesh-prep" surf.off --surface-spacing 0.1 -o from_surface.vtu --report r.json -q
$PY - <<'PY' || fail "surface input report wrong"
import json
r = json.load(open("r.json"))
assert r["surface_euler_characteristic"] == 2
assert abs(r["volume_ml"] - 58.0) <= 4.0, r["volume_ml"]
assert r["min_dihedral_deg"] > 10.0
PY

# Octahedron variants, as OFF.
octa() {  # $1 = file, then optional line edits via sed
  cat >"$1" <<'EOT'
OFF
6 8 0
1 0 0
-1 0 0
0 1 0
0 -1 0
0 0 1
0 0 -1
3 0 2 4
3 2 1 4
3 1 3 4
3 3 0 4
3 2 0 5
3 1 2 5
3 3 1 5
3 0 3 5
EOT
}
octa good.off
"$BIN/mesh-prep" good.off --surface-spacing 0.2 -o good.vtu -q || fail "octahedron rejected"

octa open.off; sed -i '2s/.*/6 7 0/; $d' open.off
expect_error 1 'open surface' -- "$BIN/mesh-prep" open.off -o open.vtu
[ ! -e open.vtu ] || fail "open.vtu left behind"

octa self.off; sed -i '7s/.*/0.9 0.9 -0.5/' self.off
expect_error 1 'self-intersecting' -- "$BIN/mesh-prep" self.off -o self.vtu
[ ! -e self.vtu ] || fail "self.vtu left behind"

# Non-manifold: a fin tetrahedron glued to the octahedron's edge (0, 4).
cat > nm.off <<'EOT'
OFF
8 12 0
1 0 0
-1 0 0
0 1 0
0 -1 0
0 0 1
0 0 -1
1 0.5 1
1 -0.5 1
3 0 2 4
3 2 1 4
3 1 3 4
3 3 0 4
3 2 0 5
3 1 2 5
3 3 1 5
3 0 3 5
3 0 4 6
3 0 7 4
3 0 6 7
3 4 7 6
EOT
expect_error 1 'non-manifold|more than two|orient' -- "$BIN/mesh-prep" nm.off -o nm.vtu
[ ! -e nm.vtu ] || fail "nm.vtu left behind"

# Existing output without --force.
expect_error 2 'exists' -- "$BIN/mesh-prep" good.off -o good.vtu
