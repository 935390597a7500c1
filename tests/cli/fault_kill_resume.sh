#!/usr/bin/env bash
# Faults: grow on a 403,200-tet state killed with SIGKILL at random points
# (ten kills; during the loop, a checkpoint write or the output write) never
# leaves a partial or temporary file, and rerunning the same command resumes
# from the last checkpoint to the bytes of an uninterrupted run
# (docs/design.md sections 4.8.1 and 6).
source "${BASH_SOURCE%/*}/helpers/common.sh"
"$BIN/scene-slab" -q --nx 160 --ny 10 --nz 42 -o slab.vtu
args=(slab.vtu --to-ga 22.012 --thickness-mm 0.59 --thickening-mm 0 --threads 2)
# Kill points are drawn in CPU time of the run (utime + stime, in clock
# ticks): on a loaded machine wall time says little about how far it got.
"$BIN/grow" -q "${args[@]}" -o whole.vtu
TIMEFORMAT='%3U %3S'
mkdir ref
{ time "$BIN/grow" -q "${args[@]}" -o ref/out.vtu --checkpoint ref/ck.vtu --checkpoint-every 3; } 2>cpu.txt
same_data whole.vtu ref/out.vtu || fail "writing checkpoints changed the result"
run_ticks=$(awk -v hz="$(getconf CLK_TCK)" '{ printf "%d", ($1 + $2) * hz }' cpu.txt)
[ "$run_ticks" -gt 0 ] || fail "could not measure the run's CPU time: $(cat cpu.txt)"
ticks_of() { awk '{ sub(/^.*\) /, ""); print $12 + $13 }' "/proc/$1/stat" 2>/dev/null || echo -1; }
grep -q 'NumberOfCells="403200"' slab.vtu || fail "the scene is not 403,200 tets"

seed=${FAULT_SEED:-$(date +%s)}
echo "uninterrupted run: $run_ticks CPU ticks; kill points from seed $seed (FAULT_SEED=$seed)"
RANDOM=$seed
mkdir run
check_dir() {  # only complete files may be in run/: the output and the checkpoint
  local f
  for f in run/* run/.[!.]*; do
    [ -e "$f" ] || continue
    case $f in
      run/out.vtu | run/ck.vtu) "$BIN/mesh-convert" -q "$f" -o check.vtk --force ||
        fail "$1: $f is not a complete state" ;;
      *) ls -la run >&2; fail "$1: $f left behind" ;;
    esac
  done
}
kills=0 resumed=0 tries=0
while [ $kills -lt 10 ]; do
  tries=$((tries + 1))
  [ $tries -le 40 ] || fail "only $kills kills in 40 tries"
  rm -f run/out.vtu
  "$BIN/grow" "${args[@]}" -o run/out.vtu --checkpoint run/ck.vtu --checkpoint-every 3 \
    2>>grow.err &
  pid=$!
  # Uniform over the uninterrupted run's CPU time: from reading the input,
  # through the loop and its checkpoint writes, to the output write.
  target=$(((RANDOM * 32768 + RANDOM) % run_ticks))
  while t=$(ticks_of "$pid") && [ "$t" -ge 0 ] && [ "$t" -lt "$target" ]; do sleep 0.01; done
  if kill -9 "$pid" 2>/dev/null; then
    rc=0; wait "$pid" || rc=$?
    if [ $rc -eq 137 ]; then kills=$((kills + 1)); check_dir "after kill $kills"; fi
  else
    wait "$pid" || fail "grow failed without a kill"
  fi
done
# The tenth rerun goes to the end.
rm -f run/out.vtu
"$BIN/grow" "${args[@]}" -o run/out.vtu --checkpoint run/ck.vtu --checkpoint-every 3 2>>grow.err
check_dir "after the final run"
resumed=$(grep -c 'resuming from checkpoint' grow.err || true)
echo "$kills kills, $resumed resumed runs"
[ "$resumed" -ge 1 ] || fail "no run resumed from a checkpoint"
[ ! -e run/ck.vtu ] || fail "the checkpoint was not removed after the output was written"
same_data whole.vtu run/out.vtu || fail "resumed result differs from the uninterrupted run"
exit 0
