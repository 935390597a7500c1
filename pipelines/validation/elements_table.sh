#!/usr/bin/env bash
# The element table of results/validation/ELEMENTS.md from the scans that
# elements.sh wrote: each OUT/r<ratio>_<config>.csv is summarised by
# `slab-onset --scan-csv` (thin-film-shaped fit of the onset against the
# wavelength, docs/design.md section 6.4). Tab-separated on stdout, one row
# per scan: config, ratio, fitted onset, its error against the plane-strain
# theory (%), fitted wavelength, its error against the theory with the film's
# reference thickness h and with the grown film's h / (1 - eps) (%), whether
# the minimum lies inside the scan, steps and CPU seconds of the scan.
# Usage: elements_table.sh BIN OUT
set -euo pipefail
BIN=$1 OUT=$2
printf 'config\tratio\tonset\tonset_err\twavelength\twl_err_h\twl_err_grown\tinside\tsteps\tcpu_s\n'
for csv in "$OUT"/r*_p*.csv; do
  name=$(basename "$csv" .csv)          # r10_p1_l4_c16
  ratio=${name%%_*}; ratio=${ratio#r}
  "$BIN/slab-onset" -q -f --ratio "$ratio" --lambda-over-h 1 --scan-csv "$csv" \
    --summary "$OUT/$name.fit.json"
  cost=$(awk -F, '!/^#/ && $1 != "lambda" { s += $5; c += $8 } END { printf "%d\t%.1f", s, c }' "$csv")
  jq -r --arg n "${name#*_}" --arg r "$ratio" --arg cost "$cost" '.fit |
    [$n, $r, (.onset_strain | tostring), (100 * .onset_error | . * 10 | round / 10 | tostring),
     (.wavelength | tostring), (100 * .wavelength_error | . * 10 | round / 10 | tostring),
     (100 * .wavelength_error_grown_film | . * 10 | round / 10 | tostring),
     (.minimum_inside | tostring), $cost] | join("\t")' "$OUT/$name.fit.json"
done
