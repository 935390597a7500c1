#!/usr/bin/env bash
# grow: self-contact stops interpenetration, and a contact penalty far too
# stiff for the time step blows up loudly. Scene: the default brain at
# surface spacing 0.1 with fast growth (--alpha 8, Hi 4.5 mm, Hi/a 0.78),
# which folds into contact by 28 GW (results/stability/grow.md: 33
# intersecting triangle pairs without contact, none with it).
source "${BASH_SOURCE%/*}/helpers/common.sh"
"$BIN/mesh-prep" -q -o s22.vtu --surface-spacing 0.1
G=("$BIN/grow" -q --threads 1 s22.vtu --alpha 8 --thickness-mm 4.5)
# Without --quiet where warnings are looked for (--quiet silences them).
L=("$BIN/grow" --threads 1 s22.vtu --alpha 8 --thickness-mm 4.5)
pairs() {
  "$BIN/surface-extract" -q "$1" -o "$1.surf.vtu"
  "$BIN/surface-check" "$1.surf.vtu" | jq .self_intersecting_pairs
}
"${G[@]}" --to-ga 28 --no-contact -o off.vtu
"${L[@]}" --to-ga 28 -o on.vtu --report on.json 2>err.txt
grep -q "warning" err.txt && fail "default contact warns: $(cat err.txt)"
# The report counts the proximity-list work (docs/design.md section 4.7):
# the first anchor is a full rebuild, and a folding run re-lists pairs.
jq -e '.contact_rebuilds >= 1 and (.contact_rebuilds + .contact_updates) >= 2 and
  .contact_reanchored_nodes >= .contact_rebuilds' on.json > /dev/null ||
  fail "contact counts in the report: $(jq -c '{contact_rebuilds, contact_updates, contact_reanchored_nodes}' on.json)"
# ... and times the steps' contact work: a part of the loop, its share the ratio.
jq -e '.contact_wall_s > 0 and .contact_wall_s < .wall_s and
  ((.contact_share - .contact_wall_s / .wall_s) | fabs) < 1e-12' on.json > /dev/null ||
  fail "contact time in the report: $(jq -c '{wall_s, contact_wall_s, contact_share}' on.json)"
"$BIN/grow" -q --threads 1 s22.vtu --to-ga 22.05 --no-contact -o nc.vtu --report nc.json
jq -e '.contact_rebuilds == 0 and .contact_updates == 0 and .contact_reanchored_nodes == 0 and
  .contact_wall_s == 0 and .contact_share == 0' nc.json > /dev/null ||
  fail "contact counts without contact: $(jq -c . nc.json)"
off=$(pairs off.vtu) on=$(pairs on.vtu)
[ "$off" -gt 0 ] || fail "no interpenetration without contact ($off pairs): the scene does not fold"
[ "$on" -eq 0 ] || fail "$on intersecting triangle pairs with contact on"
# kc 10000 (kc dt_scale^2 far above 300): warned, then, with every step
# taken whole (sub-steps, docs/design.md section 4.8, rescue it), the blow-up error.
expect_error 1 "numerical failure at step [0-9]+ \(GA 2[0-9.]+\)" -- \
  "${L[@]}" --to-ga 28 --contact-stiffness 10000 -o x.vtu --max-substep-level 0
grep -q "warning: --contact-stiffness 10000 with --dt-scale 1: kc dt_scale^2 is above 300" err.txt ||
  fail "no stiffness warning: $(cat err.txt)"
[ -e x.vtu ] && fail "output written after a blow-up"
# Too soft a penalty is warned about.
"${L[@]}" --to-ga 22.05 --contact-stiffness 0.1 -o soft.vtu 2>err.txt
grep -q "warning: --contact-stiffness 0.1 is below 1" err.txt || fail "no softness warning"
exit 0
