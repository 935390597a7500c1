#!/usr/bin/env bash
# Executor wrapper of the pipelines (EXEC=slurm in pipelines/common.mk): runs
# one heavy step (mesh-prep, a grow segment, spangy) as a Slurm job and
# returns its exit status, so Make keeps the DAG and `make -jN` means N
# concurrent jobs. CPUs and memory come from the step's own size (rules
# below) unless given; the tool gets --threads $SLURM_CPUS_PER_TASK.
#
# Usage: run.sh --name JOB --estimate mesh-prep|grow|spangy --input X
#               [--cpus N] [--mem-mb M] [--max-cpus N] [--retries N]
#               [--submit srun|sbatch] [--logs DIR] [--opts "SLURM OPTIONS"]
#               -- COMMAND [ARGS...]
#   --input: mesh-prep: its surface spacing (model units); grow: the input
#            state; spangy: the input surface.
#   --submit srun (default): output streams to this terminal; sbatch: a
#            batch job (sbatch --wait), its output in DIR/JOB.out, shown
#            when it ends.
#   --retries N: rerun a job that Slurm cancelled, preempted or lost up to N
#            times; a failure of the tool itself (exit 1 or 2) is final.
#   --opts: passed to srun/sbatch as is (e.g. "--partition long --time 4:00:00").
#
# Estimates (measured on the built-in brain, docs/design.md section 8):
#   grow:      T = tets of the input state (NumberOfCells in its VTK header);
#              CPUs = ceil(T / 50000); memory = 256 MiB + 2 KiB per tet (the
#              measured peak is about 0.8 KiB per tet + 7 MiB).
#   mesh-prep: T = 5.5 / a^3 tets expected at surface spacing a (model
#              units); CPUs = ceil(T / 50000); memory = 256 MiB + 2 KiB per
#              tet (measured about 0.5 KiB per tet).
#   spangy:    V = vertices of the surface; CPUs = ceil(V / 20000); memory =
#              spangy's own estimate for that --threads (the same command
#              run here with --max-memory-gib 1e-9, which stops before the
#              eigen-solve and names it) x 1.25 + 256 MiB; when the probe
#              gives no estimate, 256 MiB + 16 bytes x V x N (N from
#              --eigenpairs, default 1500, 4000 for band6).
#   CPUs are capped at --max-cpus (default 8), memory is rounded up to MiB.
set -u
name='' kind='' input='' cpus='' mem='' maxcpus=8 retries=0 submit=srun logs=slurm-logs opts=''
while [ $# -gt 0 ]; do
  case $1 in
    --name) name=$2; shift 2 ;;
    --estimate) kind=$2; shift 2 ;;
    --input) input=$2; shift 2 ;;
    --cpus) cpus=$2; shift 2 ;;
    --mem-mb) mem=$2; shift 2 ;;
    --max-cpus) maxcpus=$2; shift 2 ;;
    --retries) retries=$2; shift 2 ;;
    --submit) submit=$2; shift 2 ;;
    --logs) logs=$2; shift 2 ;;
    --opts) opts=$2; shift 2 ;;
    --) shift; break ;;
    *) echo "slurm/run.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
done
[ -n "$name" ] && [ $# -gt 0 ] || { echo "slurm/run.sh: usage: run.sh --name JOB [options] -- COMMAND..." >&2; exit 2; }
case $submit in srun|sbatch) ;; *) echo "slurm/run.sh: --submit must be srun or sbatch, not '$submit'" >&2; exit 2 ;; esac
case $retries in ''|*[!0-9]*) echo "slurm/run.sh: --retries must be a count, not '$retries'" >&2; exit 2 ;; esac
here=$(cd "$(dirname "$0")" && pwd)

vtk_count() {  # vtk_count FILE ATTRIBUTE: NumberOfCells/NumberOfPoints of the first Piece
  head -c 65536 "$1" 2>/dev/null | tr -d '\0' | grep -o "$2=\"[0-9]*\"" | head -n1 | tr -dc 0-9
}
ceil_div() { echo $((($1 + $2 - 1) / $2)); }
cap() { local c=$1; [ "$c" -lt 1 ] && c=1; [ "$c" -gt "$maxcpus" ] && c=$maxcpus; echo "$c"; }

case $kind in
  grow)
    t=$(vtk_count "$input" NumberOfCells); t=${t:-100000}
    [ -n "$cpus" ] || cpus=$(cap "$(ceil_div "$t" 50000)")
    [ -n "$mem" ] || mem=$((256 + (t * 2048 + 1048575) / 1048576)) ;;
  mesh-prep)
    t=$(awk -v a="${input:-0.05}" 'BEGIN { printf "%d", 5.5 / (a * a * a) }')
    [ -n "$cpus" ] || cpus=$(cap "$(ceil_div "$t" 50000)")
    [ -n "$mem" ] || mem=$((256 + (t * 2048 + 1048575) / 1048576)) ;;
  spangy)
    v=$(vtk_count "$input" NumberOfPoints); v=${v:-50000}
    [ -n "$cpus" ] || cpus=$(cap "$(ceil_div "$v" 20000)")
    if [ -z "$mem" ]; then
      threads=(--threads "$cpus")
      for a in "$@"; do [ "$a" = --threads ] && threads=(); done
      gib=$("$@" "${threads[@]}" --max-memory-gib 1e-9 2>&1 >/dev/null |
            sed -n 's/.* need about \([0-9.e+-]*\) GiB (estimate).*/\1/p' | head -n1)
      if [ -n "$gib" ]; then
        mem=$(awk -v g="$gib" 'BEGIN { printf "%d", 256 + g * 1.25 * 1024 + 0.999 }')
      else
        n=$(printf '%s\n' "$@" | awk 'p { print; exit } $0 == "--eigenpairs" { p = 1 }'); n=${n:-1500}
        # --eigenpairs band6 chooses N from the surface: about 3000 on the brains.
        case $n in *[!0-9]*) n=4000 ;; esac
        mem=$(awk -v v="$v" -v n="$n" 'BEGIN { printf "%d", 256 + 16 * v * n / 1048576 + 0.999 }')
      fi
    fi ;;
  '') [ -n "$cpus" ] || cpus=1; [ -n "$mem" ] || mem=1024 ;;
  *) echo "slurm/run.sh: --estimate must be mesh-prep, grow or spangy, not '$kind'" >&2; exit 2 ;;
esac

mkdir -p "$logs" || exit 1
status=$logs/$name.status
# shellcheck disable=SC2206
extra=($opts)
attempt=0
while :; do
  rm -f "$status"
  echo "slurm: $name: $submit --cpus-per-task $cpus --mem ${mem}M${opts:+ $opts}$([ "$attempt" -gt 0 ] && echo " (retry $attempt of $retries)")" >&2
  if [ "$submit" = srun ]; then
    srun --job-name "$name" --nodes 1 --ntasks 1 --cpus-per-task "$cpus" --mem "${mem}M" \
      "${extra[@]}" "$here/job.sh" "$status" "$@"
    rc=$?
  else
    out=$logs/$name.out
    rm -f "$out" "$logs/$name.jobid"
    sbatch --parsable --wait --job-name "$name" --nodes 1 --ntasks 1 --cpus-per-task "$cpus" \
      --mem "${mem}M" --output "$out" "${extra[@]}" "$here/job.sh" "$status" "$@" > "$logs/$name.jobid" &
    sb=$!
    # Make interrupted: cancel the batch job too (sbatch --wait would leave it running).
    trap 'id=$(head -n1 "$logs/$name.jobid" 2>/dev/null | cut -d";" -f1); [ -n "$id" ] && scancel "$id"; kill $sb 2>/dev/null; exit 130' INT TERM
    wait $sb
    rc=$?
    trap - INT TERM
    [ -f "$out" ] && cat "$out" >&2
    rm -f "$logs/$name.jobid"
  fi
  [ "$rc" -eq 0 ] && { rm -f "$status"; exit 0; }
  tool=$(cat "$status" 2>/dev/null)
  rm -f "$status"
  case $tool in
    1|2) echo "slurm: $name: the tool failed (exit $tool): not retried" >&2; exit "$tool" ;;
  esac
  if [ "$attempt" -ge "$retries" ]; then
    echo "slurm: $name: job failed (exit $rc${tool:+, tool status $tool})$([ "$retries" -gt 0 ] && echo ", after $attempt retries")" >&2
    exit "$rc"
  fi
  attempt=$((attempt + 1))
  echo "slurm: $name: job ended without a result (exit $rc${tool:+, tool status $tool}): resubmitting" >&2
done
