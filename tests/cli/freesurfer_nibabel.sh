#!/usr/bin/env bash
# FreeSurfer surfaces and curv files written by nibabel (not by foldkit) are
# read by mesh-convert with the same values; a surface written by
# mesh-convert --mesh-format freesurfer is read by nibabel.
source "${BASH_SOURCE%/*}/helpers/common.sh"
$PY -c "import nibabel" 2>/dev/null || fail "python3-nibabel missing (run scripts/deps.sh)"
"$BIN/shape-gen" icosphere --subdivisions 2 --radius 30 -o ico.off --quiet
$PY - <<'PY' || fail "nibabel could not write the FreeSurfer files"
import numpy as np, nibabel.freesurfer as fs
lines = open("ico.off").read().split()
nv, nf = int(lines[1]), int(lines[2])
v = np.array(lines[4:4 + 3 * nv], float).reshape(nv, 3)
f = np.array(lines[4 + 3 * nv:], int).reshape(nf, 4)[:, 1:]
v[:, 0] += 0.1 * np.arange(nv)  # not symmetric: catches any reordering
fs.write_geometry("lh.white", v.astype(np.float32), f.astype(np.int32))
fs.write_morph_data("lh.sulc", (np.arange(nv) * 0.25 - 3).astype(np.float32))
np.save("v.npy", v.astype(np.float32)); np.save("f.npy", f)
PY
"$BIN/mesh-convert" lh.white --curv lh.sulc -o lh.gii --summary --quiet 2>summary.txt
grep -q "^162 points 320 cells triangles" summary.txt || { cat summary.txt; fail "summary"; }
"$BIN/mesh-convert" lh.white -o lh.pial --mesh-format freesurfer --quiet
$PY - <<'PY' || fail "values differ"
import numpy as np, nibabel as nib, nibabel.freesurfer as fs
v, f = np.load("v.npy"), np.load("f.npy")
g = nib.load("lh.gii")
arr = {d.meta.get("Name", ""): d.data for d in g.darrays if d.intent not in (1008, 1009)}
pts = [d for d in g.darrays if d.intent == 1008][0]
tri = [d for d in g.darrays if d.intent == 1009][0]
assert np.array_equal(pts.data, v), "coordinates"
# Orientation may be repaired on read: compare the faces as vertex sets.
key = lambda t: sorted(map(tuple, np.sort(t, axis=1)))
assert key(tri.data) == key(f), "faces"
assert np.array_equal(arr["sulc"], np.arange(len(v)) * 0.25 - 3), "curv values"
assert pts.meta["AnatomicalStructurePrimary"] == "CortexLeft"
assert pts.meta["AnatomicalStructureSecondary"] == "GrayWhite"
v2, f2 = fs.read_geometry("lh.pial")
assert np.array_equal(v2, v) and key(f2) == key(f), "foldkit's FreeSurfer surface"
print("FreeSurfer via nibabel: %d vertices, %d faces, sulc and geometry exact" % (len(v), len(f)))
PY
echo ok
