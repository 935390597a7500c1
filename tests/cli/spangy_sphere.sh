#!/usr/bin/env bash
# spangy on a UV sphere (OFF from uv_sphere, helpers/common.sh): JSON keys,
# eigenpair file round trip, --threads independence, vertex output readable
# by meshio.
source "${BASH_SOURCE%/*}/helpers/common.sh"

uv_sphere 16 24 10 > sphere.off

"$BIN/spangy" sphere.off --eigenpairs 150 -o a.json --eigen-out eig.bin --vertex-out v.vtu -q
for key in vertices area_mm2 eigenpairs lambda_1 lambda_max band_ranges band_wavelength_mm \
  band_power relative_power folding_power parcels sum_c2 integral_h2 timings_s; do
  grep -q "\"$key\"" a.json || fail "key $key missing from JSON"
done
grep -q '"vertices": 362' a.json || fail "vertex count"
# Same spectrum from the saved eigenpairs, and with one or two threads.
"$BIN/spangy" sphere.off --eigen-in eig.bin -o b.json -q
"$BIN/spangy" sphere.off --eigenpairs 150 --threads 1 -o c.json -q
"$BIN/spangy" sphere.off --eigenpairs 150 --threads 2 --slice-eigenpairs 40 -o d.json -q
"$BIN/spangy" sphere.off --eigenpairs 150 --threads 1 --slice-eigenpairs 40 -o e.json -q
strip() { sed -n '/"band_power"/,/"parcels"/p' "$1"; }
[ "$(strip a.json)" = "$(strip b.json)" ] || fail "--eigen-in changed the band powers"
[ "$(strip a.json)" = "$(strip c.json)" ] || fail "--threads 1 changed the band powers"
[ "$(strip d.json)" = "$(strip e.json)" ] || fail "--threads changed the sliced band powers"
# A sphere: nearly all power in B0 (H constant up to discretisation).
b0=$(sed -n '/"band_power"/{n;p}' a.json | tr -d ' ,')
awk -v b0="$b0" 'BEGIN { exit !(b0 > 12.0 && b0 < 13.2) }' || fail "B0 power $b0, expected ~ 4 pi"
# Refuses an eigenpair file made for another mesh.
uv_sphere 16 24 11 > other.off
expect_error 1 "different mesh" -- "$BIN/spangy" other.off --eigen-in eig.bin -q
# Outputs are never overwritten silently.
expect_error 2 "exists" -- "$BIN/spangy" sphere.off --eigenpairs 20 -o a.json
# python3-meshio is installed by scripts/deps.sh: its absence is a failure.
$PY -c "import meshio" || fail "python3-meshio is missing (scripts/deps.sh installs it)"
{
  $PY -c "
import meshio, sys
m = meshio.read('v.vtu')
d = m.point_data
assert len(m.points) == 362
for k in ['mean_curvature', 'dominant_band', 'band_0', 'band_1']:
    assert k in d, k
assert d['dominant_band'].dtype.kind == 'i', d['dominant_band'].dtype
" || fail "meshio cannot read the vertex output"
}
echo ok
