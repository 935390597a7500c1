# The paper pipeline through a real Slurm (EXEC=slurm): a one-node cluster
# on localhost, configured and started by this test in a temporary folder
# (munged, slurmctld, slurmd as background processes, stopped by their PIDs
# on exit), runs a two-thickness, two-segment sweep with tiny meshes. Checks:
# the states, surfaces, GI, SPANGY (but timings) and the table are the bytes
# of a local run of the same sweep; a run stopped half-way resumes from its
# last finished state; sbatch --wait mode and the job-array recipe
# (scripts/slurm/submit-paper.sh) give the same bytes; a failing
# tool stops Make, leaves no file and is not retried; a job cancelled by
# Slurm is resubmitted under --retries and fails without it.
# Installs nothing: the Debian packages slurm-wlm and munge come from
# scripts/deps.sh; skipped (77) only when their binaries are absent.
source "${BASH_SOURCE%/*}/helpers/common.sh"
root=$(cd "${BASH_SOURCE%/*}/../.." && pwd)
for b in munged slurmctld slurmd srun sbatch sinfo squeue scancel; do
  command -v "$b" > /dev/null || skip "skipped: $b absent (Debian packages slurm-wlm and munge: scripts/deps.sh)"
done

# ---- the cluster ------------------------------------------------------------
# A short path of its own: munged's socket path must fit in sun_path.
C=$(mktemp -d /tmp/foldkit-slurm.XXXXXX)
chmod 700 "$C"
pids=()
stop_cluster() {
  local p
  for p in "${pids[@]}"; do kill "$p" 2> /dev/null || true; done
  for p in "${pids[@]}"; do
    for _ in $(seq 1 50); do kill -0 "$p" 2> /dev/null || break; sleep 0.1; done
    kill -9 "$p" 2> /dev/null || true
  done
  rm -rf "$C"
}
trap stop_cluster EXIT
mkdir -p "$C/munge" "$C/state" "$C/spool" "$C/log"
head -c 1024 /dev/urandom > "$C/munge/munge.key"
chmod 400 "$C/munge/munge.key"
freeport() { "$PY" -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }
ctld_port=$(freeport)
d_port=$(freeport)
[ "$ctld_port" != "$d_port" ] || d_port=$((ctld_port + 1))
cat > "$C/slurm.conf" << EOF
ClusterName=foldkit-test
SlurmctldHost=localhost
SlurmctldPort=$ctld_port
SlurmdPort=$d_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$C/munge/munge.socket.2
StateSaveLocation=$C/state
SlurmdSpoolDir=$C/spool
SlurmctldPidFile=$C/slurmctld.pid
SlurmdPidFile=$C/slurmd.pid
SlurmctldLogFile=$C/log/slurmctld.log
SlurmdLogFile=$C/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU_Memory
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
ReturnToService=2
NodeName=localhost NodeAddr=127.0.0.1 CPUs=2 RealMemory=3072 State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$C/slurm.conf
munged --foreground --force --socket="$C/munge/munge.socket.2" --key-file="$C/munge/munge.key" \
  --pid-file="$C/munge/munged.pid" --seed-file="$C/munge/munged.seed" --log-file="$C/log/munged.log" \
  > "$C/log/munged.out" 2>&1 &
pids+=($!)
for _ in $(seq 1 50); do [ -S "$C/munge/munge.socket.2" ] && break; sleep 0.1; done
[ -S "$C/munge/munge.socket.2" ] || { cat "$C/log/munged.out"; fail "munged did not start"; }
slurmctld -D -f "$SLURM_CONF" > "$C/log/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -N localhost -f "$SLURM_CONF" > "$C/log/slurmd.out" 2>&1 &
pids+=($!)
up=0
for _ in $(seq 1 60); do
  if [ "$(sinfo -h -n localhost -o %t 2> /dev/null)" = idle ]; then up=1; break; fi
  sleep 0.5
done
[ $up -eq 1 ] || { tail -n 20 "$C"/log/*; fail "the Slurm node did not become idle in 30 s"; }
echo "slurm up: $(sinfo -h -o '%P %a %D %t %N')"

# ---- the sweep: local, then through Slurm -------------------------------------
# The surfaces here have about 300 vertices, fewer than --eigenpairs band6
# needs (band 6 up to 2048 lambda_1): the second SPANGY run gets a fixed N.
band6="--eigenpairs 90"
sweep() {  # sweep DIR [make args...]: states and measures plus the table, in DIR/{w,r}
  local d=$PWD/$1; shift
  make --no-print-directory -C "$root" -f pipelines/paper.mk BIN="$BIN" W="$d/w" R="$d/r" \
    HI="2.48 5.96" GA="${GA_LIST:-22 22.5 23}" SPACING_2.48=0.2 SPACING_5.96=0.2 \
    SPANGY_OPTS="--eigenpairs 80" SPANGY_BAND6_OPTS="$band6" -j2 "$@" measures "$d/r/table.csv"
}
sweep local > local.log 2>&1 || { cat local.log; fail "local sweep failed"; }
[ -d local/w/slurm ] && fail "a local run made Slurm logs"

# Through Slurm, stopped after the first segment, then resumed: the second
# make must not redo the first segment.
GA_LIST="22 22.5" sweep slurm EXEC=slurm > slurm1.log 2>&1 || { cat slurm1.log "$C"/log/slurmctld.log; fail "Slurm sweep (first segment) failed"; }
grep -q "slurm: foldkit-Hi2.48-grow-22-22.5: srun --cpus-per-task 1 --mem" slurm1.log ||
  { cat slurm1.log; fail "the grow segment did not go through srun with its job name"; }
grep -q "slurm: foldkit-Hi5.96-spangy-22.5: srun" slurm1.log || fail "spangy did not go through srun"
grep -q "slurm: foldkit-Hi2.48-mesh-prep: srun" slurm1.log || fail "mesh-prep did not go through srun"
sweep slurm EXEC=slurm > slurm2.log 2>&1 || { cat slurm2.log; fail "Slurm sweep (resumed) failed"; }
grep -q "grow 22 -> 22.5" slurm2.log && fail "the resumed Slurm sweep re-ran a finished segment"
grep -q "slurm: foldkit-Hi5.96-grow-22.5-23: srun" slurm2.log || { cat slurm2.log; fail "the resumed sweep did not grow 22.5 -> 23"; }
[ -z "$(sweep slurm EXEC=slurm -n 2>&1 | grep -E "$BIN/|slurm/run.sh")" ] || fail "a finished Slurm sweep would run tools again"

same() {  # same DIR: DIR's results are the bytes of the local run
  local f n=0
  for f in $(cd local/w && find . -name '*.vtu' -o -name gi.json | sort); do
    same_data "local/w/$f" "$1/w/$f" || fail "$f differs between the local and the $1 run"
    n=$((n + 1))
  done
  [ $n -eq 18 ] || fail "expected 18 states, surfaces and GI files, found $n"
  for f in $(cd local/w && find . -name 'spangy*.json' | sort); do
    # timings and the memory estimate depend on the run (--threads); the input path on W.
    "$BIN/json-diff" "local/w/$f" "$1/w/$f" --rtol 0 --atol 0 --ignore timings_s \
      --ignore memory_estimate_gib --ignore surface > /dev/null ||
      fail "$f: SPANGY results differ between the local and the $1 run"
  done
  # The table names the files; relative to W they must agree.
  diff <(grep -v '^#' local/r/table.csv | sed "s#$PWD/local/w##g") \
    <(grep -v '^#' "$1/r/table.csv" | sed "s#$PWD/$1/w##g") ||
    fail "table.csv differs between the local and the $1 run"
}
same slurm

# sbatch --wait instead of srun: same bytes, job output shown from its log.
sweep sbatch EXEC=slurm SLURM_SUBMIT=sbatch > sbatch.log 2>&1 || { cat sbatch.log; fail "sbatch sweep failed"; }
grep -q "slurm: foldkit-Hi5.96-grow-22.5-23: sbatch" sbatch.log || fail "the sbatch sweep did not use sbatch"
# (-e, not -s: the tools run with --quiet, which now silences their warnings too,
# so a job may print nothing.)
[ -e sbatch/w/slurm/foldkit-Hi2.48-spangy-23.out ] || fail "sbatch left no job log"
same sbatch

# The job-array recipe (no make on the login node): one task per thickness,
# then the table once both succeeded. Same bytes again. BIN: the binaries
# under test (the recipe's default, the repository's build/bin, is another
# build under make test SANITIZE=...).
PAPER_HI="2.48 5.96" PAPER_TABLES="$PWD/array/r/table.csv" PAPER_LOGS="$PWD/array-logs" \
  SBATCH_OPTS="--cpus-per-task 1 --mem 1G" "$root/scripts/slurm/submit-paper.sh" \
  BIN="$BIN" W="$PWD/array/w" R="$PWD/array/r" GA="22 22.5 23" SPACING_2.48=0.2 SPACING_5.96=0.2 \
  SPANGY_OPTS="--eigenpairs 80" SPANGY_BAND6_OPTS="$band6" > array.log 2>&1 || { cat array.log; fail "submit-paper.sh failed"; }
grep -q "^submitted: array [0-9]*" array.log || { cat array.log; fail "submit-paper.sh printed no job ids"; }
for _ in $(seq 1 300); do
  [ -z "$(squeue -h -o %i 2> /dev/null)" ] && break
  sleep 0.5
done
[ -z "$(squeue -h -o %i)" ] && [ -s array/r/table.csv ] ||
  { squeue; cat array.log array-logs/* 2> /dev/null; fail "the job array and its table job did not finish in 150 s"; }
grep -q "paper-array: task 1: Hi 5.96 mm" array-logs/foldkit-paper-*_1.out || fail "array task 1 did not run Hi 5.96"
same array

# ---- failures ---------------------------------------------------------------
# A tool that fails (grow backwards in time: exit 1) stops Make, leaves no
# state, and is not retried even with RETRIES.
rc=0
GA_LIST="23 22.5" sweep slurm EXEC=slurm RETRIES=2 > back.log 2>&1 || rc=$?
[ $rc -ne 0 ] || { cat back.log; fail "make succeeded although grow failed in its job"; }
grep -q "foldkit-Hi2.48-grow-23-22.5: the tool failed (exit [12]): not retried" back.log ||
  { cat back.log; fail "a failed tool was not reported as final"; }
grep -q "resubmitting" back.log && fail "a failed tool was retried"
[ -e slurm/w/Hi2.48-s0.2/GA22.5/state.vtu ] || fail "the earlier state was lost"
same_data local/w/Hi2.48-s0.2/GA22.5/state.vtu slurm/w/Hi2.48-s0.2/GA22.5/state.vtu ||
  fail "a failed segment changed an existing state"

# A job that Slurm cancels (as when preempted): resubmitted with --retries,
# failed without. The command sleeps on its first attempt only.
cancel_job() {  # cancel_job NAME: scancel the job NAME once it runs
  local id=
  for _ in $(seq 1 100); do
    id=$(squeue -h -n "$1" -t RUNNING -o %i 2> /dev/null | head -n1)
    [ -n "$id" ] && [ -e "$2" ] && break
    sleep 0.2
  done
  [ -n "$id" ] || return 1
  scancel "$id"
}
cmd='if [ ! -e "$0.started" ]; then touch "$0.started"; sleep 60; fi; echo finished > "$0"'
"$root/scripts/slurm/run.sh" --name foldkit-test-retry --cpus 1 --mem-mb 100 --retries 1 --logs "$PWD/logs" \
  -- bash -c "$cmd" "$PWD/retry.txt" > retry.log 2>&1 &
rp=$!
cancel_job foldkit-test-retry "$PWD/retry.txt.started" || fail "the retry test job never ran"
wait $rp || { cat retry.log; fail "a cancelled job with --retries 1 did not succeed on resubmission"; }
grep -q "resubmitting" retry.log || { cat retry.log; fail "the cancelled job was not resubmitted"; }
[ "$(cat retry.txt)" = finished ] || fail "the resubmitted job did not finish"
"$root/scripts/slurm/run.sh" --name foldkit-test-noretry --cpus 1 --mem-mb 100 --logs "$PWD/logs" \
  -- bash -c "$cmd" "$PWD/noretry.txt" > noretry.log 2>&1 &
rp=$!
cancel_job foldkit-test-noretry "$PWD/noretry.txt.started" || fail "the no-retry test job never ran"
rc=0
wait $rp || rc=$?
[ $rc -ne 0 ] || { cat noretry.log; fail "a cancelled job reported success"; }
[ -e noretry.txt ] && fail "a cancelled job wrote its output"
echo "slurm pipeline ok"
