#!/usr/bin/env bash
# volume-chart.sh TABLE.csv OUT.png [BIN]: one chart of volume against GA for
# every brain of TABLE (columns brain,GA,volume_ml,bll_mm, more columns
# ignored; one row per brain and GA, rows of a brain in any order) with each
# brain's quadratic fit and the study's fit 0.59 GA^2 - 12.77 GA + 53.46 ml,
# drawn by volume-fit (gnuplot). Writes OUT.png and OUT.json (volume-fit's
# per-brain fits and deviations from the study). BIN: the folder of the
# foldkit tools (default build/bin). Adding a brain = adding its rows.
set -eu
table=${1:?usage: volume-chart.sh TABLE.csv OUT.png [BIN]} out=${2:?usage}
bin=${3:-$(cd "$(dirname "$0")/.." && pwd)/build/bin}
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
head -1 "$table" | tr -d '\r' | awk -F, '{ for (i = 1; i <= NF; i++) c[$i] = i }
  END { if (!(c["brain"] && c["GA"] && c["volume_ml"] && c["bll_mm"])) {
    print "volume-chart.sh: the header must name brain, GA, volume_ml and bll_mm" > "/dev/stderr"; exit 1 } }'
# One volume-fit table per brain, in order of first appearance.
awk -F, -v dir="$tmp" 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  NF > 1 { b = $c["brain"]; f = dir "/" b ".csv"
    if (!(b in seen)) { seen[b] = 1; order[++n] = b; print "GA,volume_ml,bll_mm" > f }
    print $c["GA"] "," $c["volume_ml"] "," $c["bll_mm"] > f }
  END { for (i = 1; i <= n; i++) print order[i] > (dir "/order") }' <(tr -d '\r' < "$table")
args=()
while read -r b; do args+=(--csv "$b=$tmp/$b.csv"); done < "$tmp/order"
"$bin/volume-fit" -q -f "${args[@]}" --chart "$out" -o "${out%.png}.json"
