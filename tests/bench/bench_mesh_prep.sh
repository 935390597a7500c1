#!/usr/bin/env bash
# mesh-prep on the default brain at three surface spacings (model units):
# median wall-clock seconds of 3 runs and the mesh size. One line per spacing;
# also writes $1/bench_mesh_prep.txt when an output folder is given.
set -u
BIN=${FOLDKIT_BIN:?FOLDKIT_BIN not set (run through tests/bench/run.sh)}
out=${1:-}
reps=${REPS:-3}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
lines=()
for spacing in 0.08 0.05 0.035; do
  times=()
  for ((r = 0; r < reps; r++)); do
    start=$(date +%s.%N)
    "$BIN/mesh-prep" -q -f --surface-spacing "$spacing" -o "$work/s.vtu" --report "$work/r.json" || exit 1
    end=$(date +%s.%N)
    times+=("$(awk -v a="$start" -v b="$end" 'BEGIN { print b - a }')")
  done
  median=$(printf '%s\n' "${times[@]}" | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}')
  read -r tets nodes tris a <<<"$(/usr/bin/python3 -c "
import json; r = json.load(open('$work/r.json'))
print(r['tets'], r['nodes'], r['surface_triangles'], '%.4f' % r['mesh_spacing_model'])")"
  line=$(printf 'mesh-prep default brain  surface-spacing %-6s  median %6.2f s  %7d tets  %6d nodes  %6d surface triangles  a %s' \
    "$spacing" "$median" "$tets" "$nodes" "$tris" "$a")
  echo "$line"
  lines+=("$line")
done
[ -n "$out" ] && printf '%s\n' "${lines[@]}" >"$out/bench_mesh_prep.txt"
exit 0
