#!/usr/bin/env bash
# mesh-prep on Tallinen's brain_simp_red.mesh (tets used as is).
source "${BASH_SOURCE%/*}/helpers/common.sh"
need_shared brain_simp_red.mesh
"$BIN/mesh-prep" "$SHARED/data/brain_simp_red.mesh" -o s.vtu --report r.json -q
$PY - <<'PY' || fail "report of brain_simp_red.mesh wrong"
import json
r = json.load(open("r.json"))
assert r["tets"] == 42981, r["tets"]
assert r["nodes"] == 8622, r["nodes"]
assert r["surface_triangles"] == 5058, r["surface_triangles"]
PY
