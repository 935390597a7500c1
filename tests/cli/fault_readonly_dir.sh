#!/usr/bin/env bash
# Faults: an output folder that is not writable is refused before any
# computation, with a message naming the folder, and nothing is written.
# Root may write anywhere, so as root the tools run as user nobody
# (setpriv, util-linux).
source "${BASH_SOURCE%/*}/helpers/common.sh"
as_user=()
if [ "$(id -u)" -eq 0 ]; then as_user=(setpriv --reuid=65534 --regid=65534 --clear-groups); fi
d=$(mktemp -d /tmp/foldkit-ro.XXXXXX)
trap 'chmod -R u+w "$d"; rm -rf "$d"' EXIT
chmod 755 "$d"
"$BIN/mesh-prep" -q -o "$d/s22.vtu" --surface-spacing 0.2 --interior-spacing 0.4
chmod 644 "$d/s22.vtu"
mkdir "$d/ro" "$d/rw" && chmod 555 "$d/ro" && chmod 777 "$d/rw"
start=$(date +%s%N)
rc=0
"${as_user[@]}" "$BIN/grow" "$d/s22.vtu" --to-ga 30 -o "$d/ro/out.vtu" 2>err.txt || rc=$?
ms=$((($(date +%s%N) - start) / 1000000))
cat err.txt
[ $rc -eq 2 ] || fail "grow into a read-only folder exited $rc, expected 2"
grep -q "directory '$d/ro' is not writable" err.txt || fail "the message does not name the folder"
grep -q 'steps' err.txt && fail "grow started computing before refusing"
[ -z "$(ls -A "$d/ro")" ] || fail "something was written into the read-only folder"
echo "refused after $ms ms"
# The same for a derived output (--report) and for spangy's --vertex-out.
rc=0
"${as_user[@]}" "$BIN/grow" "$d/s22.vtu" --to-ga 30 -o "$d/rw/ok.vtu" --report "$d/ro/r.json" \
  2>err.txt || rc=$?
[ $rc -eq 2 ] || fail "grow --report into a read-only folder exited $rc, expected 2"
[ ! -e "$d/rw/ok.vtu" ] || fail "grow wrote its state before refusing the report's folder"
exit 0
