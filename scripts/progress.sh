#!/usr/bin/env bash
# One pipeline step's line: scripts/progress.sh step NAME LABEL...
# Called by the recipes of pipelines/*.mk through $(call step,LABEL)
# (pipelines/common.mk). Under scripts/pipeline.sh (FOLDKIT_PROGRESS set) it
# prints "[NAME k/N, MM:SS elapsed, ETA MM:SS] LABEL"; run directly by make
# -f, without a count, "[NAME] LABEL". Safe under make -j: the count is
# updated under flock.
set -euo pipefail
[ "${1:-}" = step ] || { echo "usage: progress.sh step NAME LABEL..." >&2; exit 2; }
name=$2
shift 2
label="$*"
dir=${FOLDKIT_PROGRESS:-}
if [ -z "$dir" ] || [ ! -f "$dir/total" ]; then
  echo "[$name] $label"
  exit 0
fi
mmss() { local s=$1; if [ "$s" -ge 3600 ]; then printf '%d:%02d:%02d' $((s / 3600)) $((s / 60 % 60)) $((s % 60)); else printf '%02d:%02d' $((s / 60)) $((s % 60)); fi; }
{
  flock 9
  k=$(($(cat "$dir/count") + 1))
  echo "$k" >"$dir/count"
} 9>"$dir/lock"
total=$(cat "$dir/total")
[ "$k" -gt "$total" ] && total=$k  # a step the dry run could not see
elapsed=$(($(date +%s) - $(cat "$dir/start")))
done_steps=$((k - 1))
if [ "$done_steps" -gt 0 ]; then
  eta=$(mmss $((elapsed * (total - done_steps) / done_steps)))
else
  eta=--:--
fi
echo "[$name $k/$total, $(mmss "$elapsed") elapsed, ETA $eta] $label"
