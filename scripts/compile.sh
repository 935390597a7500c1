#!/usr/bin/env bash
# compile.sh OUT SRC COMMAND...: runs COMMAND (a compiler call that writes OUT
# and OUT's .d file) under a lock on OUT, and skips it when another make
# process finished OUT meanwhile (OUT newer than every dependency in its .d).
# Several makes share one build tree during development; without this they
# compile the same slow CGAL object side by side.
set -euo pipefail
out=$1 src=$2
shift 2
exec 9>"$out.lock"
flock 9
dep="${out%.o}.d"
if [ -f "$out" ] && [ -f "$dep" ] && [ "$out" -nt "$src" ]; then
  stale=0
  for f in $(sed -e 's/^[^:]*://' -e 's/\\$//' "$dep" | tr ' ' '\n' | grep -v ':$' | sort -u); do
    [ -e "$f" ] || { stale=1; break; }
    [ "$f" -nt "$out" ] && { stale=1; break; }
  done
  [ $stale -eq 0 ] && exit 0
fi
"$@"
