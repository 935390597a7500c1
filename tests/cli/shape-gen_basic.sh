#!/usr/bin/env bash
# shape-gen icosphere: 10 4^n + 2 vertices, 20 4^n triangles, all at the
# radius; a harmonic bump moves vertices by R E Y_L0 (|Y_20| <= sqrt(5/(4 pi))).
source "${BASH_SOURCE%/*}/helpers/common.sh"

# OFF is text: count and radii can be checked with awk.
check_sphere() {  # file subdivisions radius
  awk -v n="$2" -v R="$3" '
    NR == 2 { nv = $1; nf = $2; want = 10 * 4 ^ n + 2
              if (nv != want) { print "vertices " nv " != " want; bad = 1 }
              if (nf != 20 * 4 ^ n) { print "triangles " nf " != " 20 * 4 ^ n; bad = 1 } }
    NR > 2 && NR <= 2 + nv { r = sqrt($1 * $1 + $2 * $2 + $3 * $3); d = r - R; if (d < 0) d = -d
              if (d > 1e-9 * R) { print "vertex " NR - 3 " at radius " r; bad = 1; exit } }
    NR > 2 + nv && NF > 0 { if ($1 != 3) { print "face " NR " not a triangle"; bad = 1; exit }
              faces++ }
    END { if (!bad && faces != nf) { print "read " faces " faces of " nf; bad = 1 }; exit bad }' "$1" \
    || fail "$1 is not an icosphere of $2 subdivisions and radius $3"
}

for n in 0 1 3; do
  "$BIN/shape-gen" -q icosphere --subdivisions $n --radius 2.5 -o s$n.off
  check_sphere s$n.off $n 2.5
done
"$BIN/shape-gen" -q icosphere --subdivisions 2 -o unit.off
check_sphere unit.off 2 1

# Bump: radii within R (1 +- E sqrt(5/(4 pi))), and some vertex moved by at
# least half that.
"$BIN/shape-gen" -q icosphere --subdivisions 3 --radius 2 --bump-l 2 --bump-amplitude 0.1 -o b.off
awk 'NR == 2 { nv = $1; ymax = sqrt(5 / (4 * atan2(0, -1))) }
     NR > 2 && NR <= 2 + nv { d = sqrt($1 * $1 + $2 * $2 + $3 * $3) / 2 - 1; if (d < 0) d = -d
       if (d > m) m = d }
     END { if (m > 0.1 * ymax * (1 + 1e-9) || m < 0.05 * ymax) { print "max |r/R - 1| = " m; exit 1 } }' b.off \
  || fail "bumped icosphere radii out of range"

# The .vtu carries the parameters as field data.
"$BIN/shape-gen" -q icosphere --subdivisions 1 -o s.vtu
grep -q 'Name="subdivisions"' s.vtu || fail "s.vtu lacks field data subdivisions"

expect_error 2 "subdivisions" -- "$BIN/shape-gen" icosphere --subdivisions 12 -o x.off
expect_error 2 "bump-l" -- "$BIN/shape-gen" icosphere --bump-amplitude 0.1 -o y.off
expect_error 1 "inside out" -- "$BIN/shape-gen" icosphere --subdivisions 1 --bump-l 2 --bump-amplitude -5 -o z.off
expect_error 2 "exists" -- "$BIN/shape-gen" icosphere -o s.vtu
exit 0
