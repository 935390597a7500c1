#!/usr/bin/env bash
# grow: two segments give the bytes of one continuous run; --threads 1 and 2
# give the same bytes; a zero-length segment keeps the state.
source "${BASH_SOURCE%/*}/helpers/common.sh"
"$BIN/mesh-prep" -q -o s22.vtu --surface-spacing 0.2 --interior-spacing 0.4
"$BIN/grow" -q s22.vtu --to-ga 22.5 -o whole.vtu --threads 2
"$BIN/grow" -q s22.vtu --to-ga 22.2 -o a.vtu --threads 1
"$BIN/grow" -q a.vtu --to-ga 22.5 -o chain.vtu --threads 2
same_data whole.vtu chain.vtu || fail "22->22.2->22.5 differs from 22->22.5"
"$BIN/grow" -q s22.vtu --to-ga 22.5 -o whole1.vtu --threads 1
same_data whole.vtu whole1.vtu || fail "--threads 1 and 2 differ"
same_data s22.vtu whole.vtu && fail "the state did not change"
"$BIN/grow" -q whole.vtu --to-ga 22.5 -o same.vtu
"$BIN/grow" -q same.vtu --to-ga 22.5 -o same2.vtu
same_data same.vtu same2.vtu || fail "zero-length segment changed the state"
exit 0
