#!/usr/bin/env bash
# surface-extract --frame subject: the reference surface comes back in the
# input mesh's own coordinates. Golden: the input file itself (a cube of six
# tets, 10 units wide, centred far from the origin, written here by hand).
. "$(dirname "$0")/helpers/common.sh"
cube_mesh > cube.mesh
$BIN/mesh-prep cube.mesh -q -o s22.vtu
$BIN/surface-extract s22.vtu --frame subject -q -o subj.off
$BIN/surface-extract s22.vtu -q -o mm.off
# Every corner of the cube, and nothing else, at its input position.
awk 'NR == 2 { nv = $1; next } NR > 2 && n < nv { printf "%.9f %.9f %.9f\n", $1, $2, $3; n++ }' subj.off | sort > got.txt
sed -n '2,9p' cube.mesh | awk '{ printf "%.9f %.9f %.9f\n", $1, $2, $3 }' | sort > want.txt
diff want.txt got.txt || fail "subject-frame vertices differ from the input's"
# The default frame is the zoomed mm surface: not the input's coordinates.
cmp -s subj.off mm.off && fail "--frame subject wrote the mm surface"
expect_error 2 "frame" -- $BIN/surface-extract s22.vtu --frame mni -o x.off
echo "subject frame ok"
