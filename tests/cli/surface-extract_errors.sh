# surface-extract: bad inputs and options.
source "${BASH_SOURCE%/*}/helpers/common.sh"
"$BIN/mesh-prep" -o half.vtu --half --surface-spacing 0.12 --interior-spacing 0.3 --quiet
expect_error 1 'half brain' -- "$BIN/surface-extract" half.vtu -o h.vtu --hemisphere left
[ ! -e h.vtu ] || fail "an output was written on error"
expect_error 2 'bll-model' -- "$BIN/surface-extract" half.vtu -o h.vtu --bll-model linear
expect_error 2 'hemisphere' -- "$BIN/surface-extract" half.vtu -o h.vtu --hemisphere middle
printf 'OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n' >tet.off
expect_error 1 'not a state' -- "$BIN/surface-extract" tet.off -o s.vtu
expect_error 1 'No such|cannot|missing' -- "$BIN/surface-extract" nothing.vtu -o s.vtu
"$BIN/surface-extract" half.vtu -o s.vtu --quiet
expect_error 2 'exists' -- "$BIN/surface-extract" half.vtu -o s.vtu
expect_error 1 'extension|format' -- "$BIN/surface-extract" half.vtu -o s.xyz
