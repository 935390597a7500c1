#!/usr/bin/env bash
# Hostile inputs (docs/design.md section 6): each must end in a clear error
# (exit 1 naming the problem, or 2 for a bad option), within a memory limit
# and a few seconds, never a crash, a hang, a read of another file or a
# NaN written out. The files are made here by Debian's python3 (stdlib).
source "${BASH_SOURCE%/*}/helpers/common.sh"
$PY - <<'PY'
import base64, struct, zlib
def b64(b): return base64.b64encode(b).decode()
def compressed(raw, declared):
    c = zlib.compress(raw, 9)
    return b64(struct.pack('<4Q', 1, declared, declared, len(c))) + b64(c)
def plain(raw): return b64(struct.pack('<Q', len(raw))) + b64(raw)
pts = struct.pack('<12d', 0,0,0, 1,0,0, 0,1,0, 0,0,1)
conn, offs, types = struct.pack('<4q', 0,1,2,3), struct.pack('<q', 4), bytes([10])
def vtu(points_payload, extra=''):
    return f'''<?xml version="1.0"?>
<VTKFile type="UnstructuredGrid" version="1.0" byte_order="LittleEndian" header_type="UInt64" compressor="vtkZLibDataCompressor">
<UnstructuredGrid><Piece NumberOfPoints="4" NumberOfCells="1">{extra}
<Points><DataArray type="Float64" NumberOfComponents="3" format="binary">{points_payload}</DataArray></Points>
<Cells><DataArray type="Int64" Name="connectivity" format="binary">{compressed(conn, len(conn))}</DataArray>
<DataArray type="Int64" Name="offsets" format="binary">{compressed(offs, len(offs))}</DataArray>
<DataArray type="UInt8" Name="types" format="binary">{compressed(types, len(types))}</DataArray></Cells>
</Piece></UnstructuredGrid></VTKFile>
'''
open('good.vtu', 'w').write(vtu(compressed(pts, len(pts))))
# 256 MiB of zeros (about 250 KiB compressed) declared as the 96 bytes of the points.
open('bomb.vtu', 'w').write(vtu(compressed(bytes(256 << 20), len(pts))))
# 200,000 nested elements inside the piece, and one element with 300,000 attributes.
open('deep.vtu', 'w').write(vtu(compressed(pts, len(pts)), '<a>' * 200000 + '</a>' * 200000))
open('wide.vtu', 'w').write(vtu(compressed(pts, len(pts)),
     '<a ' + ' '.join(f'k{i}="{i}"' for i in range(300000)) + '/>'))
# GIFTI arrays that name an external data file.
def gifti(enc, ext, data):
    return f'''<?xml version="1.0" encoding="UTF-8"?>
<GIFTI Version="1.0" NumberOfDataArrays="2">
<DataArray Intent="NIFTI_INTENT_POINTSET" DataType="NIFTI_TYPE_FLOAT32" ArrayIndexingOrder="RowMajorOrder" Dimensionality="2" Dim0="4" Dim1="3" Encoding="{enc}" Endian="LittleEndian" ExternalFileName="{ext}" ExternalFileOffset="0"><Data>{data}</Data></DataArray>
<DataArray Intent="NIFTI_INTENT_TRIANGLE" DataType="NIFTI_TYPE_INT32" ArrayIndexingOrder="RowMajorOrder" Dimensionality="2" Dim0="4" Dim1="3" Encoding="ASCII" Endian="LittleEndian" ExternalFileName="" ExternalFileOffset="0"><Data>0 2 1 0 1 3 0 3 2 1 2 3</Data></DataArray>
</GIFTI>
'''
open('external_binary.gii', 'w').write(gifti('ExternalFileBinary', '/etc/passwd', ''))
open('external_named.gii', 'w').write(gifti('ASCII', '/etc/passwd', '0 0 0 1 0 0 0 1 0 0 0 1'))
# OFF tetrahedra surfaces with hostile numbers and indices.
def off(coords, faces='3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n'):
    return 'OFF\n4 4 0\n' + ''.join(' '.join(c) + '\n' for c in coords) + faces
ok = [('0','0','0'), ('1','0','0'), ('0','1','0'), ('0','0','1')]
for name, c in [('nan', ('nan','0','0')), ('inf', ('inf','0','0')), ('huge', ('1e308','1e308','1e308')),
                ('overflow', ('1e309','0','0')), ('negzero', ('-0','-0','-0'))]:
    open(name + '.off', 'w').write(off([c] + ok[1:]))
for name, i in [('intmax', '2147483647'), ('intover', '2147483648'), ('negative', '-1')]:
    open('index_' + name + '.off', 'w').write(off(ok, '3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 ' + i + '\n'))
# A volume-fit CSV with a million columns.
with open('wide.csv', 'w') as f:
    f.write(','.join(['GA', 'volume_ml', 'bll_mm'] + [f'c{i}' for i in range(1000000)]) + '\n')
    for ga, v, b in [(22, 58.1, 59.0), (26, 120.3, 74.8), (30, 201.4, 88.5), (34, 301.6, 99.9)]:
        f.write(','.join([str(ga), str(v), str(b)] + ['0'] * 1000000) + '\n')
PY
# 1 GiB, 20 s of CPU. An AddressSanitizer build (make test SANITIZE=...)
# reserves terabytes of address space for its shadow memory, so ulimit -v
# would stop it at start-up: its allocator gets the 1 GiB instead (any one
# allocation; beyond it, new throws std::bad_alloc as under ulimit -v).
# grep reads all of ldd's output: with pipefail, grep -q could end ldd by SIGPIPE.
limit() {
  if ldd "$1" 2>/dev/null | grep libasan >/dev/null; then
    (ulimit -t 20 && ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}max_allocation_size_mb=1024:allocator_may_return_null=1" \
      exec timeout 300 "$@")
  else
    (ulimit -v 1048576 -t 20 && exec timeout 300 "$@")
  fi
}
"$BIN/mesh-convert" -q good.vtu -o good.vtk || fail "the hand-written VTU itself does not read"
expect_error 1 "bomb.vtu.*inflates to more than the expected 96 bytes" -- limit "$BIN/mesh-convert" bomb.vtu -o x.vtk
expect_error 1 "deep.vtu" -- limit "$BIN/mesh-convert" deep.vtu -o x.vtk
grep -q "nest" err.txt || fail "deep.vtu: the message does not say the nesting is too deep: $(cat err.txt)"
limit "$BIN/mesh-convert" -q wide.vtu -o wide.vtk 2>err.txt || grep -q "wide.vtu" err.txt ||
  fail "wide.vtu: neither read nor refused by name: $(cat err.txt)"
expect_error 1 "external_binary.gii.*external data file" -- limit "$BIN/mesh-convert" external_binary.gii -o x.vtk
expect_error 1 "external_named.gii.*external data file '/etc/passwd'" -- limit "$BIN/mesh-convert" external_named.gii -o x.vtk
for n in nan inf overflow; do
  expect_error 1 "$n.off.*(finite|range|NaN|inf)" -- limit "$BIN/mesh-convert" $n.off -o x.vtu
done
# 1e308: finite, but its squared lengths overflow: measured tools refuse it.
expect_error 1 "huge.off" -- limit "$BIN/gi" huge.off
expect_error 1 "huge.off" -- limit "$BIN/mesh-prep" huge.off -o x.vtu
"$BIN/mesh-convert" -q negzero.off -o negzero.vtu || fail "-0 coordinates refused"
for n in intmax intover negative; do
  expect_error 1 "index_$n.off.*(index|range)" -- limit "$BIN/mesh-convert" index_$n.off -o x.vtu
done
# A million extra columns are read (and ignored) within the limits: the fit
# of the study's own volumes returns the study's coefficients.
limit "$BIN/volume-fit" -q --csv wide.csv -o wide.json || fail "the million-column CSV was not read"
grep -A3 '"volume_fit"' wide.json | grep -q '0\.5[89]' || fail "wide.csv: wrong fit: $(head -c 600 wide.json)"
# Parameters: NaN, Inf and 1e308 where a finite, bounded value is needed.
"$BIN/mesh-prep" -q -o s22.vtu --surface-spacing 0.2 --interior-spacing 0.4
expect_error 2 "finite" -- "$BIN/grow" s22.vtu --to-ga 23 -o x.vtu --alpha nan
expect_error 2 "finite" -- "$BIN/grow" s22.vtu --to-ga 23 -o x.vtu --bulk inf
expect_error 1 "dt-scale 1e\+?308" -- limit "$BIN/grow" s22.vtu --to-ga 23 -o x.vtu --dt-scale 1e308
# Extremes that pass the option checks end in a detected failure, not in a
# NaN written out or a silently empty segment.
expect_error 1 "numerical failure" -- limit "$BIN/grow" s22.vtu --to-ga 23 -o x.vtu --alpha 1e308
expect_error 1 "stability bound" -- limit "$BIN/grow" s22.vtu --to-ga 23 -o x.vtu --mu-grey 1e308
expect_error 1 "more than the 2\^53" -- limit "$BIN/grow" s22.vtu --to-ga 23 -o x.vtu --density 1e-308
ls x.* 2>/dev/null && fail "a refused input left an output"
exit 0
