#!/usr/bin/env bash
# Submits the paper study as a job array (scripts/slurm/paper-array.sbatch,
# one task per thickness) and a job that builds the tables and figures once
# every task has succeeded (sbatch --dependency=afterok). Returns at once,
# printing both job ids; nothing stays on the login node. Both jobs run in
# the repository root, whatever the current folder.
#   scripts/slurm/submit-paper.sh [make arguments: W=... R=... GA=...]
#   PAPER_HI="2.48 5.96" scripts/slurm/submit-paper.sh
# Environment: PAPER_HI (the thicknesses, one array task each; default the
# study's six), PAPER_TABLES (make targets of the last job; default all),
# PAPER_LOGS (job output folder; default build/slurm), SBATCH_OPTS (extra
# sbatch options for both, e.g. "--partition long --account x").
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
his=${PAPER_HI:-0.74 1.48 1.98 2.48 2.98 5.96}
n=$(wc -w <<< "$his")
[ "$n" -ge 1 ] || { echo "submit-paper: PAPER_HI is empty" >&2; exit 2; }
logs=${PAPER_LOGS:-$root/build/slurm}
mkdir -p "$logs"
# shellcheck disable=SC2206
opts=(${SBATCH_OPTS:-})
export PAPER_HI=$his
array=$(sbatch --parsable --chdir "$root" --output "$logs/foldkit-paper-%A_%a.out" "${opts[@]}" \
  --array=0-$((n - 1)) "$root/scripts/slurm/paper-array.sbatch" "$@")
array=${array%%;*}
# The tables: the same make over all thicknesses; every state already exists.
args=$(printf ' %q' "$@")
tables=$(sbatch --parsable --chdir "$root" --output "$logs/foldkit-paper-tables-%j.out" "${opts[@]}" \
  --dependency=afterok:"$array" --kill-on-invalid-dep=yes --job-name foldkit-paper-tables \
  --cpus-per-task 1 --mem 2G \
  --wrap "make --no-print-directory -f pipelines/paper.mk BIN=$(printf %q "$root/build/bin")$args HI=$(printf %q "$his") ${PAPER_TABLES:-all}")
tables=${tables%%;*}
echo "submitted: array $array ($n thicknesses: $his), tables $tables (after all tasks succeed); logs in $logs"
