#!/usr/bin/env bash
# surface-check: counts of a constructed surface known by hand, a clean
# icosphere, an open surface, and a tet mesh refused.
source "${BASH_SOURCE%/*}/helpers/common.sh"
# Two closed tets; the apex of B (0.2 0.2 0.1) pokes through A's face z = 0
# (triangle 0), so exactly B's three side faces (5, 6, 7) cross it; B's base
# (legs 0.3, area 0.045) is the smallest triangle.
cat > two.off <<'EOS'
OFF
8 8 0
0 0 0
1 0 0
0 1 0
0 0 1
0.1 0.1 -1
0.4 0.1 -1
0.1 0.4 -1
0.2 0.2 0.1
3 0 2 1
3 0 1 3
3 0 3 2
3 1 2 3
3 4 6 5
3 4 5 7
3 4 7 6
3 5 6 7
EOS
"$BIN/surface-check" two.off -o two.json
q() { jq -c "$1" "$2"; }
[ "$(q '[.vertices,.triangles,.edges,.components,.euler_characteristic]' two.json)" = "[8,8,12,2,4]" ] ||
  fail "two.off counts: $(cat two.json)"
[ "$(q '[.closed,.manifold,.self_intersecting_pairs]' two.json)" = "[true,true,3]" ] ||
  fail "two.off: $(cat two.json)"
[ "$(q '.pairs' two.json)" = "[[0,5],[0,6],[0,7]]" ] || fail "two.off pairs: $(q .pairs two.json)"
[ "$(q '.min_area_triangle' two.json)" = "4" ] || fail "smallest triangle"
awk -v a="$(q .min_triangle_area two.json)" 'BEGIN { exit !(a > 0.045 - 1e-12 && a < 0.045 + 1e-12) }' ||
  fail "min area $(q .min_triangle_area two.json) != 0.045"
# Moving the apex below z = 0 separates the tets: no pair left.
sed 's/^0.2 0.2 0.1$/0.2 0.2 -0.1/' two.off > apart.off
[ "$("$BIN/surface-check" apart.off | jq .self_intersecting_pairs)" = 0 ] || fail "apart.off"
# Icosphere, 3 subdivisions: 642 vertices, 1280 triangles, genus 0, clean.
"$BIN/shape-gen" icosphere --subdivisions 3 -o ico.off -q
"$BIN/surface-check" ico.off -o ico.json --list 0
[ "$(q '[.vertices,.triangles,.components,.euler_characteristic,.closed,.self_intersecting_pairs]' ico.json)" = \
  "[642,1280,1,2,true,0]" ] || fail "icosphere: $(cat ico.json)"
# Without its last triangle the surface is open: 3 boundary edges.
awk 'NR == 2 { $2 = 7; print; next } NR < 2 + 8 + 7 + 1 { print }' two.off > open.off
[ "$("$BIN/surface-check" open.off | jq -c '[.closed,.boundary_edges,.triangles]')" = "[false,3,7]" ] ||
  fail "open surface"
# A fin on edge (0, 1) of A: that edge is in three triangles; not counted.
awk 'NR == 2 { print "9 9 0"; next } NR == 10 { print; print "0.5 -1 0"; next } { print }
  END { print "3 0 1 8" }' two.off > fin.off
"$BIN/surface-check" fin.off -o fin.json 2>err.txt
[ "$(q '[.nonmanifold_edges,.boundary_edges,.manifold,.self_intersecting_pairs]' fin.json)" = \
  "[1,2,false,null]" ] || fail "fin: $(cat fin.json)"
grep -q "not an oriented edge-manifold surface" err.txt || fail "no warning for the fin"
# A tet mesh is not a surface.
"$BIN/mesh-prep" -q -o s.vtu --surface-spacing 0.3 --interior-spacing 0.5
expect_error 1 "tetrahedral mesh" -- "$BIN/surface-check" s.vtu
exit 0
