#!/usr/bin/env bash
# results/paper/summary.json: every state's measures (table.csv), the grow
# wall seconds per state (runtimes.csv), the surface spacing per thickness,
# the volume fits (volume_fit.json) and the study's folding-power table.
# Usage: summary.sh TABLE.csv RUNTIMES.csv VOLUME_FIT.json "HI:SPACING ..."
set -euo pipefail
TABLE=$1 RUNTIMES=$2 FIT=$3 SPACINGS=$4
csv_json() {  # CSV with a header row -> JSON array of objects (numbers as numbers); '#' lines skipped
  jq -R -s 'split("\n") | map(select(length > 0 and (startswith("#") | not)) | split(",")) | .[0] as $h
    | .[1:] | map([$h, map(tonumber? // .)] | transpose | map({(.[0]): .[1]}) | add)' "$1"
}
jq -n --argjson states "$(csv_json "$TABLE")" --argjson runtimes "$(csv_json "$RUNTIMES")" \
  --slurpfile fit "$FIT" --arg spacings "$SPACINGS" '
  ($spacings | split(" ") | map(select(length > 0) | split(":") | {hi_mm: (.[0] | tonumber), surface_spacing: (.[1] | tonumber)})) as $sp
  | {units: {volume_ml: "ml", bll_mm: "mm", area_mm2: "mm^2", grow_seconds: "s, wall time of the step that made the state (mesh-prep at the first GA, else the grow segment)",
             surface_spacing: "model units (1 = 59 mm)"},
     resolution: $sp,
     states: [$states[] as $s | $s + {grow_seconds: ([$runtimes[] | select(.Hi_mm == $s.Hi_mm and .GA == $s.GA) | .seconds] | first)}],
     volume_fit: [$fit[0].sets[] | {label: .label, bll_model: .bll_model, ga_range: .ga_range, volume_fit: .volume_fit.coefficients,
                  stderr: .volume_fit.stderr, r2: .volume_fit.r2, deviation: .volume_fit.deviation}],
     total_grow_seconds: ([$runtimes[].seconds | numbers] | add)}'
