#!/usr/bin/env bash
# run.sh [SRC_ROOT] [OUT]: builds force_kernel_driver.cpp against SRC_ROOT's
# lib/ (default: this checkout) for x86-64-v3 (the force-pass files with the
# Makefile's own -march each), then prints callgrind instructions per tet per
# force evaluation of the scalar and AVX2 paths (1 thread, 41154 tets) and
# the force hash of every path the CPU supports, for 1 and 2 threads.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
src=${1:-$(cd "$here/../../.." && pwd)} out=${2:-$(mktemp -d)}
mkdir -p "$out"
F="-std=c++20 -O3 -DNDEBUG -fopenmp -I$src/lib -I/usr/include/eigen3"
V3="-march=x86-64-v3 -mtune=generic"
L=$src/lib
g++ $F $V3 -c "$here/force_kernel_driver.cpp" -o "$out/driver.o"
for f in model/force_passes model/elastic_body model/tet_mechanics model/growth_model mesh/incidence mesh/mesh core/simd_path; do
  g++ $F $V3 -c "$L/$f.cpp" -o "$out/$(basename $f).o"
done
g++ $F -march=x86-64 -mtune=generic -fno-tree-vectorize -c "$L/model/force_passes_scalar.cpp" -o "$out/fp_scalar.o"
g++ $F $V3 -c "$L/model/force_passes_avx2.cpp" -o "$out/fp_avx2.o"
g++ $F -march=x86-64-v4 -mtune=generic -mprefer-vector-width=512 -c "$L/model/force_passes_avx512.cpp" -o "$out/fp_avx512.o"
g++ -fopenmp "$out"/*.o -o "$out/force_kernel_driver"
echo "cpu:$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2); vector: $(grep -o -w -E 'avx2|avx512f' /proc/cpuinfo | sort -u | tr '\n' ' ')"
for p in scalar avx2 avx512; do
  for t in 1 2; do
    FOLDKIT_SIMD=$p OMP_NUM_THREADS=$t "$out/force_kernel_driver" 19 2 2>/dev/null | sed "s/^/threads $t: /" || true
  done
done
for p in scalar avx2; do
  FOLDKIT_SIMD=$p OMP_NUM_THREADS=1 valgrind --tool=callgrind --callgrind-out-file="$out/cg_$p.out" \
    "--toggle-collect=foldkit::force_passes_$p(foldkit::ForcePass const&, bool)" \
    "$out/force_kernel_driver" 19 3 >"$out/cg_$p.log" 2>&1
  awk -v p=$p '/Collected :/ { printf "callgrind %s: %.1f instructions per tet per force evaluation\n", p, $NF / (3 * 41154) }' "$out/cg_$p.log"
done
