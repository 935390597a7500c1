#!/usr/bin/env bash
# Where spangy fails (issue 7): memory refusal and the memory estimate
# against the measured peak, pinched surfaces, coincident and unreferenced
# vertices. Each failure: a message naming the file, quantity and problem,
# exit status 1, no output written.
source "${BASH_SOURCE%/*}/helpers/common.sh"

# --- Memory: refusal before the work, nothing written.
"$BIN/shape-gen" icosphere --subdivisions 2 -o ico2.off -q
expect_error 1 "ico2.off: N = 20 eigenpairs on 162 vertices need about [0-9.e-]+ GiB \(estimate\), above the limit 0.001 GiB \(--max-memory-gib\); lower --eigenpairs" -- \
  "$BIN/spangy" ico2.off --eigenpairs 20 --max-memory-gib 0.001 -o r.json --vertex-out v.vtu \
  --eigen-out e.bin
[ ! -e r.json ] && [ ! -e v.vtu ] && [ ! -e e.bin ] || fail "a refused run wrote output"
expect_error 2 "max-memory-gib" -- "$BIN/spangy" ico2.off --max-memory-gib 0
"$BIN/spangy" --help > help.txt  # not piped into grep -q: SIGPIPE under pipefail
grep -q "default 80% of the physical memory" help.txt || fail "--help lacks the default"

# --- Memory estimate against the measured peak RSS (10242 vertices, N = 200:
# two spectrum slices; a few seconds each).
# /usr/bin/time %M is the largest resident set of spangy and of each worker it
# forked, not their sum. With --threads 1 there are no workers: %M is the whole
# run's peak, the quantity the estimate models, so the two must agree within
# a factor of 2 both ways. With --threads 2 the estimate adds a second
# Lanczos basis held by a second worker, while %M sees one process (the
# parent, during the copy-out, or a worker, holding the parent's pages plus
# one basis): %M <= estimate is the relation, within the same factor 2.
# Under AddressSanitizer (make test SANITIZE=...) the resident set holds its
# shadow memory, redzones and quarantine too (4.4x the estimate measured):
# nothing the estimate models, so the comparison is skipped there.
if ldd "$BIN/spangy" 2>/dev/null | grep libasan >/dev/null; then
  echo "note: AddressSanitizer build, estimate-vs-RSS check skipped"
elif [ -x /usr/bin/time ]; then
  "$BIN/shape-gen" icosphere --subdivisions 5 -o ico5.off -q
  for t in 1 2; do
    /usr/bin/time -f %M -o rss$t.txt "$BIN/spangy" ico5.off --eigenpairs 200 --threads $t -q \
      -o m$t.json 2> /dev/null || fail "spangy --threads $t on ico5 failed"
    est=$(jq .memory_estimate_gib m$t.json)
    rss=$(tail -1 rss$t.txt)
    awk -v e="$est" -v r="$rss" -v t=$t 'BEGIN {
      e *= 1024 * 1024; q = e / r   # both KiB
      printf "threads %d: estimate %.0f KiB, peak RSS %d KiB, ratio %.2f\n", t, e, r, q
      exit !(q >= 0.5 && q <= 2) }' || fail "memory estimate off by more than 2x (threads $t)"
  done
else
  echo "note: /usr/bin/time absent, estimate-vs-RSS check skipped"
fi

# --- Pinched surfaces. dumbbell W: two unit spheres centred at z = -+1.2
# joined by a cylinder of radius W (surface of revolution, 1322 vertices).
dumbbell() {
  awk -v w="$1" 'BEGIN {
    pi = atan2(0, -1); c = 1.2; nt = 24; nz = 8; nlon = 24
    tj = pi - atan2(w, sqrt(1 - w * w)); h = c - sqrt(1 - w * w); nr = 0
    for (i = 1; i <= nt; i++) { t = tj * i / nt; rz[++nr] = -c - cos(t); rr[nr] = sin(t) }
    for (k = 1; k < nz; k++) { rz[++nr] = -h + 2 * h * k / nz; rr[nr] = w }
    for (i = nt; i >= 1; i--) { t = tj * i / nt; rz[++nr] = c + cos(t); rr[nr] = sin(t) }
    nv = nr * nlon + 2; nf = 2 * nlon * nr
    print "OFF"; print nv, nf, 0; printf "0 0 %.17g\n", -c - 1
    for (i = 1; i <= nr; i++) for (j = 0; j < nlon; j++) {
      p = 2 * pi * j / nlon + 0.5 * pi / nlon * (i % 2)
      printf "%.17g %.17g %.17g\n", rr[i] * cos(p), rr[i] * sin(p), rz[i]
    }
    printf "0 0 %.17g\n", c + 1; s = nv - 1
    for (j = 0; j < nlon; j++) print 3, 0, 1 + (j + 1) % nlon, 1 + j
    for (i = 1; i < nr; i++) for (j = 0; j < nlon; j++) {
      a = 1 + (i - 1) * nlon + j; b = 1 + (i - 1) * nlon + (j + 1) % nlon
      print 3, a, b, b + nlon; print 3, a, b + nlon, a + nlon
    }
    for (j = 0; j < nlon; j++) print 3, s, 1 + (nr - 1) * nlon + j, 1 + (nr - 1) * nlon + (j + 1) % nlon
  }'
}
# Neck of 0.05 lobe radii: lambda_1 A / (8 pi) = 0.071, lambda_2 / lambda_1 = 28.
dumbbell 0.05 > neck.off
expect_error 1 "neck.off: the surface is pinched .*lambda_1 area / \(8 pi\) = 0\.0[67][0-9]* .*lambda_2 / lambda_1 = 2[6-9].*--allow-pinched" -- \
  "$BIN/spangy" neck.off --eigenpairs 40 -o p.json
[ ! -e p.json ] || fail "a refused pinched surface wrote output"
expect_error 0 "warning: neck.off: the surface is pinched" -- \
  "$BIN/spangy" neck.off --eigenpairs 40 -o p.json --eigen-out p.bin --allow-pinched
# The neck mode alone in B1, and B2 = [4 l1, 16 l1] empty: the symptom.
jq -e '.band_ranges[1] == [1, 1] and .band_ranges[2][1] < .band_ranges[2][0]' p.json > /dev/null ||
  fail "dumbbell bands: $(jq -c .band_ranges p.json)"
# Eigenpairs from a file are checked too.
expect_error 1 "pinched" -- "$BIN/spangy" neck.off --eigen-in p.bin -o q.json
# Not pinched: a fat neck (0.5 lobe radii: ratio 0.31, gap 6.2) and a
# spheroid of aspect 8 (ratio 0.17 but gap 3.5: string modes): no warning.
dumbbell 0.5 > peanut.off
"$BIN/shape-gen" icosphere --subdivisions 3 -o ico3.off -q
awk 'NR > 2 && NF == 3 { printf "%.17g %.17g %.17g\n", $1, $2, 8 * $3; next } { print }' ico3.off > cigar.off
for f in peanut cigar; do
  "$BIN/spangy" $f.off --eigenpairs 40 -o $f.json 2> $f.err || { cat $f.err; fail "$f refused"; }
  grep -q pinched $f.err && fail "$f flagged as pinched: $(cat $f.err)"
done

# --- Coincident vertices: a tetrahedron written per face (12 vertices, each
# triangle its own copies, as STL-like meshes are).
printf 'OFF\n12 4 0\n0 0 0\n0 1 0\n1 0 0\n0 0 0\n1 0 0\n0 0 1\n0 0 0\n0 0 1\n0 1 0\n1 0 0\n0 1 0\n0 0 1\n' > soup.off
printf '3 0 1 2\n3 3 4 5\n3 6 7 8\n3 9 10 11\n' >> soup.off
expect_error 1 "soup.off: duplicate vertices: 8 vertex\(es\) coincide with others \(identical coordinates\), e.g. vertices 0 and 3 at \(0, 0, 0\).*merge coincident vertices" -- \
  "$BIN/spangy" soup.off --eigenpairs 3
# A copy of vertex 1 that no triangle uses: refused (not dropped: per-vertex
# outputs follow the input's numbering).
printf 'OFF\n5 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n1 0 0\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n' > unref.off
expect_error 1 "unref.off: 1 vertex\(es\) used by no triangle: 4 \(a copy of vertex 1 at \(1, 0, 0\)\); remove unreferenced" -- \
  "$BIN/spangy" unref.off --eigenpairs 3
# Copies that differ by rounding: the surface looks cut open; say so.
printf 'OFF\n5 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n1.0000000001 0 0\n3 0 2 1\n3 0 4 3\n3 0 3 2\n3 1 2 3\n' > near.off
expect_error 1 "near.off: surface is not closed: 4 boundary edge.*2 boundary vertices lie within 1e-6 .* \(e.g. 1 and 4 at \(1, 0, 0\), distance 1e-10\): nearly coincident" -- \
  "$BIN/spangy" near.off --eigenpairs 3
# Two fans touching at one vertex: the last vertex of an icosphere replaced
# by the vertex farthest from it (no common neighbours, so every edge stays
# manifold and the surface connected).
"$BIN/shape-gen" icosphere --subdivisions 1 -o ico1.off -q
awk 'NR == 2 { nv = $1; nf = $2; next } NR == 1 { next }
  NR <= nv + 2 { x[NR - 3] = $1; y[NR - 3] = $2; z[NR - 3] = $3; next }
  { t[++k] = $0 }
  END { last = nv - 1; best = -1
    for (i = 0; i < last; i++) {
      d = (x[i] - x[last])^2 + (y[i] - y[last])^2 + (z[i] - z[last])^2; if (d > best) { best = d; a = i } }
    print "OFF"; print nv - 1, nf, 0
    for (i = 0; i < last; i++) printf "%.17g %.17g %.17g\n", x[i], y[i], z[i]
    for (j = 1; j <= k; j++) { split(t[j], f, " "); for (q = 2; q <= 4; q++) if (f[q] == last) f[q] = a
      print 3, f[2], f[3], f[4] } }' ico1.off > fans.off
expect_error 1 "fans.off: surface is not a 2-manifold: 1 non-manifold vertex\(es\) \(triangle fans touching at one vertex\)" -- \
  "$BIN/spangy" fans.off --eigenpairs 5
echo ok
