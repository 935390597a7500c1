# json-diff: identical files pass, a number beyond the tolerance fails with its
# path; within the tolerance passes; structure mismatches are named.
source "${BASH_SOURCE%/*}/helpers/common.sh"
cat >a.json <<'J'
{"gi": 1.2345, "bands": [{"k": 1, "power": 3.5}, {"k": 2, "power": 10.25}], "name": "demo", "runtime_s": 3.1}
J
cat >b.json <<'J'
{"name": "demo", "gi": 1.2345, "bands": [{"k": 1, "power": 3.5}, {"k": 2, "power": 10.2500103}], "runtime_s": 9.9}
J
"$BIN/json-diff" a.json a.json --rtol 0 --atol 0 -q || fail "identical files differ"
rc=0; "$BIN/json-diff" a.json b.json --rtol 1e-9 --atol 0 >out.txt || rc=$?
[ $rc -eq 1 ] || fail "exit $rc, expected 1"
grep -q '^.bands\[1\].power: 10.25 vs 10.2500103' out.txt || { cat out.txt; fail "path of the mismatch"; }
grep -q '^.runtime_s: ' out.txt || { cat out.txt; fail "runtime_s"; }
"$BIN/json-diff" a.json b.json --rtol 1e-5 --ignore runtime_s -q || fail "within tolerance"
echo '{"gi": 1.2345, "bands": [{"k": 1, "power": 3.5}]}' >c.json
rc=0; "$BIN/json-diff" a.json c.json >out.txt || rc=$?
[ $rc -eq 1 ] && grep -q '^.bands: array of 2 vs 1 elements' out.txt && grep -q '^.name: only in the first file' out.txt \
  || { cat out.txt; fail "structural report"; }
echo '{"gi": ' >bad.json
expect_error 1 "bad.json: not valid JSON" -- "$BIN/json-diff" a.json bad.json
echo ok
