# The convergence pipeline's collection and Richardson table
# (pipelines/convergence/collect.sh, richardson.sh) on made-up runs whose
# measures follow known laws: a dt-scale 3 ladder is its own family with its
# own finest reference, and the table gives back the order of the law.
source "${BASH_SOURCE%/*}/helpers/common.sh"
root=$(cd "${BASH_SOURCE%/*}/../.." && pwd)
# run NAME SPACING DT [HC_MM]: GI - 1 = 0.8 - 40 a^2 and B4+B5+B6 = 1000 - 5e4 a^1.5
# at 34 GW (B6 null at 29 GW: counted 0), volume 200 + a.
run() {
  jq -n --arg c "$1" --argjson s "$2" --argjson dt "$3" --argjson hc "${4:-null}" '
    {case: $c, hi_mm: 2.48, spacing: $s, dt_scale: $dt, density: 0.01, hc_mm: $hc, mesh_spacing: $s,
     tets: 1000, nodes: 300, steps34: 10, cpu29_s: 1, cpu34_s: (0.01 / ($s * $s)), inverted34: 0,
     ga29: {volume_ml: 100, gi: 1.1, B4: 1, B5: 2, B6: null},
     ga34: {volume_ml: (200 + $s), gi: (1.8 - 40 * $s * $s),
            B4: (600 - 3e4 * pow($s; 1.5)), B5: (300 - 1.5e4 * pow($s; 1.5)),
            B6: (100 - 5e3 * pow($s; 1.5))}}' >"$1.json"
}
run H2.48_s0.04 0.04 1
run H2.48_s0.03 0.03 1
run H2.48_s0.032_dt3 0.032 3
run H2.48_s0.024_dt3 0.024 3
run H2.48_s0.018_dt3 0.018 3
# A finer run with a fixed contact distance is a ladder of its own, not the
# dt-scale 3 ladder's reference.
run H2.48_s0.015_dt3_hc0.12 0.015 3 0.12
bash "$root/pipelines/convergence/collect.sh" ./*.json >runs.csv
# Families and references: the dt-scale 3 rows against their own finest (0.018).
awk -F, 'NR > 1 { gsub(/"/, ""); print $1, $2, $15 }' runs.csv >fam.txt
grep -qx 'H2.48_s0.024_dt3 spacing dt-scale 3 H2.48_s0.018_dt3' fam.txt ||
  fail "dt-scale 3 ladder not its own family: $(cat fam.txt)"
grep -qx 'H2.48_s0.015_dt3_hc0.12 spacing dt-scale 3 hc 0.12 mm H2.48_s0.015_dt3_hc0.12' fam.txt ||
  fail "fixed-hc run not its own family: $(cat fam.txt)"
grep -qx 'H2.48_s0.04 spacing H2.48_s0.03' fam.txt || fail "dt-scale 1 reference wrong: $(cat fam.txt)"
pipelines_out=$(bash "$root/pipelines/convergence/richardson.sh" "$BIN" runs.csv)
echo "$pipelines_out" >table.md
# The dt-scale 3 ladder (three meshes): GI - 1 of order 2, folding power of
# order 1.5, both converging; the dt-scale 1 pair (two meshes) has no row.
grep -q '| 2.48 | spacing dt-scale 3 | gix34 | .* | converging | 2.00 | 0.8 |' table.md ||
  fail "GI - 1 row wrong: $(grep gix34 table.md)"
grep -q '| 2.48 | spacing dt-scale 3 | fold34 | .* | converging | 1.50 | 1000 |' table.md ||
  fail "folding power row wrong: $(grep fold34 table.md)"
grep -q '| spacing |' table.md && fail "a two-mesh ladder got a row: $(cat table.md)"
# The speed-accuracy chart measures every run against the Richardson limits
# of the dt-scale 3 ladder: the laws' limits 200 ml, 0.8 and 1000.
bash "$root/pipelines/convergence/speed_accuracy.sh" "$BIN" runs.csv runs.csv \
  "$root/results/validation/elements_table.tsv" chart.png 2>refs.txt
grep -Eq 'volume 200(\.0*)? \(Richardson\), GI-1 0\.8(0*[0-9]?)? \(Richardson\), B4\+B5\+B6 1000(\.0*[0-9]?)? \(Richardson\)' refs.txt ||
  fail "speed-accuracy references wrong: $(cat refs.txt)"
[ "$(head -c 4 chart.png | od -An -c | tr -d ' ')" = "211PNG" ] || fail "chart.png is not a PNG"
echo ok
