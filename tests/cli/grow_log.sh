#!/usr/bin/env bash
# grow --log: header and one row per --log-every global steps, finite values;
# the output state reads back with meshio.
source "${BASH_SOURCE%/*}/helpers/common.sh"
"$BIN/mesh-prep" -q -o s22.vtu --surface-spacing 0.2 --interior-spacing 0.4
"$BIN/grow" -q s22.vtu --to-ga 22.3 -o s.vtu --log log.full.csv --log-every 20
# Two provenance comment lines first (docs/design.md section 3.6), then the table.
[ "$(grep -c '^#' log.full.csv)" -eq 2 ] || fail "log lacks its two comment lines"
grep -v '^#' log.full.csv >log.csv
head -n1 log.csv | grep -qx "step,t,GA,kinetic_energy,elastic_energy,max_displacement,inverted_tets,contact_pairs,substep_level" \
  || fail "bad header: $(head -n1 log.csv)"
rows=$(($(wc -l <log.csv) - 1))
[ "$rows" -ge 3 ] || fail "only $rows log rows"
awk -F, 'NR > 1 { if ($1 % 20 != 0) exit 1; for (i = 1; i <= 9; i++) if ($i !~ /^-?[0-9.e+-]+$/) exit 1 }' log.csv \
  || fail "bad log row"
awk -F, 'NR == 2 && $3 != 22 { exit 1 }' log.csv || fail "first row is not at GA 22"
awk -F, 'NR > 1 && $9 != 0 { exit 1 }' log.csv || fail "sub-steps in a slow run"
# python3-meshio is installed by scripts/deps.sh: its absence is a failure.
$PY -c "import meshio" || fail "python3-meshio is missing (scripts/deps.sh installs it)"
{
  $PY -c "
import meshio, sys
m = meshio.read('s.vtu')
assert 'velocity' in m.point_data and 'contact_anchor' in m.point_data
import numpy
ga = numpy.ravel(m.field_data['GA'])
assert ga.size == 1 and abs(ga[0] - 22.3) < 1e-12, m.field_data['GA']
" || fail "meshio cannot read the output"
}
exit 0
