#!/usr/bin/env bash
# make bench: runs every Google Benchmark binary (5 repetitions, medians) and
# every whole-pipeline timing script tests/bench/*.sh; writes JSON to
# results/bench/ and prints the medians.
set -u
BUILD=${BUILD:-build}
root=$(cd "$(dirname "$0")/../.." && pwd)
export FOLDKIT_BIN="$root/$BUILD/bin" FOLDKIT_SHARED="${FOLDKIT_SHARED:-$root/../shared}"
# As the tools do (lib/core/tool_main.cpp): waiting threads sleep, and
# malloc asks for transparent huge pages.
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
case ${GLIBC_TUNABLES:-} in
  *glibc.malloc.hugetlb*) ;;
  *) export GLIBC_TUNABLES="${GLIBC_TUNABLES:+$GLIBC_TUNABLES:}glibc.malloc.hugetlb=1" ;;
esac
out="$root/results/bench"; mkdir -p "$out"
cpu="$(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), vector: $(grep -o -w -E 'avx2|avx512f' /proc/cpuinfo | sort -u | tr '\n' ' ')simd path: ${FOLDKIT_SIMD:-auto}"
echo "machine: $cpu"
for b in "$root/$BUILD"/bench/*; do
  [ -x "$b" ] || continue
  name=$(basename "$b")
  echo "== $name"
  "$b" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
       --benchmark_out="$out/$name.json" --benchmark_out_format=json 2>&1 | grep -E 'median|^-|^Benchmark' | sed "s|median.*|& [$cpu]|"
done
for s in "$root"/tests/bench/*.sh; do
  [ "$(basename "$s")" = run.sh ] && continue
  [ -f "$s" ] || continue
  echo "== $(basename "$s" .sh)"
  bash "$s" "$out"
done
