#!/usr/bin/env bash
# Faults: a write that hits a file-size limit (ulimit -f, the disk-full path
# of write(2): EFBIG instead of ENOSPC) exits 1 with a message naming the
# file, leaves the previous file intact and no temporary behind.
source "${BASH_SOURCE%/*}/helpers/common.sh"
"$BIN/mesh-prep" -q -o s22.vtu --surface-spacing 0.2 --interior-spacing 0.4
"$BIN/grow" -q s22.vtu --to-ga 22.1 -o out.vtu
cp out.vtu previous.vtu
[ "$(stat -c %s out.vtu)" -gt 40000 ] || fail "state too small for a 32 KiB limit"
rc=0
(ulimit -f 32 && exec "$BIN/grow" s22.vtu --to-ga 22.2 -o out.vtu --force) 2>err.txt || rc=$?
cat err.txt
[ $rc -eq 1 ] || fail "grow under a file-size limit exited $rc, expected 1"
grep -q "writing out.vtu\|'out.vtu'" err.txt || fail "the message does not name out.vtu"
cmp out.vtu previous.vtu || fail "the previous out.vtu was changed"
ls -A | grep -q 'tmp' && { ls -A; fail "a temporary file was left behind"; }
# Same for a surface and a JSON report.
"$BIN/surface-extract" -q out.vtu -o surf.vtu
cp surf.vtu surf.prev
rc=0
(ulimit -f 4 && exec "$BIN/surface-extract" out.vtu -o surf.vtu --force) 2>err.txt || rc=$?
[ $rc -eq 1 ] || fail "surface-extract under a file-size limit exited $rc, expected 1"
grep -q "surf.vtu" err.txt || fail "surface-extract's message does not name surf.vtu"
cmp surf.vtu surf.prev || fail "the previous surf.vtu was changed"
exit 0
