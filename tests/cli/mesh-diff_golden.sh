# mesh-diff: identical meshes pass, a value perturbed beyond the tolerance
# fails naming the array, index and values; within the tolerance passes.
source "${BASH_SOURCE%/*}/helpers/common.sh"
H="$PY ${BASH_SOURCE%/*}/helpers/render_png.py"
$H sphere a.vtk 1
cp a.vtk same.vtk
"$BIN/mesh-diff" a.vtk same.vtk --tol 0 --abs 0 -q || fail "identical files differ"
# Point 7's height: 1e-6 relative change.
$PY - <<'PY'
lines = open("a.vtk").read().split("\n")
i = lines.index("LOOKUP_TABLE default") + 1 + 7
v = float(lines[i]); lines[i] = repr(v * (1 + 1e-6) if v else 1e-6)
open("b.vtk", "w").write("\n".join(lines))
PY
rc=0; "$BIN/mesh-diff" a.vtk b.vtk --tol 1e-9 --abs 0 >out.txt 2>err.txt || rc=$?
[ $rc -eq 1 ] || fail "perturbed file: exit $rc, expected 1"
grep -q "point array 'height' \[7\]" out.txt || { cat out.txt; fail "report lacks array and index"; }
grep -q "1 difference" out.txt || { cat out.txt; fail "count"; }
"$BIN/mesh-diff" a.vtk b.vtk --tol 1e-5 -q || fail "within tolerance should pass"
"$BIN/mesh-diff" a.vtk b.vtk --tol 0 --abs 1e-5 -q || fail "within absolute tolerance should pass"
"$BIN/mesh-diff" a.vtk b.vtk --tol 0 --abs 0 --ignore height -q || fail "--ignore"
expect_error 1 "missing.vtk" -- "$BIN/mesh-diff" a.vtk missing.vtk
echo ok
