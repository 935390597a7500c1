# gi on the shared cortical surfaces: slam's area is 6436.88 mm^2 (data
# README); GI of a GIFTI surface equals GI of the same surface as .vtu, byte
# for byte; stdin gives the same numbers.
source "${BASH_SOURCE%/*}/helpers/common.sh"
need_shared slam_example_mesh.gii
need_shared lh.gii
slam=$SHARED/data/slam_example_mesh.gii
"$BIN/gi" "$slam" --format line >slam.txt
cat slam.txt
awk '{ split($2, a, "="); d = a[2] / 6436.88 - 1; if (d < 0) d = -d;
       if (d > 1e-4) { print "slam area " a[2] " != 6436.88"; exit 1 } }' slam.txt || fail "slam area"
awk '{ split($1, a, "="); if (a[2] < 0.9 || a[2] > 1.2) { print "gi " a[2]; exit 1 } }' slam.txt ||
  fail "slam GI implausible"
for f in "$slam" "$SHARED/data/lh.gii"; do
  b=$(basename "$f" .gii)
  "$BIN/gi" "$f" -o "$b-gii.json"
  "$BIN/mesh-convert" "$f" -o "$b.vtu" --quiet
  "$BIN/gi" "$b.vtu" -o "$b-vtu.json"
  same_data "$b-gii.json" "$b-vtu.json" || fail "$b: GI of .gii and .vtu differ"
  "$BIN/gi" - <"$f" >"$b-stdin.json"
  same_data "$b-gii.json" "$b-stdin.json" || fail "$b: GI from stdin differs"
  cat "$b-gii.json"
done
grep -q '"GA": null' slam_example_mesh-gii.json || fail "GA should be null for a GIFTI surface"
