#!/usr/bin/env bash
# bench_wait_policy.sh: how grow's two threads hand work to each other
# (issue 14: threads that scale, and no collapse beside another busy
# process). grow on the default brain, GA 22 -> 23 (about 500 steps),
# grow's own loop seconds (--report wall_s), 1 thread and 2 threads under
# each libgomp waiting setting in SETTINGS (default: passive, the tools'
# default, and active with spin counts 1e3, 1e4, 1e5), rounds interleaved,
# medians of ROUNDS (default 5); then the same beside one busy process
# (a shell loop, ended by its process id) unless BUSY=0.
# A setting is "policy:spincount" (spincount empty: libgomp's own).
set -u
bin=${FOLDKIT_BIN:?FOLDKIT_BIN: folder of the foldkit tools}
rounds=${ROUNDS:-5}
settings=${SETTINGS:-passive: active:1000 active:10000 active:100000}
echo "cpu:$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2); vector: $(grep -o -w -E 'avx2|avx512f' /proc/cpuinfo | sort -u | tr '\n' ' ')load: $(cut -d' ' -f1-3 /proc/loadavg)"
tmp=$(mktemp -d)
hog=
cleanup() {
  [ -n "$hog" ] && kill "$hog" 2>/dev/null
  rm -rf "$tmp"
}
trap cleanup EXIT
"$bin/mesh-prep" -q --threads 1 -o "$tmp/brain.vtu" || exit 1

# one THREADS SETTING: grow's loop seconds
one() {
  local policy=${2%%:*} spin=${2#*:}
  (
    export OMP_WAIT_POLICY=$policy
    if [ -n "$spin" ]; then export GOMP_SPINCOUNT=$spin; else unset GOMP_SPINCOUNT; fi
    "$bin/grow" -q -f --threads "$1" --to-ga 23 --report "$tmp/r.json" -o "$tmp/s.vtu" "$tmp/brain.vtu"
  ) || return 1
  jq -r .wall_s "$tmp/r.json"
}
median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

table() {
  printf '%-16s %10s %10s %8s\n' setting "1 thread" "2 threads" speedup
  for s in $settings; do
    : >"$tmp/t1.$s" && : >"$tmp/t2.$s"
  done
  for r in $(seq "$rounds"); do
    for s in $settings; do
      one 1 "$s" >>"$tmp/t1.$s" || exit 1
      one 2 "$s" >>"$tmp/t2.$s" || exit 1
    done
  done
  for s in $settings; do
    a=$(median <"$tmp/t1.$s") b=$(median <"$tmp/t2.$s")
    printf '%-16s %10.3f %10.3f %8.2f\n' "$s" "$a" "$b" "$(awk -v a="$a" -v b="$b" 'BEGIN { print a / b }')"
  done
}

echo "quiet (medians of $rounds, loop seconds):"
table
if [ "${BUSY:-1}" != 0 ]; then
  (exec sh -c 'while :; do :; done') &
  hog=$!
  echo "beside one busy process (pid $hog):"
  table
  kill "$hog"
  hog=
fi
