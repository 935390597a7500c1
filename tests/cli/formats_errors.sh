#!/usr/bin/env bash
# Every bad input class gives a clear message, exit status 1 (2 for a refused
# overwrite), and leaves no output file behind.
source "${BASH_SOURCE%/*}/helpers/common.sh"
mc=$BIN/mesh-convert

good='4
0 0 0
1 0 0
0 1 0
0 0 1
1
1 1 2 3 4
1
1 1 2 3'
printf '%s\n' "$good" > good.mesh
$mc good.mesh -o good.vtu -q || fail "good.mesh should convert"
rm good.vtu

case_() {  # case_ NAME PATTERN CONTENT
  printf '%s\n' "$3" > "$1.mesh"
  expect_error 1 "$2" -- $mc "$1.mesh" -o "$1.vtu"
  [ ! -e "$1.vtu" ] || fail "$1: output file left behind"
  ls -a | grep -q '\.tmp' && fail "$1: temporary file left behind" || true
}
case_ truncated "reading truncated.mesh: file truncated: it ends after 2 of 4 vertex lines" \
  "$(printf '%s\n' "$good" | head -n 3)"
case_ counts "unexpected content after the last section" "$good
1 4 3 2"
case_ range "line 7: vertex index 9 out of range \[1, 4\]" "$(printf '%s\n' "$good" | sed '7s/.*/1 1 2 3 9/')"
case_ nan "line 3: vertex 2 has a non-finite coordinate 'nan'" "$(printf '%s\n' "$good" | sed '3s/.*/1 nan 0/')"
case_ badcount "line 6: bad tetrahedron count 'x'" "$(printf '%s\n' "$good" | sed '6s/.*/x/')"

# Unknown extensions, input and output.
cp good.mesh good.ply
expect_error 1 "unknown file extension '.ply'" -- $mc good.ply -o x.vtu
expect_error 1 "unknown file extension '.xyz'" -- $mc good.mesh -o x.xyz
[ ! -e x.xyz ] || fail "x.xyz left behind"

# Tets cannot go to a surface format.
expect_error 1 "cannot hold a tetrahedral mesh" -- $mc good.mesh -o x.stl
[ ! -e x.stl ] || fail "x.stl left behind"

# Existing output without --force: exit 2, file untouched.
echo keep > exists.vtu
expect_error 2 "exists; use --force" -- $mc good.mesh -o exists.vtu
[ "$(cat exists.vtu)" = keep ] || fail "exists.vtu was modified"
$mc good.mesh -o exists.vtu --force -q
grep -q VTKFile exists.vtu || fail "--force did not overwrite"

# GIFTI: wrong base64, bad gzip.
gii() {  # gii ENCODING DATA
  cat <<GII
<?xml version="1.0" encoding="UTF-8"?>
<GIFTI Version="1.0" NumberOfDataArrays="2">
<DataArray Intent="NIFTI_INTENT_POINTSET" DataType="NIFTI_TYPE_FLOAT32" Dimensionality="2" Dim0="3" Dim1="3" Encoding="$1"><Data>$2</Data></DataArray>
<DataArray Intent="NIFTI_INTENT_TRIANGLE" DataType="NIFTI_TYPE_INT32" Dimensionality="2" Dim0="1" Dim1="3" Encoding="ASCII"><Data>0 1 2</Data></DataArray>
</GIFTI>
GII
}
# 36 bytes of zeros = 48 base64 characters.
zeros=AAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAA
gii Base64Binary "$zeros" > ok.gii
$mc ok.gii -o ok.vtu -q || fail "ok.gii should convert"
gii Base64Binary "AAAA!AAA" > b64.gii
expect_error 1 "DataArray 0 \(NIFTI_INTENT_POINTSET\): base64 data: invalid base64 character '!'" -- $mc b64.gii -o b64.vtu
[ ! -e b64.vtu ] || fail "b64.vtu left behind"
gii GZipBase64Binary "$zeros" > gz.gii
expect_error 1 "compressed data: zlib error" -- $mc gz.gii -o gz.vtu
[ ! -e gz.vtu ] || fail "gz.vtu left behind"

# vtu: array with the wrong number of tuples.
$mc good.mesh -o t.vtu -q
sed 's/NumberOfPoints="4"/NumberOfPoints="5"/' t.vtu > bad.vtu
expect_error 1 "reading bad.vtu: array 'Points' has 4 tuples, expected 5" -- $mc bad.vtu -o bad2.vtu
[ ! -e bad2.vtu ] || fail "bad2.vtu left behind"

# stdin: format sniffed; unknown content is an error.
cat good.mesh | $mc - -o sniffed.vtu -q
grep -q VTKFile sniffed.vtu || fail "stdin .mesh not converted"
echo "hello world" > junk.txt
expect_error 1 "cannot recognise the format" -- $mc - -o j.vtu < junk.txt
echo "formats_errors: ok"
