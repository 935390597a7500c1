#!/usr/bin/env bash
# grow: adaptive sub-steps (docs/design.md section 4.8). On the 0.2 mesh at
# --dt-scale 14.8 (beyond the measured limit 14.3, below the refusal bound)
# a whole-step run stops with the displacement guard (grow_blowup.sh); with
# sub-steps it completes, the report counts the sub-stepped base steps and
# the log marks them, segments chain to the bytes of the continuous run and
# the thread count changes no byte. (The failure at the level cap is tested
# in test_simulation.)
source "${BASH_SOURCE%/*}/helpers/common.sh"
"$BIN/mesh-prep" -q -o s22.vtu --surface-spacing 0.2 --interior-spacing 0.4
expect_error 1 "numerical failure at step [0-9]+ \(GA 2[0-9.]+\): largest node displacement in one step" -- \
  "$BIN/grow" s22.vtu --to-ga 26 -o x.vtu --dt-scale 14.8 --threads 1 --max-substep-level 0
"$BIN/grow" -q s22.vtu --to-ga 26 -o whole.vtu --dt-scale 14.8 --threads 1 --report r.json \
  --log log.csv --log-every 1
[ -s whole.vtu ] || fail "no output with sub-steps"
$PY - <<'PY' || fail "report: $(cat r.json)"
import json
r = json.load(open("r.json"))
assert r["steps"] == 33, r["steps"]
assert 1 <= r["substepped_steps"] < r["steps"], r
assert r["substeps"] >= 2 * r["substepped_steps"], r
assert r["substep_level_max"] >= 1, r
assert 22 < r["substep_GA_first"] <= r["substep_GA_last"] < 26, r
assert r["max_base_step_displacement_over_a"] > 0.05, r
assert 0 < r["deformed_bound_ratio_min"] <= 1, r
PY
# Rows only: the two provenance comments and the header are not steps.
n=$(grep -v '^#' log.csv | awk -F, 'NR > 1 && $9 > 0' | wc -l)
[ "$n" = "$($PY -c 'import json; print(json.load(open("r.json"))["substepped_steps"])')" ] ||
  fail "log marks $n sub-stepped steps"
# The output is the base grid's step closest to t(26), as without sub-steps.
$PY -c "
import meshio, numpy
m = meshio.read('whole.vtu')
assert int(numpy.ravel(m.field_data['step'])[0]) == 33
" || fail "output not on the base grid"
"$BIN/grow" -q s22.vtu --to-ga 24 -o s24.vtu --dt-scale 14.8 --threads 2
"$BIN/grow" -q s24.vtu --to-ga 26 -o chained.vtu --threads 1
same_data whole.vtu chained.vtu || fail "segments 22 -> 24 -> 26 differ from 22 -> 26"
"$BIN/grow" -q s22.vtu --to-ga 26 -o t2.vtu --dt-scale 14.8 --threads 2
same_data whole.vtu t2.vtu || fail "--threads 2 differs from --threads 1"
expect_error 2 "max-substep-level" -- "$BIN/grow" s22.vtu --to-ga 26 -o x.vtu --max-substep-level 7
exit 0
