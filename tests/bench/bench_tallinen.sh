#!/usr/bin/env bash
# bench_tallinen.sh [OUT_DIR]: grow against a public Tallinen-derived C++
# code on the same mesh, steps and machine, whole-process wall seconds,
# 1 and 2 threads, runs interleaved (grow, public, grow, ...), medians of
# ROUNDS (default 3); then the cost per tet-step of each loop alone, from the
# difference against a short run of both (GA 22 -> 22.05, the same steps).
# The public program is not part of foldkit and is
# never built here: give its binary as FOLDKIT_TALLINEN_BIN. It is called as
#   MAX_STEPS=N OMP_NUM_THREADS=T $FOLDKIT_TALLINEN_BIN $FOLDKIT_TALLINEN_ARGS
# from a work folder holding brain.mesh (the default brain, written by
# mesh-prep and mesh-convert, coordinates to 6 decimals), ones.txt, nodes.txt
# (1 on surface nodes, else 2) and map.txt (per-node lists as that code's
# batch scripts read them); FOLDKIT_TALLINEN_ARGS defaults to the argument
# list of MireiaAlenya/BrainGrowthModel's Batches/growth.cpp, with a step cap
# MAX_STEPS patched in by whoever built it (results/bench/README.md).
# grow runs GA 22 -> 23 on the same mesh; N is grow's step count.
set -u
out=$(cd "${1:-.}" && pwd) || exit 2  # absolute: the runs happen in a temporary folder
rounds=${ROUNDS:-3}
cpu="cpu:$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2); vector: $(grep -o -w -E 'avx2|avx512f' /proc/cpuinfo | sort -u | tr '\n' ' ')simd path: ${FOLDKIT_SIMD:-auto}; load: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "$cpu"
if [ -z "${FOLDKIT_TALLINEN_BIN:-}" ] || [ ! -x "${FOLDKIT_TALLINEN_BIN:-}" ]; then
  echo "bench_tallinen: skipped (set FOLDKIT_TALLINEN_BIN to a built public Tallinen-derived binary)"
  exit 0
fi
bin=${FOLDKIT_BIN:?FOLDKIT_BIN: folder of the foldkit tools}
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1
"$bin/mesh-prep" -q --threads 1 -o brain.vtu || exit 1
"$bin/mesh-convert" -q brain.vtu -o full.mesh || exit 1
nn=$(head -1 full.mesh)
# Its reader takes tokens into 10-char buffers: 6 decimals.
awk -v nn="$nn" 'NR >= 2 && NR <= nn + 1 { printf "%.6f %.6f %.6f\n", $1, $2, $3; next } { print }' full.mesh > brain.mesh
awk -v nn="$nn" 'BEGIN { print nn; for (i = 0; i < nn; i++) print 1 }' > ones.txt
awk -v nn="$nn" 'BEGIN { print nn; print 1; for (i = 1; i < nn; i++) print 0 }' > map.txt
awk -v nn="$nn" 'NR == nn + 2 { ne = $1 } NR > nn + 3 + ne { s[$2]; s[$3]; s[$4] }
  END { print nn; for (i = 1; i <= nn; i++) print (i in s) ? 1 : 2 }' brain.mesh > nodes.txt
args=${FOLDKIT_TALLINEN_ARGS:-1.48 brain.mesh ones.txt nodes.txt res map.txt 1 B 1 22 1.829 0 2 B}
mkdir -p res
"$bin/grow" -q --threads 1 --to-ga 23 --log-every 1 --log log.csv -o s23.vtu brain.vtu || exit 1
steps=$(tail -1 log.csv | cut -d, -f1)
steps=$((steps + 1))
# A short run of both codes, the same few steps: its time is the fixed cost
# (start, reading, setup, writing), so (long - short) / (steps - few) / tets
# is the cost per tet-step of each code's loop alone.
"$bin/grow" -q --threads 1 --to-ga 22.05 --log-every 1 --log logs.csv -o s22.vtu brain.vtu || exit 1
few=$(tail -1 logs.csv | cut -d, -f1)
few=$((few + 1))
tets=$(sed -n "$((nn + 2))p" brain.mesh)
echo "$cpu" > "$out/bench_tallinen.txt"
echo "mesh: $tets tets, $nn nodes; $steps steps (grow GA 22 -> 23), short runs $few steps (GA 22 -> 22.05)" | tee -a "$out/bench_tallinen.txt"
wall() { local t0 t1; t0=$(date +%s.%N); "$@" > /dev/null 2>&1 || echo "FAILED: $*" >&2; t1=$(date +%s.%N); echo "$t1 - $t0" | bc; }
median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
for t in 1 2; do
  : > g$t; : > p$t; : > gs$t; : > ps$t
  for r in $(seq 1 "$rounds"); do
    wall "$bin/grow" -q -f --threads "$t" --to-ga 23 -o s.vtu brain.vtu >> g$t
    # shellcheck disable=SC2086
    wall env MAX_STEPS="$steps" OMP_NUM_THREADS="$t" "$FOLDKIT_TALLINEN_BIN" $args >> p$t
    wall "$bin/grow" -q -f --threads "$t" --to-ga 22.05 -o s.vtu brain.vtu >> gs$t
    # shellcheck disable=SC2086
    wall env MAX_STEPS="$few" OMP_NUM_THREADS="$t" "$FOLDKIT_TALLINEN_BIN" $args >> ps$t
  done
  g=$(median < g$t) p=$(median < p$t) gs=$(median < gs$t) ps=$(median < ps$t)
  echo "threads $t: grow $g s, public $p s (medians of $rounds; runs grow $(tr '\n' ' ' < g$t)public $(tr '\n' ' ' < p$t)); public / grow = $(echo "scale=2; $p / $g" | bc)"
  ng=$(echo "scale=1; ($g - $gs) * 10^9 / ($steps - $few) / $tets" | bc)
  np=$(echo "scale=1; ($p - $ps) * 10^9 / ($steps - $few) / $tets" | bc)
  echo "threads $t: per tet-step (long - short runs of $few steps: grow $gs s, public $ps s): grow $ng ns, public $np ns; public / grow = $(echo "scale=2; $np / $ng" | bc)"
done | tee -a "$out/bench_tallinen.txt"
