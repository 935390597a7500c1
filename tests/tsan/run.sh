#!/usr/bin/env bash
# ThreadSanitizer check of foldkit's parallel code (make test-tsan,
# docs/design.md section 6): grow's OpenMP regions (elastic forces, contact
# search and forces, the time step) at --threads 2 on a mesh large enough
# that contact runs in parallel too (more than 512 surface nodes), and
# spangy's threaded shift-invert factorisations (OpenMP) plus its forked
# ARPACK worker processes at --threads 2. Binaries from $TSAN_BIN (clang,
# -fsanitize=thread, LLVM's libomp); inputs made with the release tools in
# $BUILD_BIN (default build/bin). Passes when every run succeeds and
# ThreadSanitizer wrote no report.
#
# OpenMP: libomp's synchronisation is made visible to TSan by LLVM's Archer
# tool (OMP_TOOL_LIBRARIES=libarcher.so), so no suppression is needed; GCC's
# libgomp is not instrumented, which is why this build uses clang. Forked
# workers: TSan follows them (each child writes its own report file);
# die_after_fork=0 because the parent has libomp's threads when spangy forks.
set -u
root=$(cd "$(dirname "$0")/../.." && pwd)
T=$root/${TSAN_BIN:-build-tsan/tsan-bin}
R=$root/${BUILD_BIN:-build/bin}
archer=$(ls /usr/lib/llvm-*/lib/libarcher.so 2>/dev/null | tail -n1)
[ -n "$archer" ] || { echo "tsan: libarcher.so not found (package libomp-14-dev)"; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
mkdir -p reports
export OMP_TOOL_LIBRARIES=$archer
export TSAN_OPTIONS="log_path=$work/reports/tsan:die_after_fork=0:halt_on_error=0:history_size=4"
export ARCHER_OPTIONS="verbose=1"
fail=0
run() {
  local name=$1
  shift
  local t0=$SECONDS
  if "$@" >"$name.out" 2>&1; then echo "tsan: $name ran ($((SECONDS - t0)) s)"; else
    echo "tsan: $name FAILED (exit $?):"; tail -n 5 "$name.out"; fail=1
  fi
}
"$R/mesh-prep" -q -o s22.vtu --surface-spacing 0.15 --interior-spacing 0.4 || exit 1
run grow "$T/grow" -q s22.vtu --to-ga 22.3 --threads 2 -o g.vtu
grep -q "Archer" grow.out && echo "tsan: Archer active"
"$R/surface-extract" -q s22.vtu -o surf.vtu || exit 1
run spangy "$T/spangy" -q surf.vtu --eigenpairs 300 --threads 2 -o s.json
if [ -n "$(ls -A reports)" ]; then
  echo "tsan: reports:"
  for f in reports/*; do echo "== $f"; head -n 40 "$f"; done
  fail=1
fi
[ $fail -eq 0 ] && echo "tsan: clean"
exit $fail
