#!/usr/bin/env bash
# A complete build is a fixed point: once `make tests-build` has run (make
# test runs it first), a second make of any build target compiles and links
# nothing, and the objects of tools and tests are still there (make once
# treated them as intermediate files of chained pattern rules, deleted them
# after linking, and `make test` after `make demo` recompiled all of them).
set -euo pipefail
. "$(dirname "$0")/helpers/common.sh"
root=$(cd "$(dirname "$0")/../.." && pwd)
bin=$(cd "$FOLDKIT_BIN" && pwd)
build=${bin%/bin}
case $build in "$root"/*) build=${build#"$root"/} ;; esac

for target in tests-build tools all; do
  out=$(make --no-print-directory -C "$root" BUILD="$build" "$target" 2>&1) ||
    fail "make $target failed: $out"
  if grep -E '^CXX |(^| )(g\+\+|c\+\+|clang\+\+) |\bar rcs\b' <<<"$out"; then
    fail "second 'make $target' rebuilt something (above)"
  fi
  make --no-print-directory -C "$root" BUILD="$build" -q "$target" ||
    fail "make -q $target: not up to date right after a complete build"
done

for src in "$root"/tools/*.cpp "$root"/tests/unit/*.cpp; do
  rel=${src#"$root"/}
  [ -f "$root/$build/${rel%.cpp}.o" ] || fail "object of $rel was deleted after linking"
done
echo "no-op build ok"
