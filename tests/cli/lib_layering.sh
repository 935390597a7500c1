#!/usr/bin/env bash
# lib/ follows the layer order of docs/design.md section 1
# (scripts/check-layers.sh), and the checker itself catches each kind of
# violation when one is planted in a copy of lib/.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
check=$root/scripts/check-layers.sh

echo "== the tree as it is"
"$check" "$root/lib"

plant() {  # plant NAME FILE LINE EXPECTED-MESSAGE-PART
  local name=$1 file=$2 line=$3 want=$4
  rm -rf copy && cp -r "$root/lib" copy
  if [ -n "$line" ]; then
    mkdir -p "copy/$(dirname "$file")"
    printf '%s\n' "$line" >> "copy/$file"
  fi
  set +e
  out=$("$check" "$PWD/copy" 2>&1)
  rc=$?
  set -e
  if [ $rc -ne 1 ] || ! grep -qF -- "$want" <<<"$out"; then
    echo "FAIL: planted $name not reported (exit $rc): $out"
    exit 1
  fi
  echo "planted $name: $out"
}
plant "upward include (model -> spectral)" model/contact.cpp \
  '#include "spectral/laplace_beltrami.hpp"' "lib/model/contact.cpp:"
plant "sideways-up include (core -> mesh)" core/progress.cpp '#include "mesh/mesh.hpp"' "goes up"
plant "mesh -> io" mesh/boundary.hpp '#include "io/mesh_io.hpp"' "layer 'mesh' may include only core mesh"
plant "unqualified include" io/base64.cpp '#include "error.hpp"' "names no layer"
plant "include of a test fixture" measure/polyfit.cpp '#include "support/test_shapes.hpp"' "outside lib/'s layers"
plant "file directly in lib/" stray.cpp '// stray' "lies directly in lib/"
plant "undeclared folder" misc/thing.hpp '#pragma once' "not a declared layer"
echo "layering ok"
