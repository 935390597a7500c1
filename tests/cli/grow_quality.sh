#!/usr/bin/env bash
# grow: mesh-quality and resolution checks before the time loop.
# A Freudenthal tet grid of 4^3 unit cubes (384 tets) with its centre node
# (2,2,2) (node 62, 0-based) moved to (3-d, 2+2/3, 2+1/3): the tets 252 and
# 253 of its star, whose faces lie on x = 3, get altitude d grid units.
# Normalised to [-1, 1]^3 the grid unit is 0.5; the mean surface edge is
# a = (192 * 0.5 + 96 * 0.5 sqrt 2) / 288, so a regular Kuhn tet has altitude
# 0.5 / sqrt 2 = 0.621 a and the flattened ones 0.5 d / a = 0.879 d a.
# Measured limits (results/stability/grow.md): d = 0: 11.4, d = 1e-3: 2.78,
# d = 1e-6: 0.72.
source "${BASH_SOURCE%/*}/helpers/common.sh"
cube() {
  awk -v n=4 -v d="$1" 'function id(v) { return 1 + v[0] + m * (v[1] + m * v[2]) }
  BEGIN {
    m = n + 1; c = n / 2; print m * m * m
    for (k = 0; k <= n; k++) for (j = 0; j <= n; j++) for (i = 0; i <= n; i++) {
      x = i; y = j; z = k
      if (i == c && j == c && k == c && d > 0) { x = c + 1 - d; y = c + 2 / 3; z = c + 1 / 3 }
      printf "%.17g %.17g %.17g\n", x, y, z
    }
    print 6 * n * n * n
    split("0 1 2|0 2 1|1 0 2|1 2 0|2 0 1|2 1 0", P, "|")
    for (k = 0; k < n; k++) for (j = 0; j < n; j++) for (i = 0; i < n; i++)
      for (p = 1; p <= 6; p++) {
        split(P[p], s, " "); a[0] = i; a[1] = j; a[2] = k; line = "1 " id(a)
        for (q = 1; q <= 3; q++) { a[s[q]]++; line = line " " id(a) }
        print line
      }
  }' > "cube_$1.mesh"
  "$BIN/mesh-prep" -q "cube_$1.mesh" -o "cube_$1.vtu"
}
G=("$BIN/grow" --threads 1 --thickness-mm 20)
for d in 0 1e-3 1e-6; do cube $d; done
# Regular grid: reported, no warning, runs.
"${G[@]}" cube_0.vtu --to-ga 24 -o ok0.vtu 2>err.txt
grep -q "thinnest tet [0-9]* (altitude 0.621 a)" err.txt || fail "cube_0 report: $(cat err.txt)"
grep -q "warning" err.txt && fail "cube_0 warns: $(cat err.txt)"
# One tet flattened to 1e-3: fine at dt-scale 1; at 4 (beyond the measured
# 2.78) grow warns first, then blows up.
"${G[@]}" cube_1e-3.vtu --to-ga 26 -o ok3.vtu 2>err.txt
# Tets 252 and 253 have the same altitude to rounding: which one is the
# minimum depends on the build's rounding (the -O1 sanitizer build names 253).
grep -Eq "thinnest tet 25[23] \(altitude 0.000879 a\), thinnest node 62" err.txt ||
  fail "cube_1e-3 report: $(cat err.txt)"
grep -q "warning" err.txt && fail "cube_1e-3 warns at dt-scale 1"
# --report carries the thinnest tet: 0.5 d / a = 288 d / (192 + 96 sqrt 2).
"${G[@]}" cube_1e-3.vtu --to-ga 22.1 -o r.vtu --report r.json -q
awk -v h="$(jq .min_altitude_over_a r.json)" 'BEGIN { w = 288e-3 / (192 + 96 * sqrt(2));
  exit !(h > w * (1 - 1e-9) && h < w * (1 + 1e-9)) }' || fail "report altitude $(jq .min_altitude_over_a r.json)"
[ "$(jq '.dt_scale_estimate < 2.78 and .dt_scale_bound > 2.93' r.json)" = true ] ||
  fail "estimate/bound do not bracket the measured limit 2.78..2.93: $(cat r.json)"
# Whole steps (sub-steps, docs/design.md section 4.8, rescue this run).
expect_error 1 "numerical failure at step" -- "${G[@]}" cube_1e-3.vtu --to-ga 26 -o x.vtu --dt-scale 4 \
  --max-substep-level 0
grep -q "warning: --dt-scale 4 is above the stable dt-scale estimated for this mesh .*thinnest tet 25[23]" \
  err.txt || fail "no warning before the blow-up"
# Flattened to 1e-6: refused at dt-scale 2 before the first step.
expect_error 1 "cube_1e-6.vtu: --dt-scale 2 is beyond the stability bound of this mesh, [0-9.]+, set by its thinnest tet 25[23] \(altitude 8.79e-07 a\) and node 62" -- \
  "${G[@]}" cube_1e-6.vtu --to-ga 26 -o x.vtu --dt-scale 2
grep -q "numerical failure" err.txt && fail "refusal came after stepping"
[ -e x.vtu ] && fail "output written on error"
# Cortical thickness: warned below 0.5 mesh spacings, once (first segment).
"$BIN/mesh-prep" -q -o s08.vtu --surface-spacing 0.08
"$BIN/grow" s08.vtu --to-ga 22.05 -o t1.vtu --thickness-mm 2.48 2>err.txt
grep -q "warning" err.txt && fail "default settings at spacing 0.08 (Hi/a 0.54) print: $(cat err.txt)"
"$BIN/grow" s08.vtu --to-ga 22.05 -o t2.vtu --thickness-mm 1.48 2>err.txt
grep -q "warning: initial cortical thickness 1.48 mm is 0.32 mesh spacings" err.txt ||
  fail "no thickness warning: $(cat err.txt)"
"$BIN/grow" t2.vtu --to-ga 22.1 -o t3.vtu 2>err.txt
grep -q "warning" err.txt && fail "second segment warns again: $(cat err.txt)"
# The shared meshes are not refused; brain_simp_red.mesh has surfaces closer
# than the contact distance in its reference state: told, and (rest gaps,
# docs/design.md section 4.7) it runs, as it does without contact.
if [ -f "$SHARED/data/sphere5.mesh" ] && [ -f "$SHARED/data/brain_simp_red.mesh" ]; then
  "$BIN/mesh-prep" -q "$SHARED/data/sphere5.mesh" -o sph.vtu
  "$BIN/grow" -q sph.vtu --to-ga 22.05 -o sph1.vtu --threads 1
  "$BIN/mesh-prep" -q "$SHARED/data/brain_simp_red.mesh" -o bsr.vtu
  "$BIN/grow" bsr.vtu --to-ga 22.05 -o x.vtu --threads 1 2>err.txt || { cat err.txt >&2; fail "brain_simp_red with contact failed"; }
  grep -Eq "grow: contact: [0-9]+ surface node-triangle pairs are closer than hc .* in the reference state: their rest gaps" \
    err.txt || fail "no rest-gap note for brain_simp_red"
  grep -q "warning" err.txt && { cat err.txt >&2; fail "brain_simp_red warns"; }
  "$BIN/grow" -q bsr.vtu --to-ga 22.05 -o bsr1.vtu --threads 1 --no-contact
else
  echo "shared meshes absent: sphere5/brain_simp_red part skipped"
fi
exit 0
