#!/usr/bin/env bash
# Element comparison on the slab (results/validation/ELEMENTS.md): for each
# configuration, slab-onset scans three wavelengths around the prediction
# and finds each one's onset strain (bifurcation point of a seeded mode).
# Usage: elements.sh BIN OUT RATIO ; writes OUT/r<RATIO>_<config>.csv/.json
# (then elements_table.sh BIN OUT > elements_table.tsv and elements.gp).
# A configuration whose JSON is already in OUT is skipped, so an interrupted
# scan resumes; results/validation/ELEMENTS.md lists the ones that ran.
set -euo pipefail
BIN=$1 OUT=$2 R=$3
mkdir -p "$OUT"
# lambda / h around the plane-strain prediction (8.92 h at 10, 12.8 h at 30)
case $R in
  10) L="7.6 8.9 10.7" ;;
  30) L="10.9 12.8 15.4" ;;
  *) echo "ratio 10 or 30" >&2; exit 2 ;;
esac
run() {  # name, options
  local name=$1; shift
  [ -s "$OUT/r${R}_$name.json" ] && return 0
  # shellcheck disable=SC2086
  "$BIN/slab-onset" -q -f --ratio "$R" --lambda-over-h $L --rtol 5e-3 --max-evals 6 \
    -o "$OUT/r${R}_$name.csv" --summary "$OUT/r${R}_$name.json" "$@"
}
run p1_l1_c8 --element linear --film-layers 1 --cells-x 8
run p1_l2_c8 --element linear --film-layers 2 --cells-x 8
run p1_l4_c8 --element linear --film-layers 4 --cells-x 8
run p2_l1_c8 --element quadratic --film-layers 1 --cells-x 8
run p2_l2_c8 --element quadratic --film-layers 2 --cells-x 8
run p1_l4_c16 --element linear --film-layers 4 --cells-x 16
run p1_l4_c32 --element linear --film-layers 4 --cells-x 32
run p1_l8_c16 --element linear --film-layers 8 --cells-x 16
run p1_l8_c8 --element linear --film-layers 8 --cells-x 8
run p2_l2_c8_d2 --element quadratic --film-layers 2 --cells-x 8 --depth 2
run p2_l2_c16 --element quadratic --film-layers 2 --cells-x 16
run p1_l4_c8_smooth --element linear --film-layers 4 --cells-x 8 --smooth-film
