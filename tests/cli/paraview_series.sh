#!/usr/bin/env bash
# ParaView time series: surfaces at three GAs, collected by `series` into a
# .pvd in another folder; Debian's python3-vtk9 reads the collection
# (vtkPVDReader is ParaView's, not VTK's: the pvd XML is parsed and each file
# read with vtkXMLUnstructuredGridReader) and gets the GAs as the time steps,
# and each file's TimeValue field equal to its GA. Fails, not skips, without
# the package: scripts/deps.sh installs it.
source "${BASH_SOURCE%/*}/helpers/common.sh"
$PY -c "import vtk" 2>/dev/null || fail "python3-vtk9 missing (run scripts/deps.sh)"
"$BIN/mesh-prep" -o s22.vtu --surface-spacing 0.1 --interior-spacing 0.25 --quiet
"$BIN/grow" s22.vtu --to-ga 22.1 -o s22.1.vtu --quiet
"$BIN/grow" s22.1.vtu --to-ga 22.2 -o s22.2.vtu --quiet
mkdir -p surf pvd
for g in 22.2 22 22.1; do "$BIN/surface-extract" s$g.vtu -o surf/surface-GA$g.vtu --quiet; done
# Given out of order: the collection is in increasing time.
"$BIN/series" surf/surface-GA22.2.vtu surf/surface-GA22.vtu surf/surface-GA22.1.vtu -o pvd/series.pvd
cat pvd/series.pvd
grep -q 'file="../surf/surface-GA22.vtu"' pvd/series.pvd || fail "file= not relative to the .pvd"
# States carry GA too.
"$BIN/series" s22.vtu s22.1.vtu -o states.pvd --quiet
$PY - <<'PY' || fail "vtk checks"
import os, xml.etree.ElementTree as ET
import vtk
def read(path):
    r = vtk.vtkXMLUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    return r.GetOutput()
for pvd, want in (("pvd/series.pvd", [22, 22.1, 22.2]), ("states.pvd", [22, 22.1])):
    root = ET.parse(pvd).getroot()
    assert root.get("type") == "Collection", root.attrib
    sets = root.find("Collection").findall("DataSet")
    times = [float(d.get("timestep")) for d in sets]
    assert times == want, (pvd, times)
    for d, t in zip(sets, times):
        g = read(os.path.join(os.path.dirname(pvd), d.get("file")))
        assert g.GetNumberOfPoints() > 0 and g.GetNumberOfCells() > 0, d.get("file")
        fd = g.GetFieldData()
        tv = fd.GetArray("TimeValue")
        assert tv is not None, "no TimeValue in " + d.get("file")
        assert tv.GetDataTypeAsString() == "double", tv.GetDataTypeAsString()
        assert tv.GetNumberOfTuples() == 1 and tv.GetValue(0) == t, (tv.GetValue(0), t)
        assert fd.GetArray("GA").GetValue(0) == t
    print("vtk %s: %s reads %d time steps %s" % (vtk.vtkVersion.GetVTKVersion(), pvd, len(times), times))
PY
# One data set per time step; VTK XML files only; the time field must exist.
expect_error 1 "same time 22" -- "$BIN/series" surf/surface-GA22.vtu s22.vtu -o x.pvd
"$BIN/mesh-convert" surf/surface-GA22.vtu -o surf/a.vtk --quiet
expect_error 1 "convert it to .vtu" -- "$BIN/series" surf/a.vtk -o x.pvd
expect_error 1 "no scalar field 'age'" -- "$BIN/series" s22.vtu --time-field age -o x.pvd
expect_error 2 "should end in .pvd" -- "$BIN/series" s22.vtu -o x.xml
[ ! -e x.pvd ] || fail "a refused collection was written"
echo ok
