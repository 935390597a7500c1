#!/usr/bin/env bash
# The speed-accuracy chart of issue 13 (results/convergence/speed_accuracy.png):
# error against CPU seconds for every option measured, one curve per option,
# with the Pareto front of each panel.
#
# Panels 1-3: the default brain at 34 GW, Hi 2.48 mm (volume, GI - 1, folding
# power B4+B5+B6 at N = 1500). The error of a run is |x - x*| / |x*| against
# one best estimate x* per measure for every curve: the Richardson
# extrapolation of the three finest meshes of the dt-scale 3 ladder (FINE)
# where they converge (docs/design.md section 5.11), otherwise its finest
# value (then that run has error 0 and is not drawn). Curves: the issue-7
# spacing ladder at dt-scale 1 (GRID), its --dt-scale and --density
# variations on the 0.05 mesh, the issue-13 ladder at dt-scale 3 with
# adaptive sub-steps, and its dt-scale 1 checks.
# Panel 4: the slab (results/validation/ELEMENTS.md): the largest of the four
# errors the issue bounds (onset strain and wavelength at stiffness ratios 10
# and 30) against the CPU seconds of both scans, one curve per element option.
#
# Usage: speed_accuracy.sh BIN GRID.csv FINE.csv ELEMENTS.tsv OUT.png
set -euo pipefail
BIN=$1 GRID=$2 FINE=$3 SLAB=$4 OUT=$5
here=$(dirname "$0")

# Best estimate of measure m (volume34, gix34, fold34) and how it was found.
best() {
  local m=$1 ladder row
  ladder=$(awk -F, -v m="$m" '
    NR == 1 { for (i = 1; i <= NF; i++) { gsub(/"/, "", $i); c[$i] = i }; next }
    { gsub(/"/, "") }
    $c["hi_mm"] + 0 == 2.48 && $c["family"] == "spacing dt-scale 3" {
      v = (m == "gix34") ? $c["gi34"] - 1 : $c[m]; print $c["mesh_spacing"], v }' "$FINE" |
    sort -g | head -3)
  row=$("$BIN/richardson" - --format tsv <<<"$ladder" | awk -F'\t' '!/^#/ && $1 != "h_fine"' | head -1)
  awk -F'\t' '{ if ($7 == "converging" && $9 != "nan") print $9, "Richardson"; else print $4, "finest" }' <<<"$row"
}
read -r ref_vol how_vol < <(best volume34)
read -r ref_gix how_gix < <(best gix34)
read -r ref_fold how_fold < <(best fold34)
echo "speed_accuracy: best estimates volume $ref_vol ($how_vol), GI-1 $ref_gix ($how_gix), B4+B5+B6 $ref_fold ($how_fold)" >&2

gnuplot -e "grid='$GRID'; fine='$FINE'; slab='$SLAB'; out='$OUT.tmp.png';
  ref_vol=$ref_vol; ref_gix=$ref_gix; ref_fold=$ref_fold;
  how_vol='$how_vol'; how_gix='$how_gix'; how_fold='$how_fold'" "$here/speed_accuracy.gp"
mv "$OUT.tmp.png" "$OUT"
