# mesh-diff: identical meshes pass, a value perturbed beyond the tolerance
# fails naming the array, index and values; within the tolerance passes.
source "${BASH_SOURCE%/*}/helpers/common.sh"
H="$PY ${BASH_SOURCE%/*}/helpers/render_png.py"
$H sphere a.vtk 1
cp a.vtk same.vtk
"$BIN/mesh-diff" a.vtk same.vtk --rtol 0 --atol 0 -q || fail "identical files differ"
# Point 7's height: 1e-6 relative change.
$PY - <<'PY'
lines = open("a.vtk").read().split("\n")
i = lines.index("LOOKUP_TABLE default") + 1 + 7
v = float(lines[i]); lines[i] = repr(v * (1 + 1e-6) if v else 1e-6)
open("b.vtk", "w").write("\n".join(lines))
PY
rc=0; "$BIN/mesh-diff" a.vtk b.vtk --rtol 1e-9 --atol 0 >out.txt 2>err.txt || rc=$?
[ $rc -eq 1 ] || fail "perturbed file: exit $rc, expected 1"
grep -q "point array 'height' \[7\]" out.txt || { cat out.txt; fail "report lacks array and index"; }
grep -q "1 difference" out.txt || { cat out.txt; fail "count"; }
"$BIN/mesh-diff" a.vtk b.vtk --rtol 1e-5 -q || fail "within tolerance should pass"
"$BIN/mesh-diff" a.vtk b.vtk --rtol 0 --atol 1e-5 -q || fail "within absolute tolerance should pass"
"$BIN/mesh-diff" a.vtk b.vtk --rtol 0 --atol 0 --ignore height -q || fail "--ignore"
# The spellings before the --rtol/--atol convention still work, with a warning
# (silenced by --quiet like every warning).
"$BIN/mesh-diff" a.vtk b.vtk --tol 1e-5 --abs 0 2>err.txt || fail "deprecated --tol/--abs refused"
grep -q "^mesh-diff: warning: --tol is deprecated; use --rtol$" err.txt || { cat err.txt; fail "no --tol warning"; }
grep -q "^mesh-diff: warning: --abs is deprecated; use --atol$" err.txt || { cat err.txt; fail "no --abs warning"; }
"$BIN/mesh-diff" a.vtk b.vtk --tol 1e-5 -q 2>err.txt && [ ! -s err.txt ] || fail "--quiet printed: $(cat err.txt)"
expect_error 1 "missing.vtk" -- "$BIN/mesh-diff" a.vtk missing.vtk
echo ok
