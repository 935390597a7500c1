#!/usr/bin/env bash
# scripts/lib-sources.sh, which make demo uses to compile only what its tools
# need: every tool links from its tool object, tool_main and the objects of
# its closure alone (no archive), so the closure misses no definition; and a
# tool's closure holds what it obviously needs and not what it cannot need.
source "${BASH_SOURCE%/*}/helpers/common.sh"
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "$BIN/.." && pwd)
[ -f "$build/lib/core/tool_main.o" ] || skip "skipped: no objects beside $BIN"
src=$("$root/scripts/lib-sources.sh" tools/spangy.cpp)
grep -qx lib/spectral/eigen_solve.cpp <<<"$src" || fail "spangy closure lacks eigen_solve: $src"
grep -qx lib/spectral/arpack_blas.cpp <<<"$src" || fail "spangy closure lacks the BLAS shim"
grep -qx lib/io/format_vtu.cpp <<<"$src" || fail "spangy closure lacks the VTU format (io/formats.hpp)"
grep -q '^lib/meshing/' <<<"$src" && fail "spangy closure holds meshing/: $(grep '^lib/meshing/' <<<"$src")"
libs="-lgsl -lgslcblas -larpack -lcholmod -lz -lgmp -lmpfr -fopenmp"
# A sanitizer build's objects need its runtime at link time
# (make test SANITIZE=address,undefined runs this script on build-asan).
san=""
nm "$build/lib/core/tool_main.o" >syms.txt  # a file: grep -q would cut nm's pipe (pipefail)
grep -q ' U __asan_' syms.txt && san="$san,address"
grep -q ' U __ubsan_' syms.txt && san="$san,undefined"
[ -n "$san" ] && libs="$libs -fsanitize=${san#,}"
for t in $(cd "$root/tools" && ls *.cpp | sed 's/\.cpp$//'); do
  objs=$("$root/scripts/lib-sources.sh" "tools/$t.cpp" | sed "s|^|$build/|; s|\.cpp\$|.o|")
  # shellcheck disable=SC2086
  g++ -fopenmp "$build/tools/$t.o" "$build/lib/core/tool_main.o" $objs $libs -o "tool-$t" 2>link.txt ||
    fail "$t does not link from its closure: $(grep -m3 'undefined' link.txt)"
done
echo ok
