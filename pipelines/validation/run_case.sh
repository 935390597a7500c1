#!/usr/bin/env bash
# One validation case: scene-slab, then grow chained over NSEG equal steps of
# model time up to T_END (GA from the inverse of t(GA), docs/design.md section 4),
# wrinkle-measure after every segment. Writes OUT/<case>.csv (one row per
# state) and OUT/<case>_profile.csv (top profile of the last state); states
# go to WORK/<case>/ (not committed).
# Usage: run_case.sh BIN OUT WORK CASE NSEG T_END "scene options" "grow options"
set -euo pipefail
BIN=$1 OUT=$2 WORK=$3 CASE=$4 NSEG=$5 TEND=$6 SCENE=$7 GROW=$8
mkdir -p "$OUT" "$WORK/$CASE"
W=$WORK/$CASE
# GA of model time t: bisection on t(GA) = 6.926e-5 GA^3 - 0.00665 GA^2 + 0.250 GA - 3.0189.
ga_of_t() {
  awk -v t="$1" 'function f(g) { return 6.926e-5*g*g*g - 0.00665*g*g + 0.250*g - 3.0189 }
    BEGIN { lo = 22; hi = 44; for (i = 0; i < 100; i++) { m = (lo + hi) / 2; if (f(m) < t) lo = m; else hi = m }
            printf "%.10f\n", (lo + hi) / 2 }'
}
# shellcheck disable=SC2086
"$BIN/scene-slab" -q -f -o "$W/s0.vtu" $SCENE
start=$(date +%s.%N)
prev=$W/s0.vtu
echo "segment,t,GA,g,strain,amplitude_rms,amplitude_half_range,dominant_mode,wavelength,wavelength_interpolated,max_turn_deg,thickening,film_thickness,length,wall_s" >"$W/rows.csv"
for i in $(seq 1 "$NSEG"); do
  t=$(awk -v i="$i" -v n="$NSEG" -v e="$TEND" 'BEGIN { printf "%.10f", e * i / n }')
  ga=$(ga_of_t "$t")
  # shellcheck disable=SC2086
  "$BIN/grow" -q -f --threads 1 "$prev" --to-ga "$ga" -o "$W/s$i.vtu" $GROW
  "$BIN/wrinkle-measure" -q -f "$W/s$i.vtu" -o "$W/m$i.json" --profile "$W/p$i.csv"
  now=$(date +%s.%N)
  jq -r --arg i "$i" --arg w "$(awk -v a="$start" -v b="$now" 'BEGIN { printf "%.2f", b - a }')" \
    '[$i, .t, .GA, .g, .strain, .amplitude_rms, .amplitude_half_range, .dominant_mode, .wavelength,
      .wavelength_interpolated, .max_turn_deg, .thickening, .film_thickness, .length, $w] | @csv' \
    "$W/m$i.json" >>"$W/rows.csv"
  [ "$i" -gt 1 ] && rm -f "$prev"
  prev=$W/s$i.vtu
done
cp "$W/p$NSEG.csv" "$OUT/${CASE}_profile.csv"
mv "$W/rows.csv" "$OUT/$CASE.csv"
