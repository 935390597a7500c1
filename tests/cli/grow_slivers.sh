#!/usr/bin/env bash
# Slivers: mesh-prep --no-optimise keeps tets far flatter than its sliver
# removal leaves them. grow must see it (thinnest altitude in --report), run
# at the default time step, and refuse a dt-scale that the optimised mesh of
# the same spacing accepts (results/stability/grow.md: the measured limit
# falls from 13.8 to 4.1 on such meshes).
source "${BASH_SOURCE%/*}/helpers/common.sh"
opts=(--surface-spacing 0.2 --interior-spacing 0.4)
"$BIN/mesh-prep" -q "${opts[@]}" -o opt.vtu
"$BIN/mesh-prep" -q "${opts[@]}" --no-optimise -o sliver.vtu
for m in opt sliver; do
  "$BIN/grow" -q --threads 1 $m.vtu --to-ga 22.3 -o g$m.vtu --report r$m.json ||
    fail "grow at dt-scale 1 failed on the $m mesh"
done
jq -e -s '(.[1].min_altitude_over_a < 0.25 * .[0].min_altitude_over_a) and
  (.[1].dt_scale_bound < .[0].dt_scale_bound)' ropt.json rsliver.json > /dev/null ||
  fail "sliver mesh not seen: $(jq -c '[.min_altitude_over_a, .dt_scale_bound]' ropt.json rsliver.json | tr '\n' ' ')"
# A dt-scale between the two bounds: accepted on one, refused on the other.
dts=$(jq -s '(.[0].dt_scale_bound + .[1].dt_scale_bound) / 2' ropt.json rsliver.json)
expect_error 1 "beyond the stability bound of this mesh" -- \
  "$BIN/grow" --threads 1 sliver.vtu --to-ga 22.05 -o x.vtu --dt-scale "$dts"
[ -e x.vtu ] && fail "output written after a refusal"
"$BIN/grow" -q --threads 1 opt.vtu --to-ga 22.05 -o y.vtu --dt-scale "$dts" 2> err2.txt || {
  # Beyond the optimised mesh's measured limit the blow-up guard may stop it;
  # what matters is that it was not refused before the first step.
  grep -q "beyond the stability bound" err2.txt && fail "optimised mesh refused at dt-scale $dts"
}
echo ok
