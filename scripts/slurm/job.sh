#!/usr/bin/env bash
# The part of scripts/slurm/run.sh that runs inside the Slurm job (srun or
# sbatch): runs the tool command with --threads from the job's own CPU count
# (unless the command sets --threads itself) and records the tool's exit status in STATUS_FILE, so that run.sh can tell
# a verdict of the tool (exit 1 or 2, docs/design.md section 2.2: retrying
# cannot change it) from a job that Slurm cancelled, preempted or lost (no
# status, or a signal's status >= 128: worth a retry).
# Usage: job.sh STATUS_FILE COMMAND [ARGS...]
set -u
status=$1; shift
threads=(--threads "${SLURM_CPUS_PER_TASK:-1}")
for a in "$@"; do [ "$a" = --threads ] && threads=(); done  # the command's own --threads wins
"$@" "${threads[@]}"
rc=$?
echo "$rc" > "$status.tmp" && mv "$status.tmp" "$status"
exit "$rc"
