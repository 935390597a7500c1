#!/usr/bin/env bash
# spangy --eigenpairs band6 (docs/design.md section 5.8): N chosen so that
# band 6 reaches 2048 lambda_1 (and N - 1 would not), recorded in the JSON;
# refusals (N at or above the vertex count, --eigen-in, a bad value).
source "${BASH_SOURCE%/*}/helpers/common.sh"

uv_sphere 12 16 10 1 > small.off  # 178 vertices: every P1 eigenvalue lies below 2048 lambda_1
expect_error 1 "small.off: --eigenpairs band6 needs N = 179 eigenpairs \(band 6 up to 2048 lambda_1\), which must be below the vertex count 178" -- \
  "$BIN/spangy" small.off --eigenpairs band6 -q
expect_error 2 "band6 chooses N for a solve; with --eigen-in" -- "$BIN/spangy" small.off --eigenpairs band6 --eigen-in x.bin
expect_error 2 "must be a positive count or band6, not 'band7'" -- "$BIN/spangy" small.off --eigenpairs band7
expect_error 2 "must be a positive count or band6, not '0'" -- "$BIN/spangy" small.off --eigenpairs 0

uv_sphere 60 20 5 10 > long.off  # 1182 vertices, N = 306
"$BIN/spangy" long.off --eigenpairs band6 -q -o b.json 2> b.err || { cat b.err; fail "band6 run failed"; }
python3 - b.json <<'PY' || fail "band6 JSON"
import json, sys
j = json.load(open(sys.argv[1]))
r = j["eigenpairs_rule"]
assert r["rule"] == "band6" and r["end_ratio"] == 2048, r
assert j["eigenpairs"] == r["eigenpairs"] == r["below_end"] + 1, (j["eigenpairs"], r)
assert abs(r["lambda_1"] - j["lambda_1"]) <= 1e-9 * j["lambda_1"], (r["lambda_1"], j["lambda_1"])
assert j["lambda_max"] >= 2048 * j["lambda_1"], j["lambda_max"] / j["lambda_1"]
assert len(j["band_power"]) == 7 and j["folding_power"] is not None, j["band_ranges"]
assert r["weyl_estimate"] >= r["eigenpairs"], r  # P1 eigenvalues lie above the smooth ones
PY
n=$(python3 -c "import json; print(json.load(open('b.json'))['eigenpairs'] - 1)")
"$BIN/spangy" long.off --eigenpairs "$n" -q -o a.json
python3 -c "import json; j = json.load(open('a.json')); assert 'eigenpairs_rule' not in j; \
assert j['lambda_max'] < 2048 * j['lambda_1'], j['lambda_max'] / j['lambda_1']" ||
  fail "N - 1 = $n eigenpairs already reach 2048 lambda_1"
echo "spangy_band6: ok (N = $((n + 1)))"
