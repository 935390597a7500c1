#!/usr/bin/env bash
# pipeline-lock.sh DIR OWNER_PID [NAME]: an exclusive lock on the work folder
# DIR (DIR/.lock-NAME, NAME "all" by default; flock(1)) held until process
# OWNER_PID (the make running the
# pipeline) exits, so that two pipelines never write one work folder at
# once (docs/design.md section 6). Prints "locked", or "busy" and the
# holder's pid when another pipeline holds it. Called by pipelines/lock.mk.
set -u
dir=$1 owner=$2 name=${3:-all}
lock="$dir/.lock-$name"
mkdir -p "$dir" || { echo "cannot create $dir"; exit 0; }
exec 9>>"$lock" || { echo "cannot open $lock"; exit 0; }
if ! flock -n 9; then
  holder=$(cat "$lock.owner" 2>/dev/null || echo '?')
  # The holder's watcher notices its make has ended within 0.2 s; a make
  # started right after the last one (make; make) waits for that release
  # instead of being refused.
  # (An unknown holder is a watcher between removing the owner file and
  # exiting, or a locker that has not written it yet: wait for it too.)
  if { [ "$holder" != '?' ] && kill -0 "$holder" 2>/dev/null; } || ! flock -w 3 9; then
    echo "busy: held by make pid $holder"
    exit 0
  fi
fi
echo "$owner" >"$lock.owner"
# The holder inherits the locked descriptor; flock locks belong to the open
# file, so the lock lives as long as the holder. Its output goes nowhere,
# or make's $(shell) would wait for it.
(
  while kill -0 "$owner" 2>/dev/null; do sleep 0.2; done
  rm -f "$lock.owner"
) 9>&9 </dev/null >/dev/null 2>&1 &
echo locked
