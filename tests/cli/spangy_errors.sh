#!/usr/bin/env bash
# spangy failure cases: each a clear message and exit status 1.
source "${BASH_SOURCE%/*}/helpers/common.sh"

tetra() {  # closed tetrahedron, 4 vertices
  printf 'OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n'
}
tetra > tetra.off
expect_error 1 "eigenpairs 4 must be below the vertex count 4" -- "$BIN/spangy" tetra.off --eigenpairs 4

printf 'OFF\n4 3 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n' > open.off
expect_error 1 "not closed.*boundary edge" -- "$BIN/spangy" open.off --eigenpairs 2

printf 'OFF\n8 8 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n5 0 0\n6 0 0\n5 1 0\n5 0 1\n' > two.off
printf '3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n3 4 6 5\n3 4 5 7\n3 4 7 6\n3 5 6 7\n' >> two.off
expect_error 1 "not connected: 2 connected components" -- "$BIN/spangy" two.off --eigenpairs 2

printf 'OFF\n5 5 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n0.5 -1 0.3\n' > nonmanifold.off
printf '3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n3 0 1 4\n' >> nonmanifold.off
expect_error 1 "more than two triangles|non-manifold" -- "$BIN/spangy" nonmanifold.off --eigenpairs 2

printf 'OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0.5 0.5 0\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n' > flat.off
expect_error 1 "zero-area" -- "$BIN/spangy" flat.off --eigenpairs 2

# ARPACK not converging: one restart allowed on a sphere with 362 vertices.
awk 'BEGIN {
  pi = atan2(0, -1); nlat = 16; nlon = 24; nv = (nlat - 1) * nlon + 2; nf = 2 * nlon * (nlat - 1)
  print "OFF"; print nv, nf, 0; print 0, 0, 1
  for (i = 1; i < nlat; i++) for (j = 0; j < nlon; j++) {
    t = pi * i / nlat; p = 2 * pi * j / nlon + 0.3 * i
    printf "%.17g %.17g %.17g\n", sin(t) * cos(p), sin(t) * sin(p), cos(t)
  }
  print 0, 0, -1; s = nv - 1
  for (j = 0; j < nlon; j++) print 3, 0, 1 + j, 1 + (j + 1) % nlon
  for (i = 1; i < nlat - 1; i++) for (j = 0; j < nlon; j++) {
    a = 1 + (i - 1) * nlon + j; b = 1 + (i - 1) * nlon + (j + 1) % nlon
    print 3, a, a + nlon, b + nlon; print 3, a, b + nlon, b
  }
  for (j = 0; j < nlon; j++) print 3, s, 1 + (nlat - 2) * nlon + (j + 1) % nlon, 1 + (nlat - 2) * nlon + j
}' > sphere.off
expect_error 1 "did not converge.*info = 1 after [0-9]+ iterations \\(limit 1\\)" -- \
  "$BIN/spangy" sphere.off --eigenpairs 200 --slice-eigenpairs 40 --lanczos arpack --max-iterations 1 -q
expect_error 1 "did not converge: the unrestarted Lanczos converged only [0-9]+ of [0-9]+ eigenpairs in 60 steps.*--max-steps" -- \
  "$BIN/spangy" sphere.off --eigenpairs 200 --slice-eigenpairs 40 --max-steps 60 -q
expect_error 2 "lanczos" -- "$BIN/spangy" sphere.off --eigenpairs 20 --lanczos lapack -q
# Curvature from a file with the wrong array name.
expect_error 1 "array 'nope'" -- "$BIN/spangy" sphere.off --eigenpairs 10 --curvature sphere.off --curvature-array nope -q
echo ok
