#!/usr/bin/env bash
# bench-pair.sh BASE_BUILD NEW_BUILD [ROUNDS]: before/after figures measured
# in one run on one machine, interleaved so that load changes hit both
# sides: grow's force kernel and whole step on the default brain (Google
# Benchmark medians of 5, 1 and 2 threads) and spangy on lh.gii (N = 1500,
# --threads 2, wall seconds). BASE_BUILD and NEW_BUILD are build folders
# (with bin/ and bench/bench_grow) of two checkouts, e.g. an earlier commit
# built in a git worktree. Prints the CPU model and vector extensions first.
set -u
base=${1:?usage: bench-pair.sh BASE_BUILD NEW_BUILD [ROUNDS]} new=${2:?usage}
rounds=${3:-2}
shared=${FOLDKIT_SHARED:-$(cd "$(dirname "$0")/.." && pwd)/../shared}
echo "cpu:$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2); vector: $(grep -o -w -E 'avx2|avx512f' /proc/cpuinfo | sort -u | tr '\n' ' ')"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
for r in $(seq 1 "$rounds"); do
  for side in base new; do
    b=$base; [ $side = new ] && b=$new
    (cd "$tmp" && FOLDKIT_SHARED=$shared "$b/bench/bench_grow" --benchmark_filter='BM_(ForceKernel|WholeStep)/0/' \
      --benchmark_repetitions=5 --benchmark_report_aggregates_only=true 2>/dev/null) |
      awk -v s=$side -v r=$r '/median/ { for (i = 1; i <= NF; i++) if ($i ~ /^ns_per_tet_step=/) print "grow round " r " " s " " $1 " " $i }'
  done
done
if [ -f "$shared/data/lh.gii" ]; then
  for r in $(seq 1 "$rounds"); do
    for side in base new; do
      b=$base; [ $side = new ] && b=$new
      t0=$(date +%s.%N)
      "$b/bin/spangy" "$shared/data/lh.gii" --eigenpairs 1500 --threads 2 -q -f -o "$tmp/s.json" || exit 1
      echo "spangy lh.gii N=1500 round $r $side: $(echo "$(date +%s.%N) - $t0" | bc) s"
    done
  done
fi
