#!/usr/bin/env bash
# slab-onset on a tiny mirror cell: growth rates change sign across the
# onset, and the graded, sharp-film, mirror-cell scene-slab options write a
# state grow accepts.
source "${BASH_SOURCE%/*}/helpers/common.sh"
"$BIN/slab-onset" -q -o r.csv --ratio 10 --lambda-over-h 8.9 --film-layers 1 --cells-x 4 \
  --depth 0.5 --duration 1 --rates-at 0.02 0.3
awk -F, 'NR==2 && $3 >= 0 {exit 1} NR==3 && $3 <= 0 {exit 1}' r.csv || fail "rates: $(cat r.csv)"
"$BIN/scene-slab" -q -o s0.vtu --nx 8 --nz 4 --spacing 0.02 --amplitude 0 --growth-normal y \
  --film-layers 4 --film-thickness 0.02 --sharp-film --mirror-cells
"$BIN/grow" -q s0.vtu --to-ga 22.05 -o s1.vtu --threads 1 --thickness-mm 590 --thickening-mm 0 \
  --alpha 2 --mu-grey 1 --mu-white 0.1 --no-contact
"$BIN/scene-slab" -q -o bad.vtu --nx 8 --nz 4 --sharp-film 2>err.txt && fail "sharp film without layers accepted"
exit 0
