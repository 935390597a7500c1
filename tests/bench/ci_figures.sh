#!/usr/bin/env bash
# make bench-ci, run last by .ci/run: the machine CI ran on and grow's cost per
# tet-step there (the built-in brain, 45,716 tets: whole steps on 1 and 2
# threads on every SIMD path the CPU has, and the plain scalar kernel),
# medians of 3 (Google Benchmark), so that figures from the project's CI
# runners, which are not this development machine, reach CI's log. A
# measurement, never a test: it asserts nothing, and CI does not fail on it.
set -u
BUILD=${BUILD:-build}
bench="$BUILD/bench/bench_grow"
[ -x "$bench" ] || { echo "ci figures: $bench missing" >&2; exit 1; }
flags=$(grep -o -w -E 'avx2|avx512f' /proc/cpuinfo | sort -u | tr '\n' ' ')
echo "ci figures, machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), vector: ${flags:-none}"
paths=scalar
case " $flags " in *" avx2 "*) paths="$paths avx2" ;; esac
case " $flags " in *" avx512f "*) paths="$paths avx512" ;; esac
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
for p in $paths; do
  filter='BM_WholeStep/0/[12]/'
  [ "$p" = scalar ] && filter='BM_(WholeStep/0/[12]|PlainKernel/0)/'
  FOLDKIT_SIMD=$p "$bench" --benchmark_filter="$filter" --benchmark_repetitions=3 \
    --benchmark_report_aggregates_only=true 2>/dev/null |
    awk -v p="$p" '/_median/ { for (i = 1; i <= NF; ++i) if ($i ~ /^ns_per_tet_step=/) v = $i;
                              print "ci figures [" p "] " $1 " " v }'
done
