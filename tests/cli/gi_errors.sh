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
