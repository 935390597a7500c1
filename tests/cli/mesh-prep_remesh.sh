#!/usr/bin/env bash
# mesh-prep --remesh: a tet mesh's boundary meshed afresh at the spacing
# options. Golden: the input itself (a hand-written cube of six tets, volume
# 1000 units^3): the remeshed state has many more tets, the same shape (its
# bounding box and, within the rounding of the cube's edges, its volume) and
# no stray nodes. A tet mesh whose boundary is not a closed 2-manifold (two
# tets meeting at one vertex) is refused, naming the problem. With the shared
# data: the dHCP brain remeshed grows a short segment with contact.
. "$(dirname "$0")/helpers/common.sh"
cube_mesh > cube.mesh
$BIN/mesh-prep cube.mesh -o asis.vtu --report asis.json 2>err.txt
$BIN/mesh-prep cube.mesh --surface-spacing 0.25 -o ignored.vtu 2>err.txt
grep -q "spacing options are ignored (--remesh" err.txt || fail "no hint at --remesh for a tet mesh with spacings"
$BIN/mesh-prep cube.mesh --remesh --surface-spacing 0.25 --interior-spacing 0.5 -o re.vtu --report re.json 2>err.txt ||
  { cat err.txt; fail "--remesh failed"; }
grep -q "remeshing cube.mesh from its boundary (12 triangles of 6 tets)" err.txt || fail "no remesh message"
$PY - <<'PY' || fail "remeshed cube"
import json
a, r = json.load(open("asis.json")), json.load(open("re.json"))
assert a["tets"] == 6, a["tets"]
assert r["tets"] > 60, r["tets"]
va, vr = a["volume_input_units3"], r["volume_input_units3"]
assert abs(va - 1000) < 1e-6, va              # the cube as given
assert abs(vr - 1000) / 1000 < 0.02, vr       # remeshed: edges rounded a little
PY
# The subject frame of the remeshed state spans the same box as the input.
$BIN/surface-extract re.vtu --frame subject -q -o re.off
awk 'NR > 2 && NF == 3 { for (i = 1; i <= 3; i++) { if (!(i in lo) || $i < lo[i]) lo[i] = $i; if (!(i in hi) || $i > hi[i]) hi[i] = $i } }
  END { want_lo[1] = 100; want_lo[2] = 200; want_lo[3] = 300
        for (i = 1; i <= 3; i++) if (lo[i] < want_lo[i] - 0.05 || lo[i] > want_lo[i] + 0.3 || hi[i] > want_lo[i] + 10.05 || hi[i] < want_lo[i] + 9.7) exit 1 }' re.off ||
  fail "the remeshed cube does not span the input's box"
# Two tets meeting at one vertex: the boundary is not a 2-manifold.
cat > bow.mesh <<'M'
7
0 0 0
1 0 0
0 1 0
0 0 1
-1 0 0
0 -1 0
0 0 -1
2
1 1 2 3 4
1 1 5 6 7
0
M
expect_error 1 "bow.mesh: --remesh: its boundary surface: .*(manifold|component)" -- \
  $BIN/mesh-prep bow.mesh --remesh --surface-spacing 0.3 -o bow.vtu
[ -e bow.vtu ] && fail "bow.vtu written although refused"
if [ -f "$SHARED/data/dhcpbrain_ras_iso_fine.mesh" ]; then
  $BIN/mesh-prep "$SHARED/data/dhcpbrain_ras_iso_fine.mesh" --remesh --surface-spacing 0.06 -q -o d.vtu
  $BIN/grow d.vtu --to-ga 22.1 -q -o d1.vtu || fail "remeshed dHCP brain does not grow"
else
  echo "shared data absent: dHCP part skipped"
fi
echo "remesh ok"
