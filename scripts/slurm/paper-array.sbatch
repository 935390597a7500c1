#!/usr/bin/env bash
# The paper study as a Slurm job array, for sites that forbid long-lived
# make processes on login nodes: array task i runs the ordinary local make
# (pipelines/paper.mk, EXEC local) for the i-th thickness of HI, i.e. its
# mesh-prep, grow chain and measures, with --threads from the task's CPUs.
# The tables need every thickness: scripts/slurm/submit-paper.sh submits
# this array and then, after all its tasks succeeded, one job that builds
# them (the same make, which finds every state done).
#
#   sbatch scripts/slurm/paper-array.sbatch                 # the six thicknesses
#   sbatch --array=0-1 scripts/slurm/paper-array.sbatch W=/scratch/paper   # HI="0.74 1.48" only
#   PAPER_HI="2.48 5.96" sbatch --array=0-1 scripts/slurm/paper-array.sbatch
#
# Arguments are make arguments (W=..., R=..., GA=..., BRAIN=...), passed to
# every task. Submit from the repository root (the job starts in the
# submit folder; submit-paper.sh passes --chdir); the binaries are build/bin
# unless BIN=... is given. The
# resources below fit the finest mesh of the study (a = 0.022: 407k tets,
# grow about 0.35 GiB, mesh-prep 0.2 GiB, spangy N = 1500 and band6 a few GiB) with
# room; a failed or preempted task leaves no half file and its rerun (the
# same sbatch, or --array=<i>) resumes from its last finished state.
#SBATCH --job-name=foldkit-paper
#SBATCH --array=0-5
#SBATCH --cpus-per-task=4
#SBATCH --mem=8G
#SBATCH --time=24:00:00
#SBATCH --output=foldkit-paper-%A_%a.out
#SBATCH --requeue
set -euo pipefail
read -r -a his <<< "${PAPER_HI:-0.74 1.48 1.98 2.48 2.98 5.96}"
i=${SLURM_ARRAY_TASK_ID:?not an array task: submit with sbatch}
[ "$i" -lt "${#his[@]}" ] || { echo "paper-array: task $i, but HI holds ${#his[@]} thicknesses" >&2; exit 2; }
hi=${his[$i]}
echo "paper-array: task $i: Hi $hi mm on $(hostname), ${SLURM_CPUS_PER_TASK:-1} CPUs" >&2
exec make --no-print-directory -f pipelines/paper.mk BIN="$PWD/build/bin" \
  THREADS="${SLURM_CPUS_PER_TASK:-1}" PIPELINE_LOCK_NAME="Hi$hi" "$@" HI="$hi" measures
