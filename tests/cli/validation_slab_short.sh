#!/usr/bin/env bash
# A tiny slab scene grown a few hundred steps: grow accepts it (velocity_mask,
# plane strain), wrinkle-measure reports finite numbers and the strain of the
# growth law, and the fixed bottom and plane-strain y stay put.
source "${BASH_SOURCE%/*}/helpers/common.sh"
"$BIN/scene-slab" -q -o s0.vtu --nx 24 --nz 6 --spacing 0.01 --amplitude 1e-4 --growth-normal y
# dt = 0.05 sqrt(0.01 * 0.01^2 / 5) = 2.236e-5; GA 22.2 is t = 0.0114, about 510 steps.
"$BIN/grow" -q s0.vtu --to-ga 22.2 -o s1.vtu --threads 1 --thickness-mm 1.18 --thickening-mm 0 \
  --alpha 2 --mu-grey 1 --mu-white 0.1 --no-contact
"$BIN/wrinkle-measure" -q s1.vtu -o m.json --profile p.csv
jq -e '[.t, .g, .strain, .amplitude_rms, .wavelength, .max_turn_deg, .thickening]
       | all(type == "number" and (isinfinite | not) and (isnan | not))' m.json >/dev/null \
  || fail "non-finite measure: $(cat m.json)"
# strain = 1 - 1/g with g = 1 + alpha t gm(0)
jq -e '(.g - (1 + 2 * .t / (1 + (-10 | exp)))) | fabs < 1e-12' m.json >/dev/null || fail "bad g: $(cat m.json)"
jq -e '(.strain - (1 - 1 / .g)) | fabs < 1e-12' m.json >/dev/null || fail "bad strain"
jq -e '.top_nodes == 25 and (.length - 0.24 | fabs) < 1e-12 and .thickening > 0' m.json >/dev/null \
  || fail "bad profile: $(cat m.json)"
[ "$(grep -vc "^#" p.csv)" -eq 26 ] || fail "profile has $(grep -vc "^#" p.csv) lines besides its provenance"
if $PY -c "import meshio" 2>/dev/null; then
  $PY - <<'PY' || fail "boundary conditions violated"
import meshio, numpy as np
m = meshio.read('s1.vtu')
X = m.point_data['reference_position']; x = m.points
assert np.abs(x[:, 1] - X[:, 1]).max() == 0          # plane strain
bottom = X[:, 2] < 1e-12
assert np.abs(x[bottom] - X[bottom]).max() == 0      # fixed bottom
ends = (X[:, 0] < 1e-12) | (X[:, 0] > 0.24 - 1e-12)
assert np.abs(x[ends, 0] - X[ends, 0]).max() == 0    # rollers
assert np.abs(x - X).max() > 0                       # it did grow
PY
fi
exit 0
