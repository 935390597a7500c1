#!/usr/bin/env bash
# scripts/deps.sh on a prepared machine (every package present, as after make
# test installed them): installs nothing, prints nothing and needs no root,
# so make demo/paper run as any user (docs/design.md section 2.3). Run as
# 'nobody' when this test runs as root.
. "$(dirname "$0")/helpers/common.sh"
root=$(cd "$(dirname "$0")/../.." && pwd)
as=()
if [ "$(id -u)" -eq 0 ]; then
  command -v runuser >/dev/null || skip "skipped: runuser absent (needed to drop root)"
  as=(runuser -u nobody --)
fi
"${as[@]}" id -u | grep -qvx 0 || fail "not running as a user other than root"
for arg in "" test; do
  rc=0
  "${as[@]}" bash "$root/scripts/deps.sh" $arg >out.txt 2>&1 || rc=$?
  [ $rc -eq 0 ] || { cat out.txt; fail "deps.sh $arg as $("${as[@]}" id -un) exited $rc"; }
  [ ! -s out.txt ] || { cat out.txt; fail "deps.sh $arg printed something on a prepared machine"; }
done
echo "deps.sh needs no root when nothing is missing"
