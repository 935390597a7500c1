# Sourced by tests/cli/*.sh. Each test runs in a fresh temporary folder.
set -euo pipefail
BIN=${FOLDKIT_BIN:?FOLDKIT_BIN not set (run through tests/run.sh)}
SHARED=${FOLDKIT_SHARED:-}
PY=/usr/bin/python3

fail() { echo "FAIL: $*" >&2; exit 1; }
skip() { echo "$*"; exit 77; }
need_shared() { [ -f "$SHARED/data/$1" ] || skip "skipped: $SHARED/data/$1 absent"; }

# expect_error STATUS PATTERN -- command...: the command must exit with STATUS
# and print PATTERN (extended regex) on stderr.
expect_error() {
  local want=$1 pattern=$2; shift 3
  local rc=0
  "$@" >out.txt 2>err.txt || rc=$?
  [ "$rc" -eq "$want" ] || { cat err.txt >&2; fail "'$*' exited $rc, expected $want"; }
  grep -Eq -- "$pattern" err.txt || { cat err.txt >&2; fail "'$*' stderr lacks /$pattern/"; }
}
