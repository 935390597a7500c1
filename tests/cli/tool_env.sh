#!/usr/bin/env bash
# The settings every tool gives itself before main() (lib/core/tool_main.cpp,
# docs/design.md section 8.1), seen in a running grow: OMP_WAIT_POLICY=passive
# unless the user set one (its /proc/PID/environ), and glibc.malloc.hugetlb=1
# appended to the user's GLIBC_TUNABLES, never replacing a hugetlb choice
# of theirs (seen by its effect, transparent huge pages in the grow's
# memory: glibc cuts the variable's text in /proc/PID/environ at the first
# ':' when it parses it). The huge-page checks need the kernel's THP mode:
# "madvise" checks all three cases, "always" only that there are huge
# pages, "never" none.
source "${BASH_SOURCE%/*}/helpers/common.sh"
"$BIN/mesh-prep" -q -o s.vtu
# run_grow [VAR=VALUE...]: starts a grow with these variables (its own
# OMP_WAIT_POLICY and GLIBC_TUNABLES removed first), waits until its arrays
# are allocated (resident set above 30 MB, at most 30 s), writes its
# environment to env.txt and its huge-page kilobytes to huge.txt, and stops
# it by its process id.
run_grow() {
  env -u OMP_WAIT_POLICY -u GLIBC_TUNABLES "$@" "$BIN/grow" -q -f --threads 1 --to-ga 40 -o t.vtu s.vtu &
  local pid=$! i rss
  for i in $(seq 1 300); do
    sleep 0.1
    rss=$(awk '/^VmRSS:/ { print $2 }' "/proc/$pid/status" 2>/dev/null || echo 0)
    [ "${rss:-0}" -gt 30000 ] && break
  done
  [ "${rss:-0}" -gt 30000 ] || { kill "$pid" 2>/dev/null; fail "grow did not reach 30 MB resident ($rss kB)"; }
  sleep 0.3
  tr '\0' '\n' <"/proc/$pid/environ" >env.txt
  if [ -r "/proc/$pid/smaps_rollup" ]; then
    awk '/^AnonHugePages:/ { print $2 + 0 }' "/proc/$pid/smaps_rollup" >huge.txt
  else
    echo 0 >huge.txt
  fi
  kill "$pid"
  wait "$pid" 2>/dev/null || true
}
mode=$(sed -n 's/.*\[\(.*\)\].*/\1/p' /sys/kernel/mm/transparent_hugepage/enabled 2>/dev/null || echo never)
mode=${mode:-never}
echo "transparent huge pages: $mode"
# A sanitizer build allocates through its own runtime, which glibc's tunable
# does not reach: the environment is still checked, the pages are not.
if [ "$mode" != never ] && [ ! -r /proc/self/smaps_rollup ]; then
  mode=never
  echo "this kernel has no /proc/PID/smaps_rollup: huge pages not checked"
fi
if ldd "$BIN/grow" 2>/dev/null | grep -Eq 'lib(asan|tsan)'; then
  mode=never
  echo "grow is a sanitizer build (its malloc is the sanitizer's): huge pages not checked"
fi

run_grow
grep -qx 'OMP_WAIT_POLICY=passive' env.txt || fail "no passive wait policy: $(grep OMP env.txt)"
grep -qx 'GLIBC_TUNABLES=glibc.malloc.hugetlb=1' env.txt || fail "no huge-page tunable: $(grep GLIBC env.txt)"
[ "$mode" = never ] || [ "$(cat huge.txt)" -gt 0 ] || fail "grow holds no huge pages (THP $mode)"

run_grow OMP_WAIT_POLICY=active GLIBC_TUNABLES=glibc.malloc.tcache_count=0
grep -qx 'OMP_WAIT_POLICY=active' env.txt || fail "the user's wait policy was replaced"
grep -q '^GLIBC_TUNABLES=glibc.malloc.tcache_count=0' env.txt || fail "the user's tunables were dropped"
[ "$mode" = never ] || [ "$(cat huge.txt)" -gt 0 ] ||
  fail "with the user's own tunables grow holds no huge pages: hugetlb was not appended"

run_grow GLIBC_TUNABLES=glibc.malloc.hugetlb=0
if [ "$mode" = madvise ]; then
  [ "$(cat huge.txt)" -eq 0 ] || fail "the user's glibc.malloc.hugetlb=0 was overridden ($(cat huge.txt) kB)"
fi
exit 0
