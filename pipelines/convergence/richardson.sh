#!/usr/bin/env bash
# Discretisation error of every spacing ladder in runs.csv (docs/design.md
# section 5.11): for each thickness and family whose name starts with
# "spacing" and that has at least three meshes, and for each measure, the
# three finest meshes through `richardson` (h = the model mesh spacing): the
# change between the two finest, the observed order, the extrapolated value
# and the GCI of the finest value. Markdown on stdout.
# Usage: richardson.sh BIN runs.csv
set -euo pipefail
BIN=$1 RUNS=$2
measures="volume34 gix29 gix34 fold29 fold34"
# One "hi|family" key per ladder, in the order of runs.csv.
keys=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) { gsub(/"/, "", $i); c[$i] = i }; next }
  { gsub(/"/, ""); f = $c["family"]; if (f !~ /^spacing/) next
    k = $c["hi_mm"] "|" f; if (!(k in n)) order[++m] = k; n[k]++ }
  END { for (i = 1; i <= m; i++) if (n[order[i]] >= 3) print order[i] }' "$RUNS")
echo "| Hi mm | ladder | measure | meshes a (finest 3) | values | change of the finest | status | order p | extrapolated | GCI of the finest |"
echo "|---:|---|---|---|---|---:|---|---:|---:|---:|"
while IFS='|' read -r hi fam; do
  [ -n "$hi" ] || continue
  for m in $measures; do
    ladder=$(awk -F, -v hi="$hi" -v fam="$fam" -v m="$m" '
      NR == 1 { for (i = 1; i <= NF; i++) { gsub(/"/, "", $i); c[$i] = i }; next }
      { gsub(/"/, "") }
      $c["hi_mm"] + 0 == hi + 0 && $c["family"] == fam {
        if (m ~ /^gix/) { v = $c["gi" substr(m, 4)] - 1 } else v = $c[m]
        printf "%s %s\n", $c["mesh_spacing"], v }' "$RUNS" | sort -g | head -3)
    "$BIN/richardson" - --format tsv <<<"$ladder" | awk -F'\t' -v hi="$hi" -v fam="$fam" -v m="$m" '
      /^#/ || $1 == "h_fine" { next }
      function f(x, fmt) { return x == "nan" ? "-" : sprintf(fmt, x) }
      { printf "| %s | %s | %s | %.4f, %.4f, %.4f | %.4g, %.4g, %.4g | %.1f%% | %s | %s | %s | %s |\n",
          hi, fam, m, $1, $2, $3, $4, $5, $6, 100 * $10, $7, f($8, "%.2f"), f($9, "%.4g"),
          ($11 == "nan" ? "-" : sprintf("%.1f%%", 100 * $11)) }'
  done
done <<<"$keys"
