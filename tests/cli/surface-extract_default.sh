# surface-extract on the default brain: GA 22 and two short grow segments.
# The zoom makes the measured BLL equal the model BLL (volume-fit --check-bll
# 1e-9, both models from the same states); `surface-extract -o - | gi -`
# works; hemispheres are closed (volume-fit refuses open surfaces) and their
# volumes add up to the whole; meshio reads the output.
source "${BASH_SOURCE%/*}/helpers/common.sh"
"$BIN/mesh-prep" -o s22.vtu --surface-spacing 0.1 --interior-spacing 0.25 --quiet
"$BIN/grow" s22.vtu --to-ga 22.1 -o s22.1.vtu --quiet
"$BIN/grow" s22.1.vtu --to-ga 22.2 -o s22.2.vtu --quiet
for g in 22 22.1 22.2; do
  for m in wang tallinen; do
    "$BIN/surface-extract" s$g.vtu -o $m-$g.vtu --bll-model $m --quiet
  done
  for h in left right; do
    "$BIN/surface-extract" s$g.vtu -o $h-$g.vtu --hemisphere $h --quiet
  done
done
"$BIN/surface-extract" s22.vtu -o - --quiet | "$BIN/gi" - --format line >pipe.txt
"$BIN/gi" wang-22.vtu --format line >file.txt
cmp pipe.txt file.txt || fail "gi of the piped surface differs"
"$BIN/surface-extract" s22.2.vtu -o t1.vtu --threads 1 --quiet
"$BIN/surface-extract" s22.2.vtu -o t2.vtu --threads 2 --hemisphere both --quiet
same_data t1.vtu t2.vtu || fail "output depends on --threads"
cat file.txt
"$BIN/volume-fit" --set wang wang-22.vtu wang-22.1.vtu wang-22.2.vtu \
  --set tallinen tallinen-22.vtu tallinen-22.1.vtu tallinen-22.2.vtu \
  --check-bll 1e-9 -o fit.json --csv-out fit.csv
cat fit.csv
# Volumes of the two models at one GA scale as the cube of the BLL ratio.
awk -F, 'NR > 1 { v[$1, $3] = $4; b[$1, $3] = $5 }
  END { r = b["wang", 22.2] / b["tallinen", 22.2];
        d = v["wang", 22.2] / v["tallinen", 22.2] / (r * r * r) - 1; if (d < 0) d = -d;
        if (d > 1e-9) { print "volume ratio off by " d; exit 1 } }' <(grep -v '^#' fit.csv) || fail "zoom scaling"
"$BIN/volume-fit" --set left left-22.vtu left-22.1.vtu left-22.2.vtu \
  --set right right-22.vtu right-22.1.vtu right-22.2.vtu --csv-out hemi.csv -o hemi.json
awk -F, 'NR > 1 { s[$3] += $4 } END { for (g in s) printf "%s %.17g\n", g, s[g] }' <(grep -v '^#' hemi.csv) | sort >sum.txt
awk -F, 'NR > 1 && $1 == "wang" { print $3, $4 }' <(grep -v '^#' fit.csv) | sort >whole.txt
paste sum.txt whole.txt | awk '{ d = $2 / $4 - 1; if (d < 0) d = -d; if (d > 1e-9) { print; exit 1 } }' ||
  fail "hemisphere volumes do not add up to the whole brain"
if "$PY" -c "import meshio" 2>/dev/null; then
  "$PY" -c "
import meshio
for f in ('wang-22.vtu', 'left-22.2.vtu'):
    m = meshio.read(f)
    assert m.cells[0].type == 'triangle' and len(m.points) > 100, f
    assert 'zoom' in m.field_data and 'volume_ml' in m.field_data, f
print('meshio reads the surfaces')" || fail "meshio cannot read the surfaces"
fi
