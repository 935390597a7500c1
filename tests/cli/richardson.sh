# richardson: a ladder with a known law gives back its order and limit;
# count sizes give the same answer; bad ladders are refused with the line.
source "${BASH_SOURCE%/*}/helpers/common.sh"
# phi = 50 - 200 h^1.5 at unequal refinement ratios (1.33, 1.36, 1.375).
awk 'BEGIN { n = split("0.04 0.03 0.022 0.016", h, " ");
  for (i = 1; i <= n; i++) printf "%.17g %.17g\n", h[i], 50 - 200 * h[i] ^ 1.5 }' >ladder.txt
"$BIN/richardson" ladder.txt --format tsv -o out.tsv
# Two triples after the provenance comment and the header; the finest last.
[ "$(grep -vc '^#' out.tsv)" -eq 3 ] || fail "expected a header and 2 triples: $(cat out.tsv)"
awk -F'\t' '!/^#/ && $1 != "h_fine" { n++
  if ($7 != "converging") { print "status " $7; exit 1 }
  if ((d = $8 - 1.5) * d > 1e-16) { print "order " $8; exit 1 }
  if ((d = $9 - 50) * d > 1e-14) { print "limit " $9; exit 1 }
  last = $1 } END { if (last != "0.016") { print "finest " last; exit 1 } }' out.tsv >check.txt ||
  fail "wrong order or limit: $(cat check.txt)"
# The GCI band of the finest value contains the limit.
awk -F'\t' '!/^#/ && $1 == "0.016" { if ((50 - $4) / $4 > $11) exit 1 }' out.tsv ||
  fail "the finest GCI does not cover the limit: $(cat out.tsv)"
# JSON: the same finest triple, through a real JSON client (Debian python3).
"$BIN/richardson" ladder.txt -o out.json
/usr/bin/python3 -c '
import json, sys
j = json.load(open("out.json"))
f = j["finest"]
assert f["status"] == "converging" and abs(f["order"] - 1.5) < 1e-8, f
assert abs(f["extrapolated"] - 50) < 1e-7 and j["change_finest"] == f["rel_change"], f
assert len(j["points"]) == 4 and "foldkit" in j
' || fail "JSON finest triple wrong: $(cat out.json)"
# Cell counts N of one volume: h = N^(-1/3), so the sizes 1/N^(1/3) give the same order.
awk '{ printf "%.17g %s\n", $1 ^ -3, $2 }' ladder.txt | "$BIN/richardson" - --size count --format tsv |
  awk -F'\t' '!/^#/ && $1 != "h_fine" { o = $8 } END { d = o - 1.5; exit (d * d < 1e-12 ? 0 : 1) }' ||
  fail "--size count did not give order 1.5"
# Growing changes: diverging, no order (written as nan), exit 0 (a result, not an error).
printf '0.04 10\n0.03 12\n0.02 20\n' | "$BIN/richardson" - --format tsv | grep -q $'\tdiverging\tnan\tnan' ||
  fail "diverging ladder not reported"
# Refusals: exit 1 naming the source and line.
head -2 ladder.txt >two.txt
expect_error 1 'two.txt: need at least 3 meshes, got 2' -- "$BIN/richardson" two.txt
printf '0.04 1\n0.03 x\n0.02 3\n' >bad.txt
expect_error 1 "bad.txt:2: expected two numbers \(size and value\), got '0.03 x'" -- "$BIN/richardson" bad.txt
printf '0.04 1\n0 2\n0.02 3\n' >zero.txt
expect_error 1 'zero.txt:2: mesh size 0 is not a positive number' -- "$BIN/richardson" zero.txt
printf '0.04 1\n0.03 nan\n0.02 3\n' >nan.txt
expect_error 1 'nan.txt:2: value nan is not finite' -- "$BIN/richardson" nan.txt
printf '0.04 1\n0.02 2\n0.02 3\n' >same.txt
expect_error 1 'two meshes of the same size 0.02' -- "$BIN/richardson" same.txt
printf '1000 1\n0.5 2\n8000 3\n' >count.txt
expect_error 1 'count.txt:2: cell count 0.5 is not a number >= 1' -- "$BIN/richardson" count.txt --size count
expect_error 1 'missing.txt' -- "$BIN/richardson" missing.txt
expect_error 2 'format' -- "$BIN/richardson" ladder.txt --format xml
expect_error 2 'safety' -- "$BIN/richardson" ladder.txt --safety -1
echo ok
