// libFuzzer target: the GIFTI reader on ASCII-encoded arrays (seeds: our
// writer's files re-encoded as text numbers; tests/fuzz/gifti.dict gives
// the XML and attribute vocabulary).
// Invariant (tests/fuzz/fuzz_check.hpp): foldkit::Error, or a triangle mesh
// that validates.
#include "fuzz/fuzz_gifti_payload.hpp"

FOLDKIT_FUZZ_GIFTI_TARGET()
