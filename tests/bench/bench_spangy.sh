#!/usr/bin/env bash
# spangy on the shared meshes (slam_example_mesh.gii, 2328 vertices, and
# lh.gii, 40962 vertices), N = 1500 eigenpairs, --threads 2: median over
# REPS runs (default 3) of wall-clock total and of each phase (curvature,
# assembly, factorisation, eigen-solve, spectrum), from the JSON timings_s.
# Targets (issue 5): small mesh < 2 s, lh.gii < 30 s. Also writes
# $1/bench_spangy.txt when an output folder is given.
set -u
BIN=${FOLDKIT_BIN:?FOLDKIT_BIN not set (run through tests/bench/run.sh)}
SHARED=${FOLDKIT_SHARED:-../shared}
out=${1:-}
reps=${REPS:-3}
threads=${THREADS:-2}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
lines=()
for mesh in slam_example_mesh.gii lh.gii; do
  f="$SHARED/data/$mesh"
  if [ ! -f "$f" ]; then echo "spangy $mesh: skipped ($f absent)"; continue; fi
  for ((r = 0; r < reps; r++)); do
    "$BIN/spangy" "$f" --eigenpairs 1500 --threads "$threads" -q -f -o "$work/r$r.json" || exit 1
  done
  line=$(/usr/bin/python3 - "$work" "$reps" "$mesh" <<'PY'
import json, statistics, sys
work, reps, mesh = sys.argv[1], int(sys.argv[2]), sys.argv[3]
runs = [json.load(open(f"{work}/r{r}.json")) for r in range(reps)]
med = lambda k: statistics.median(r["timings_s"][k] for r in runs)
keys = ["curvature", "assembly", "factorisation", "eigen_solve", "spectrum"]
r0 = runs[0]
print(f"spangy {mesh:22s} N=1500  median total {med('total'):6.2f} s  (" +
      ", ".join(f"{k} {med(k):.2f}" for k in keys) + f")  slices {r0['eigen_solver']['slices']}" +
      "  band_power " + " ".join(f"{p:.4g}" for p in r0["band_power"]))
PY
)
  echo "$line"
  lines+=("$line")
done
[ -n "$out" ] && [ ${#lines[@]} -gt 0 ] && printf '%s\n' "${lines[@]}" >"$out/bench_spangy.txt"
exit 0
