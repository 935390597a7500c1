#!/usr/bin/env bash
# slab-onset on a tiny mirror cell: growth rates change sign across the
# onset, and the graded, sharp-film, mirror-cell scene-slab options write a
# state grow accepts.
source "${BASH_SOURCE%/*}/helpers/common.sh"
"$BIN/slab-onset" -q -o r.csv --ratio 10 --lambda-over-h 8.9 --film-layers 1 --cells-x 4 \
  --depth 0.5 --duration 1 --rates-at 0.02 0.3
awk -F, 'NR==2 && $3 >= 0 {exit 1} NR==3 && $3 <= 0 {exit 1}' r.csv || fail "rates: $(cat r.csv)"
"$BIN/scene-slab" -q -o s0.vtu --nx 8 --nz 4 --spacing 0.02 --amplitude 0 --growth-normal y \
  --film-layers 4 --film-thickness 0.02 --sharp-film --mirror-cells
"$BIN/grow" -q s0.vtu --to-ga 22.05 -o s1.vtu --threads 1 --thickness-mm 590 --thickening-mm 0 \
  --alpha 2 --mu-grey 1 --mu-white 0.1 --no-contact
"$BIN/scene-slab" -q -o bad.vtu --nx 8 --nz 4 --sharp-film 2>err.txt && fail "sharp film without layers accepted"
# --scan-csv: a scan whose onsets lie on the thin-film curve eps(lambda) =
# (k h)^2 / 12 + r / (2 k h) (r = Ebar_s / Ebar_f for K = 5, mu_f = 1,
# mu_s = 0.1) summarises to the theory: fit errors 0.
awk 'function eb(mu, K) { nu = (3 * K - 2 * mu) / (2 * (3 * K + mu)); return 2 * mu / (1 - nu) }
  BEGIN { h = 0.04; r = eb(0.1, 5) / eb(1, 5); pi = atan2(0, -1)
    print "lambda,lambda_over_h,onset_strain"
    n = split("7.6 8.9 10.7", x, " ")
    for (i = 1; i <= n; i++) { k = 2 * pi / (x[i] * h)
      printf "%.17g,%s,%.17g\n", x[i] * h, x[i], (k * h) ^ 2 / 12 + r / (2 * k * h) } }' >theory.csv
"$BIN/slab-onset" -q --ratio 10 --lambda-over-h 1 --scan-csv theory.csv --summary t.json
/usr/bin/python3 -c '
import json
f = json.load(open("t.json"))["fit"]
assert abs(f["onset_error"]) < 1e-9 and abs(f["wavelength_error"]) < 1e-9, f
assert f["minimum_inside"] and f["rms_residual"] < 1e-12, f
' || fail "theory scan does not summarise to the theory: $(cat t.json)"
expect_error 2 'needs --summary' -- "$BIN/slab-onset" --lambda-over-h 1 --scan-csv theory.csv
exit 0
