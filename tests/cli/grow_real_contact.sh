#!/usr/bin/env bash
# grow with contact on the real fetal brain meshes of the shared data, whose
# surfaces are closer than hc = 0.2 a in places at rest (684, 86 and 9
# node-triangle pairs; light surface nodes down to 0.0012 rho a^3): a short
# segment GA 22 -> 22.3 at the default time step must run, the first step must
# leave the stress-free start still (it moved a node 4.76 model units on
# brain_simp_red.mesh before the rest gaps and the mass-scaled stiffness,
# docs/design.md section 4.7), and no step may move a node by more than a
# small fraction of hc.
source "${BASH_SOURCE%/*}/helpers/common.sh"
[ -d "$SHARED/data" ] || skip "skipped: $SHARED/data absent (set FOLDKIT_SHARED)"
for f in brain_simp_red.mesh dhcpbrain_ras_iso_fine.mesh lh.gii; do need_shared "$f"; done
# per-step displacement at the end of a segment: max |v| dt, in units of hc
step_over_hc() {
  $PY -c "
import json, meshio, numpy as np
m = meshio.read('$1')
dt = json.load(open('$2'))['dt']
a = float(np.ravel(m.field_data['mesh_spacing'])[0])
print(np.linalg.norm(m.point_data['velocity'], axis=1).max() * dt / (0.2 * a))"
}
have_meshio=0
$PY -c "import meshio, numpy" 2>/dev/null && have_meshio=1
for f in brain_simp_red.mesh dhcpbrain_ras_iso_fine.mesh lh.gii; do
  "$BIN/mesh-prep" -q "$SHARED/data/$f" -o "$f.22.vtu"
  prev="$f.22.vtu"
  for ga in 22.1 22.2 22.3; do
    "$BIN/grow" -q "$prev" --to-ga $ga --thickness-mm 2.48 -o "$f.$ga.vtu" --report "r.$f.$ga.json" \
      --log "log.$f.$ga.csv" --log-every 1 2>err.txt || { cat err.txt >&2; fail "$f: grow to $ga failed"; }
    if [ "$ga" = 22.1 ]; then
      # Row of step 1: the state after one step from rest, max |x - X| in
      # model units (hc is 0.010 to 0.014 on these meshes).
      # A missing row fails too. On failure the rows and the report are
      # printed: this check failed once under ASan and never again in 8
      # reruns (results/fuzz/README.md), so a next failure must say more.
      if ! grep -v '^#' "log.$f.$ga.csv" | awk -F, 'NR == 3 { seen = 1; ok = ($6 + 0 == $6 && $6 < 1e-6) } END { exit !(seen && ok) }'; then
        head -n 6 "log.$f.$ga.csv" >&2
        cat "r.$f.$ga.json" >&2
        fail "$f: the first step moves the stress-free start (or the log has no step 1)"
      fi
    fi
    grep -v '^#' "log.$f.$ga.csv" | awk -F, 'NR > 1 && $7 != 0 { exit 1 }' || fail "$f: inverted tets by $ga"
    if [ $have_meshio = 1 ]; then
      s=$(step_over_hc "$f.$ga.vtu" "r.$f.$ga.json")
      awk -v s="$s" 'BEGIN { exit !(s < 0.05) }' || fail "$f: a node moves $s hc per step at GA $ga"
    fi
    prev="$f.$ga.vtu"
  done
done
exit 0
