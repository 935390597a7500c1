#!/usr/bin/env bash
# One convergence run as a JSON object: its settings, cost (CPU and wall
# seconds of mesh-prep and both grow segments), mesh size, steps, and the
# measures at 29 and 34 GW from its study-table CSV (an empty cell, e.g. B6
# when N eigenpairs do not reach band 6, becomes null).
# HC_MM: grow --contact-distance-mm of the run (empty: 0.2 a, stored null).
# Usage: run_json.sh DIR CASE HI SPACING DT_SCALE DENSITY [HC_MM]
set -euo pipefail
D=$1 CASE=$2 HI=$3 SPACING=$4 DT=$5 RHO=$6 HC=${7:-null}
# /usr/bin/time -f "%e %U %S": wall user sys
cpu() { awk 'END { printf "%.3f", $2 + $3 }' "$1"; }
wall() { awk 'END { printf "%.3f", $1 }' "$1"; }
# A 29 -> 32 -> 34 run (SET=fine): the 29 -> 32 segment's cost, 0 without one.
g32() { if [ -f "$D/grow32.time" ]; then "$1" "$D/grow32.time"; else echo 0; fi; }
row() {  # GA -> JSON object of the table row (nothing when the table has none)
  awk -F, -v ga="$1" 'NR == 1 { for (i = 1; i <= NF; i++) h[i] = $i; next }
    $2 + 0 == ga + 0 { printf "{"; for (i = 1; i <= NF; i++) printf "%s\"%s\": %s", (i > 1 ? ", " : ""), h[i], ($i == "" ? "null" : $i); printf "}" }' <(grep -v '^#' "$D/table.csv")
}
jq -n --arg case "$CASE" --argjson hi "$HI" --argjson spacing "$SPACING" --argjson dt "$DT" \
  --argjson rho "$RHO" --argjson hc "$HC" --argjson r29 "$(cat "$D/grow29.json")" --argjson r34 "$(cat "$D/grow34.json")" \
  --argjson prep_cpu "$(cpu "$D/prep.time")" --argjson prep_wall "$(wall "$D/prep.time")" \
  --argjson g29_cpu "$(cpu "$D/grow29.time")" --argjson g34_cpu "$(cpu "$D/grow34.time")" \
  --argjson g29_wall "$(wall "$D/grow29.time")" --argjson g34_wall "$(wall "$D/grow34.time")" \
  --argjson g32_cpu "$(g32 cpu)" --argjson g32_wall "$(g32 wall)" --argjson m32 "$(r=$(row 32); echo "${r:-null}")" \
  --argjson m29 "$(row 29)" --argjson m34 "$(row 34)" '
  {case: $case, hi_mm: $hi, spacing: $spacing, dt_scale: $dt, density: $rho, hc_mm: $hc,
   mesh_spacing: $r29.mesh_spacing, tets: $r29.tets, nodes: $r29.nodes, dt: $r29.dt,
   steps29: $r29.step_to, steps34: $r34.step_to,
   inverted34: $r34.inverted_tets,
   cpu29_s: ($prep_cpu + $g29_cpu), cpu34_s: ($prep_cpu + $g29_cpu + $g32_cpu + $g34_cpu),
   wall29_s: ($prep_wall + $g29_wall), wall34_s: ($prep_wall + $g29_wall + $g32_wall + $g34_wall),
   ga29: $m29, ga34: $m34} + (if $m32 == null then {} else {ga32: $m32} end)'
