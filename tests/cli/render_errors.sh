# render and montage: bad inputs give clear errors and the right exit status.
source "${BASH_SOURCE%/*}/helpers/common.sh"
H="$PY ${BASH_SOURCE%/*}/helpers/render_png.py"
$H sphere sphere.vtk 1
expect_error 2 "unknown view 'sideways'" -- "$BIN/render" sphere.vtk -o a.png --view sideways
expect_error 1 "point array 'nope' is missing" -- "$BIN/render" sphere.vtk -o a.png --color-by nope
expect_error 1 "missing.vtk" -- "$BIN/render" missing.vtk -o a.png
expect_error 2 "MIN must be below MAX" -- "$BIN/render" sphere.vtk -o a.png --color-by height --range 1 0
"$BIN/render" sphere.vtk -o a.png -q
expect_error 2 "exists; use --force" -- "$BIN/render" sphere.vtk -o a.png
[ ! -e b.png ] || fail "unexpected output"
echo "not a png" >bad.png
expect_error 1 "bad.png.*not a PNG" -- "$BIN/montage" a.png bad.png -o m.png
expect_error 2 "2 --label given for 1 images" -- "$BIN/montage" a.png -o m.png --label x y
[ ! -e m.png ] || fail "montage left an output after an error"
echo ok
