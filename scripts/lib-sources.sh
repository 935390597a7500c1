#!/usr/bin/env bash
# lib-sources.sh FILE...: the lib/<layer>/*.cpp files that a program built
# from FILE... (tool sources, say) needs, one a line, sorted: the closure of
# their project includes ("layer/file.hpp"), where lib/layer/file.hpp is
# implemented by lib/layer/file.cpp (one concept per file, docs/design.md
# section 1) or, for the few headers listed in `family` below, by several
# files. Lets `make demo` compile only the library objects its tools
# link; a definition missing from the closure shows as a link error, never
# as a different program (the objects are only ever linked from the archive).
set -euo pipefail
cd "$(dirname "$0")/.."
declare -A seen family
# Headers that declare what several files implement.
family[io/formats.hpp]=$(echo lib/io/format_*.cpp)
# The force passes, compiled once per instruction set (force_passes.hpp).
family[model/force_passes.hpp]=$(echo lib/model/force_passes*.cpp)
# Every tool links tool_main.cpp (not in the archive): its includes count.
queue=("$@" lib/core/tool_main.cpp)
while [ ${#queue[@]} -gt 0 ]; do
  f=${queue[0]}
  queue=("${queue[@]:1}")
  for h in $(sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*"\([a-z0-9_]*\/[A-Za-z0-9_]*\.hpp\)".*/\1/p' "$f"); do
    [ -n "${seen[$h]:-}" ] && continue
    seen[$h]=1
    [ -f "lib/$h" ] && queue+=("lib/$h")
    for c in lib/${h%.hpp}.cpp ${family[$h]:-}; do
      if [ -f "$c" ] && [ -z "${seen[$c]:-}" ]; then
        seen[$c]=1
        queue+=("$c")
      fi
    done
  done
done
for k in "${!seen[@]}"; do
  case $k in lib/*.cpp) echo "$k" ;; esac
done | sort
