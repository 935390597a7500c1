#!/usr/bin/env bash
# The CLI framework's checks on declared outputs and numeric options
# (lib/core/tool_main.cpp, docs/design.md section 2), through real tools.
. "$(dirname "$0")/helpers/common.sh"

$BIN/shape-gen icosphere --subdivisions 1 -q -o s.vtu
# /dev/null is accepted without --force and stays a character device.
$BIN/gi s.vtu -o /dev/null || fail "gi -o /dev/null refused"
$BIN/mesh-convert s.vtu --mesh-format vtu -q -o /dev/null || fail "mesh-convert -o /dev/null failed"
[ -c /dev/null ] || fail "/dev/null is no longer a character device"
# An existing regular file needs --force; nothing is written without it.
echo keep > out.json
expect_error 2 "output 'out.json' exists; use --force" -- $BIN/gi s.vtu -o out.json
[ "$(cat out.json)" = keep ] || fail "out.json was modified"
# Missing folder, a folder as output, two outputs naming one file.
expect_error 2 "directory 'nodir' does not exist" -- $BIN/gi s.vtu -o nodir/x.json
mkdir adir
expect_error 2 "output 'adir' is a directory" -- $BIN/gi s.vtu -o adir
expect_error 2 "name the same file" -- $BIN/spangy s.vtu -o a.json --vertex-out ./a.json
[ -e a.json ] && fail "a.json written although the command was refused"
expect_error 2 "both write to stdout" -- $BIN/volume-fit s.vtu -o - --csv-out -
# NaN and infinity are refused at parse time, naming the option, in the one
# usage-error format (docs/design.md section 2.2).
expect_error 2 "^grow: error: --to-ga: must be a finite number, got nan" -- $BIN/grow s.vtu --to-ga nan -o g.vtu
expect_error 2 "^shape-gen: error: --radius: .*(finite|range)" -- $BIN/shape-gen icosphere --radius inf -o r.vtu
expect_error 2 "^spangy: error: --max-memory-gib: must be a finite number, got -inf" -- \
  $BIN/spangy s.vtu --max-memory-gib -inf -o m.json
expect_error 2 "^grow: error: --alpha: must be a finite number, got NaN" -- $BIN/grow s.vtu --to-ga 23 --alpha NaN -o g.vtu
# --help cites the papers a tool implements.
# To a file first: grep -q exits at the match, and a help longer than one
# pipe write would then die of SIGPIPE (pipefail).
$BIN/spangy --help > help.txt
grep -q "^References:" help.txt || fail "spangy --help lacks References"
grep -q "Germanaud" help.txt || fail "spangy --help does not cite Germanaud 2012"
$BIN/grow --help > help.txt
grep -q "Tallinen" help.txt || fail "grow --help does not cite Tallinen 2016"
echo "cli outputs ok"
