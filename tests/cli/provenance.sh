#!/usr/bin/env bash
# Every JSON result, CSV table and state records the foldkit version baked in
# at build time and the exact command line that wrote it (docs/design.md
# sections 2.4, 3.3, 3.6): each tool that writes JSON, CSV or a state is run
# here and its output checked against the command this test ran.
. "$(dirname "$0")/helpers/common.sh"
version=$("$BIN/gi" --version | sed 's/^gi (foldkit) //')
[ -n "$version" ] || fail "gi --version gives no version"
stamp="$BIN/../version.txt"  # what the build baked in (Makefile)
if [ -f "$stamp" ]; then
  [ "$version" = "$(cat "$stamp")" ] || fail "--version '$version' is not the build's '$(cat "$stamp")'"
fi
root=$(cd "$(dirname "$0")/../.." && pwd)
if git -C "$root" rev-parse --git-dir >/dev/null 2>&1; then
  [ "$version" != unknown ] || fail "built from a git clone but the version is 'unknown'"
  # git describe --always: the abbreviated commit is in it (maybe -dirty since).
  case $version in *"$(git -C "$root" rev-parse --short=7 HEAD)"*) ;;
    *) echo "note: version $version is not HEAD $(git -C "$root" rev-parse --short HEAD): a build before the last commit" ;; esac
fi

n=0
# run OUT... -- COMMAND...: runs COMMAND and checks every OUT records it.
run() {
  local outs=()
  while [ "$1" != -- ]; do outs+=("$1"); shift; done
  shift
  "$@" 2>err.txt || { cat err.txt; fail "'$*' failed"; }
  local want
  # The quoting of core/provenance.hpp: plain words as they are, others in
  # single quotes with ' as '\''.
  want=$($PY -c 'import re, sys
q = lambda a: a if re.fullmatch(r"[A-Za-z0-9_./=:,+@%^-]+", a) else "'"'"'" + a.replace("'"'"'", "'"'"'\\'"'"''"'"'") + "'"'"'"
print(" ".join(q(a) for a in sys.argv[1:]))' "$@")
  for o in "${outs[@]}"; do
    case $o in
      *.json)
        got=$($PY -c 'import json, sys
f = json.load(open(sys.argv[1]))["foldkit"]
assert list(f) == ["version", "command_line"], list(f)
print(f["version"]); print(f["command_line"])' "$o") || fail "$o: no foldkit member"
        [ "$(sed -n 1p <<<"$got")" = "$version" ] || fail "$o: version '$(sed -n 1p <<<"$got")'"
        [ "$(sed -n 2p <<<"$got")" = "$want" ] || fail "$o: command '$(sed -n 2p <<<"$got")', ran '$want'" ;;
      *.csv)
        [ "$(sed -n 1p "$o")" = "# foldkit $version" ] || fail "$o: line 1 '$(sed -n 1p "$o")'"
        [ "$(sed -n 2p "$o")" = "# command: $want" ] || fail "$o: line 2 '$(sed -n 2p "$o")', ran '$want'" ;;
      *.vtu | *.pvd)
        got=$($PY -c 'import sys, xml.etree.ElementTree as ET
r = ET.parse(sys.argv[1]).getroot()
print(r.get("foldkit_version")); print(r.get("foldkit_command_line"))' "$o") || fail "$o: not XML"
        [ "$(sed -n 1p <<<"$got")" = "$version" ] || fail "$o: version '$(sed -n 1p <<<"$got")'"
        [ "$(sed -n 2p <<<"$got")" = "$want" ] || fail "$o: command '$(sed -n 2p <<<"$got")', ran '$want'" ;;
      *.vtk)
        [ "$(sed -n 2p "$o")" = "foldkit $version; command: $want" ] || fail "$o: title '$(sed -n 2p "$o")'" ;;
    esac
    n=$((n + 1))
  done
}

run st.vtu mp.json -- "$BIN/mesh-prep" --surface-spacing 0.2 --interior-spacing 0.4 -q -o st.vtu --report mp.json
run g.vtu gr.json log.csv -- "$BIN/grow" st.vtu --to-ga 22.05 -q -o g.vtu --report gr.json --log log.csv --log-every 50
run "my surface.vtu" -- "$BIN/surface-extract" g.vtu -q -o "my surface.vtu"
run gi.json -- "$BIN/gi" "my surface.vtu" -o gi.json
run sp.json -- "$BIN/spangy" "my surface.vtu" --eigenpairs 30 -q -o sp.json --coefficients
run bands.csv -- "$BIN/spangy" "my surface.vtu" --eigenpairs 30 -q --format csv -o bands.csv
run sc.json -- "$BIN/surface-check" "my surface.vtu" -o sc.json
run table.csv -- "$BIN/study-table" "2.48,my surface.vtu,gi.json,sp.json" -q --csv table.csv
run ico.vtu -- "$BIN/shape-gen" icosphere --subdivisions 1 -q -o ico.vtu
run ico.vtk -- "$BIN/mesh-convert" ico.vtu -q -o ico.vtk
run slab.vtu -- "$BIN/scene-slab" --nx 6 --ny 1 --nz 3 -q -o slab.vtu
run wm.json prof.csv -- "$BIN/wrinkle-measure" slab.vtu -o wm.json --profile prof.csv
{ echo "GA,volume_ml,bll_mm"; for g in 22 24 26 28 30; do echo "$g,$((g * 3)),$((g + 10))"; done; } >t.csv
run vf.json vf.csv -- "$BIN/volume-fit" --csv t.csv -q -o vf.json --csv-out vf.csv
run s.pvd -- "$BIN/series" g.vtu st.vtu -q -o s.pvd
# A command line with a quote survives shell quoting and XML/JSON escaping.
cp gi.json "it's.json"
run "o'k.json" -- "$BIN/gi" "my surface.vtu" -o "o'k.json"
[ "$n" -eq 20 ] || fail "$n outputs checked, expected 20"
echo "provenance ok: $n outputs"
