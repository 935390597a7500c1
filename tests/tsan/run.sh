#!/usr/bin/env bash
# ThreadSanitizer check of foldkit's parallel code (make test-tsan,
# docs/design.md section 6): grow's OpenMP regions at --threads 2, with
# contact on, on meshes above every threshold below which a region runs
# serially (4096 tets: elastic forces, lib/model/elastic_body.cpp; 2048
# nodes: the time step and the sub-step prediction, simulation.cpp,
# substep.cpp; 512 surface nodes: contact search and forces, contact.cpp):
# the default brain at surface spacing 0.09 (2343 nodes, 9951 tets) with
# fast growth (as tests/cli/grow_contact.sh) at --dt-scale 8 to 28 GW,
# which folds into contact (pairs in 37 of its 185 steps, 148 of them
# sub-stepped), and a slab (2401 nodes, 10368 tets; plane strain, velocity
# mask); and
# spangy's threaded shift-invert factorisations (OpenMP) plus its forked
# ARPACK worker processes at --threads 2. Binaries from $TSAN_BIN (clang,
# -fsanitize=thread, LLVM's libomp); inputs made with the release tools in
# $BUILD_BIN (default build/bin). Passes when every run succeeds and
# ThreadSanitizer wrote no report.
#
# OpenMP: libomp's synchronisation is made visible to TSan by LLVM's Archer
# tool (OMP_TOOL_LIBRARIES=libarcher.so); GCC's libgomp is not instrumented,
# which is why this build uses clang. One setting, no suppression file:
# ignore_noninstrumented_modules=1, which Archer itself asks for ("please
# export TSAN_OPTIONS='ignore_noninstrumented_modules=1' to avoid false
# positive reports from the OpenMP runtime"). Without it TSan reports races
# between libomp's own accesses to its own internal buffers (memset and free
# in ___kmp_free, pthread_mutex_init/lock on its locks): libomp is not
# instrumented, so the synchronisation by which it hands those buffers from
# thread to thread is invisible; every report has only libomp frames above
# the intercepted call (results/fuzz/README.md, Sanitizers). Our own code is
# instrumented and still checked; the setting only stops TSan from watching
# the intercepted calls made by uninstrumented libraries (libomp, CHOLMOD,
# ARPACK, OpenBLAS). TSAN_OPTIONS given by the caller come last and win
# (TSAN_OPTIONS=ignore_noninstrumented_modules=0 shows those reports);
# TSAN_KEEP=DIR keeps the report files in DIR. Forked workers: TSan follows
# them (each child writes its own report file); die_after_fork=0 because the
# parent has libomp's threads when spangy forks.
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
opts="log_path=$work/reports/tsan:die_after_fork=0:halt_on_error=0:history_size=4"
export TSAN_OPTIONS="$opts:ignore_noninstrumented_modules=1${TSAN_OPTIONS:+:$TSAN_OPTIONS}"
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
"$R/mesh-prep" -q -o s22.vtu --surface-spacing 0.09 --interior-spacing 0.2 || exit 1
run grow "$T/grow" -q s22.vtu --to-ga 28 --alpha 8 --thickness-mm 4.5 --dt-scale 8 --threads 2 \
  -o g.vtu --log g.csv --log-every 1
if grep -q "Archer detected" grow.out; then echo "tsan: Archer active"; else
  echo "tsan: Archer not active (OpenMP's synchronisation unknown to TSan)"; fail=1
fi
"$R/scene-slab" -q --nx 48 --ny 6 --nz 6 -o slab.vtu || exit 1
run grow-slab "$T/grow" -q slab.vtu --to-ga 22.05 --threads 2 --thickness-mm 0.59 \
  --thickening-mm 0 -o slab1.vtu --log slab.csv --log-every 1
# What ran: steps, sub-stepped steps and contact pairs (log columns 8, 9).
for f in g.csv slab.csv; do
  [ -f $f ] && awk -F, -v f=$f '$1 ~ /^[0-9]+$/ { n++; if ($8 > 0) k++; if ($8 > c) c = $8; if ($9 > 0) s++ }
    END { printf "tsan: %s: %d steps, %d sub-stepped, %d with contact pairs (at most %d)\n", f, n, s, k, c }' $f
done
"$R/surface-extract" -q s22.vtu -o surf.vtu || exit 1
run spangy "$T/spangy" -q surf.vtu --eigenpairs 300 --threads 2 -o s.json
if [ -n "$(ls -A reports)" ]; then
  echo "tsan: reports:"
  for f in reports/*; do echo "== $f"; head -n 40 "$f"; done
  fail=1
fi
if [ -n "${TSAN_KEEP:-}" ]; then mkdir -p "$TSAN_KEEP" && cp -r reports/. "$TSAN_KEEP"/; fi
[ $fail -eq 0 ] && echo "tsan: clean"
exit $fail
