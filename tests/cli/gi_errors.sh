# gi: every bad input gives a clear error and the right exit status.
source "${BASH_SOURCE%/*}/helpers/common.sh"
# Coplanar surface (a flat square of two triangles).
printf 'OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n' >flat.off
expect_error 1 'coplanar' -- "$BIN/gi" flat.off
# A single tetrahedron's faces: 4 points, fine; 3 points: too few.
printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' >tri.off
expect_error 1 'at least 4 points' -- "$BIN/gi" tri.off
printf 'OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n' >tet.off
"$BIN/gi" tet.off --format line >tet.txt
# Closed tetrahedron: its own hull, GI = 1 to rounding.
awk '{ split($1, a, "="); d = a[2] - 1; if (d < 0) d = -d; if (d > 1e-12) exit 1 }' tet.txt ||
  fail "GI of a tetrahedron is not 1: $(cat tet.txt)"
expect_error 1 'no such file|cannot open|No such' -- "$BIN/gi" missing.vtu
expect_error 2 'format' -- "$BIN/gi" tet.off --format xml
echo '{}' >exists.json
expect_error 2 'exists' -- "$BIN/gi" tet.off -o exists.json
"$BIN/gi" tet.off -o exists.json --force
grep -q '"gi"' exists.json || fail "--force did not write"
printf 'garbage\n' >bad.off
expect_error 1 '.' -- "$BIN/gi" bad.off
# A tet mesh is not a surface.
printf '4\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n1\n1 1 2 3 4\n4\n1 1 3 2\n1 1 2 4\n1 1 4 3\n1 2 3 4\n' >one.mesh
expect_error 1 'tetrahedral mesh' -- "$BIN/gi" one.mesh
# Degenerate hulls (issue 7): all points identical, all collinear.
printf 'OFF\n4 4 0\n1 2 3\n1 2 3\n1 2 3\n1 2 3\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n' >same.off
expect_error 1 'same.off: convex hull of 4 points is degenerate: all points coincide \(at \(1, 2, 3\)\)' -- "$BIN/gi" same.off
printf 'OFF\n4 4 0\n0 0 0\n1 1 1\n2 2 2\n3 3 3\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n' >line.off
expect_error 1 'line.off: convex hull of 4 points is degenerate: all points are collinear' -- "$BIN/gi" line.off
# A surface of zero area (every triangle repeats a vertex) over a 3D hull.
printf 'OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 0 1\n3 1 1 2\n3 2 2 3\n3 3 3 0\n' >zero.off
expect_error 1 'zero.off: surface area is 0 \(every triangle is degenerate\)' -- "$BIN/gi" zero.off
# Scale: a tetrahedron of size s (vertices 0, s e_x, s e_y, s e_z) has area
# s^2 (3 + sqrt 3) / 2 and is its own hull, so GI = 1. At 1e-6 mm it must
# still give GI 1 and that area to rounding; beyond the stated bounds (extent
# 1e-50 .. 1e50) the squared lengths would underflow (a size of 1e-80 lost 6
# digits of the area before) or overflow (1e80 gave an infinite hull area):
# refused.
tet_s() {
  awk -v s="$1" 'BEGIN { print "OFF"; print "4 4 0"; print 0, 0, 0
    printf "%.17g 0 0\n0 %.17g 0\n0 0 %.17g\n", s, s, s
    print "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3" }'
}
tet_s 1e-6 >tiny.off
"$BIN/gi" tiny.off --format line >tiny.txt || fail "gi refused a 1e-6 tetrahedron"
awk '{ for (i = 1; i <= NF; i++) { split($i, kv, "="); v[kv[1]] = kv[2] }
  a = 1e-12 * (3 + sqrt(3)) / 2; d = v["gi"] - 1; e = (v["area_mm2"] - a) / a
  if (d < 0) d = -d; if (e < 0) e = -e; if (d > 1e-12 || e > 1e-12) exit 1 }' tiny.txt ||
  fail "1e-6 tetrahedron: $(cat tiny.txt)"
tet_s 1e-60 >small.off
expect_error 1 'small.off: surface extent \(bounding-box diagonal\) 1.73[0-9]*e-60 is outside the range gi computes areas in, 1e-50 to 1e50' -- "$BIN/gi" small.off
tet_s 1e80 >huge.off
expect_error 1 'huge.off: surface extent .*e\+80 is outside the range' -- "$BIN/gi" huge.off
# A triangle soup (a tetrahedron written per face): GI of the merged surface,
# with a warning that names the coincident vertices.
printf 'OFF\n12 4 0\n0 0 0\n0 1 0\n1 0 0\n0 0 0\n1 0 0\n0 0 1\n0 0 0\n0 0 1\n0 1 0\n1 0 0\n0 1 0\n0 0 1\n' >soup.off
printf '3 0 1 2\n3 3 4 5\n3 6 7 8\n3 9 10 11\n' >>soup.off
expect_error 0 'soup.off: the surface is open \(12 boundary edges; 8 vertices coincide with others' -- "$BIN/gi" soup.off --format line
awk '{ split($1, a, "="); d = a[2] - 1; if (d < 0) d = -d; if (d > 1e-12) exit 1 }' out.txt ||
  fail "soup GI: $(cat out.txt)"
