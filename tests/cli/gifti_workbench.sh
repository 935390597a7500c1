#!/usr/bin/env bash
# GIFTI as Connectome Workbench and nibabel read it: a left hemisphere from
# surface-extract and spangy's per-vertex output written as .surf.gii,
# .shape.gii and .label.gii (mesh-convert --split); wb_command
# -file-information opens each (exit 0, structure CortexLeft, label names),
# and nibabel (Debian's python3-nibabel) checks values, intents, metadata and
# the label table. A plain .gii with point arrays is what Workbench refuses
# (its reason for the split). Fails, not skips, without the packages:
# scripts/deps.sh installs them.
source "${BASH_SOURCE%/*}/helpers/common.sh"
command -v wb_command >/dev/null || fail "wb_command missing (connectome-workbench: run scripts/deps.sh)"
$PY -c "import nibabel" 2>/dev/null || fail "python3-nibabel missing (run scripts/deps.sh)"

"$BIN/mesh-prep" -o s.vtu --surface-spacing 0.1 --interior-spacing 0.25 --quiet
"$BIN/surface-extract" s.vtu -o lh.surf.gii --hemisphere left --quiet
"$BIN/surface-extract" s.vtu -o lh.vtu --hemisphere left --quiet
"$BIN/surface-extract" s.vtu -o lh.gii --hemisphere left --quiet
"$BIN/spangy" lh.vtu --eigenpairs 60 --vertex-out v.vtu -o v.json --quiet
"$BIN/mesh-convert" v.vtu -o v.gii --split --labels dominant_band --quiet
"$BIN/mesh-convert" v.vtu -o v.gii --quiet  # everything in one file: the reference values
for f in v.surf.gii v.shape.gii v.label.gii; do [ -f $f ] || fail "--split did not write $f"; done

info() {  # info FILE: wb_command -file-information, which must exit 0
  wb_command -file-information "$1" >"$1.txt" 2>&1 || { cat "$1.txt"; fail "wb_command refused $1"; }
  cat "$1.txt"
}
info lh.surf.gii
grep -Eq '^Type: +Surface' lh.surf.gii.txt || fail "lh.surf.gii is not a Surface to Workbench"
grep -Eq '^Structure: +CortexLeft' lh.surf.gii.txt || fail "lh.surf.gii: structure not CortexLeft"
grep -Eq '^Surface Type \(Primary\): +Anatomical' lh.surf.gii.txt || fail "lh.surf.gii: not Anatomical"
grep -Eq '^Surface Type \(Secondary\): +Pial' lh.surf.gii.txt || fail "lh.surf.gii: not Pial"
# A mesh without a hemisphere field (shape-gen's sphere) is "Other" to
# Workbench, not "Invalid" (docs/design.md section 3.2).
"$BIN/shape-gen" icosphere --subdivisions 2 -o sphere.surf.gii --quiet
info sphere.surf.gii
grep -Eq '^Structure: +Other' sphere.surf.gii.txt || fail "sphere.surf.gii: structure not Other"
info v.surf.gii
grep -Eq '^Structure: +CortexLeft' v.surf.gii.txt || fail "v.surf.gii: structure"
info v.shape.gii
grep -Eq '^Type: +Metric' v.shape.gii.txt || fail "v.shape.gii is not a Metric"
grep -Eq '^Structure: +CortexLeft' v.shape.gii.txt || fail "v.shape.gii: structure"
grep -Eq ' mean_curvature *$' v.shape.gii.txt || fail "v.shape.gii: no map mean_curvature"
grep -Eq ' band_0 *$' v.shape.gii.txt || fail "v.shape.gii: no map band_0"
info v.label.gii
grep -Eq '^Type: +Label' v.label.gii.txt || fail "v.label.gii is not a Label file"
grep -Eq '^Structure: +CortexLeft' v.label.gii.txt || fail "v.label.gii: structure"
grep -Eq ' dominant_band *$' v.label.gii.txt || fail "v.label.gii: no map dominant_band"
grep -Eq '^ +1 +dominant_band_1 ' v.label.gii.txt || fail "v.label.gii: label 1 not named dominant_band_1"
grep -Eq '^ +-1 +dominant_band_-1 ' v.label.gii.txt || fail "v.label.gii: label -1 not named"
# Workbench decides by the double extension and refuses mixed content.
cp lh.gii mixed.surf.gii
if wb_command -file-information mixed.surf.gii >mixed.txt 2>&1; then
  echo "note: this Workbench opens a surface with per-vertex arrays"
else
  echo "as documented: Workbench refuses a .surf.gii holding per-vertex arrays"
fi

$PY - <<'PY' || fail "nibabel checks"
import json, xml.etree.ElementTree as ET
import numpy as np, nibabel as nib

def meta(obj):
    m = obj.meta
    return dict(m.items()) if hasattr(m, "items") else m.get_metadata()

surf = nib.load("v.surf.gii")
assert len(surf.darrays) == 2, len(surf.darrays)
pts, tri = surf.darrays
assert nib.nifti1.intent_codes.label[pts.intent] == "pointset"
assert nib.nifti1.intent_codes.label[tri.intent] == "triangle"
assert meta(pts)["AnatomicalStructurePrimary"] == "CortexLeft", meta(pts)
# Through spangy's .vtu the text metadata is gone; the hemisphere field stays.
assert "AnatomicalStructureSecondary" not in meta(pts)
lh = nib.load("lh.surf.gii")
assert len(lh.darrays) == 2
assert meta(lh.darrays[0])["AnatomicalStructureSecondary"] == "Pial", meta(lh.darrays[0])
assert meta(lh.darrays[0])["GeometricType"] == "Anatomical"
fm = meta(surf)
assert fm["AnatomicalStructurePrimary"] == "CortexLeft", fm
assert float(fm["hemisphere"]) == 1 and float(fm["GA"]) == 22, fm
cs = pts.coordsys
assert cs.dataspace == 0 and cs.xformspace == 0, (cs.dataspace, cs.xformspace)  # NIFTI_XFORM_UNKNOWN
assert np.array_equal(cs.xform, np.eye(4))
nv = pts.data.shape[0]
assert tri.data.min() == 0 and tri.data.max() == nv - 1

shape = nib.load("v.shape.gii")
names = [meta(d)["Name"] for d in shape.darrays]
assert "mean_curvature" in names and "band_0" in names and "dominant_band" not in names, names
for d in shape.darrays:
    assert nib.nifti1.intent_codes.label[d.intent] == "shape", d.intent
    assert d.data.shape == (nv,), d.data.shape
# Values: the same as the .vtu spangy wrote (float32 of them), via the plain .gii.
allg = nib.load("v.gii")
ref = {meta(d).get("Name"): d.data for d in allg.darrays}
for d in shape.darrays:
    assert np.array_equal(d.data, ref[meta(d)["Name"]].astype(np.float32)), meta(d)["Name"]

lab = nib.load("v.label.gii")
assert len(lab.darrays) == 1
d = lab.darrays[0]
assert nib.nifti1.intent_codes.label[d.intent] == "label"
assert d.data.dtype == np.int32 and meta(d)["Name"] == "dominant_band"
assert np.array_equal(d.data, ref["dominant_band"])
table = lab.labeltable.get_labels_as_dict()
for k in np.unique(d.data):
    assert table[int(k)] == "dominant_band_%d" % k, (k, table.get(int(k)))
for l in lab.labeltable.labels:
    assert all(0 <= c <= 1 for c in l.rgba), l.rgba
assert meta(lab)["AnatomicalStructurePrimary"] == "CortexLeft"
# Spangy's dominant bands are +-k for k >= 1.
assert all(k != 0 for k in np.unique(d.data))
print("nibabel: surf %d vertices, shape maps %s, labels %s" % (nv, names, sorted(table)))
PY

# A file nibabel writes (scanner-space transform, file metadata, a label
# table) goes through mesh-convert with all of it kept.
$PY - <<'PY' || fail "nibabel could not write the reference file"
import numpy as np, nibabel as nib
from nibabel.gifti import GiftiImage, GiftiDataArray, GiftiMetaData, GiftiLabelTable, GiftiLabel, GiftiCoordSystem
lt = GiftiLabelTable()
for k, name in ((0, "unknown"), (5, "V1 & V2")):
    l = GiftiLabel(key=k, red=0.25, green=0.5, blue=1.0, alpha=1.0); l.label = name; lt.labels.append(l)
img = GiftiImage(meta=GiftiMetaData({"Subject": "sub-01 <fetal>", "AnatomicalStructurePrimary": "CortexRight"}), labeltable=lt)
x = np.array([[1, 0, 0, -10], [0, 1, 0, 20.5], [0, 0, 1, 3], [0, 0, 0, 1]], float)
pts = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], np.float32)
tri = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]], np.int32)
img.add_gifti_data_array(GiftiDataArray(pts, intent="NIFTI_INTENT_POINTSET", datatype="NIFTI_TYPE_FLOAT32",
    coordsys=GiftiCoordSystem(dataspace=1, xformspace=3, xform=x)))
img.add_gifti_data_array(GiftiDataArray(tri, intent="NIFTI_INTENT_TRIANGLE", datatype="NIFTI_TYPE_INT32"))
img.add_gifti_data_array(GiftiDataArray(np.array([0, 5, 5, 0], np.int32), intent="NIFTI_INTENT_LABEL",
    datatype="NIFTI_TYPE_INT32", meta=GiftiMetaData({"Name": "area", "Description": "hand made"})))
nib.save(img, "nib.gii")
PY
"$BIN/mesh-convert" nib.gii -o nib2.gii --quiet
"$BIN/mesh-convert" nib.gii -o nib2.label.gii --quiet
$PY - <<'PY' || fail "metadata lost through mesh-convert"
import numpy as np, nibabel as nib
for f in ("nib2.gii", "nib2.label.gii"):
    g = nib.load(f)
    assert g.meta["Subject"] == "sub-01 <fetal>", (f, dict(g.meta))
    assert g.meta["AnatomicalStructurePrimary"] == "CortexRight"
    assert g.labeltable.get_labels_as_dict() == {0: "unknown", 5: "V1 & V2"}, g.labeltable.get_labels_as_dict()
    assert [tuple(l.rgba) for l in g.labeltable.labels] == [(0.25, 0.5, 1.0, 1.0)] * 2
    lab = [d for d in g.darrays if d.intent == 1002][0]
    assert lab.meta["Name"] == "area" and lab.meta["Description"] == "hand made", dict(lab.meta)
    assert np.array_equal(lab.data, [0, 5, 5, 0])
g = nib.load("nib2.gii")
cs = g.darrays[0].coordsys
assert (cs.dataspace, cs.xformspace) == (1, 3), (cs.dataspace, cs.xformspace)  # SCANNER_ANAT, TALAIRACH
assert np.array_equal(cs.xform, [[1, 0, 0, -10], [0, 1, 0, 20.5], [0, 0, 1, 3], [0, 0, 0, 1]]), cs.xform
assert g.darrays[0].meta["AnatomicalStructurePrimary"] == "CortexRight"
print("nibabel: transform, file metadata, label table and array metadata kept through mesh-convert")
PY
wb_command -file-information nib2.label.gii | grep -E 'Structure|V1' || fail "Workbench: nib2.label.gii"

# Read back by foldkit: metadata and the label table survive.
"$BIN/mesh-convert" lh.surf.gii -o back.gii --quiet
grep -q '<Value>CortexLeft</Value>' back.gii || fail "structure lost in a read and write"
grep -q '<Value>Pial</Value>' back.gii || fail "secondary structure lost"
echo ok
