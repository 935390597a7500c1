// Deterministic pseudo-random start vectors for the Lanczos runs
// (spectral/eigen_solve, spectral/lanczos): the same vector in every
// process and for any worker count, so the eigenpairs are the same bytes.
#pragma once
#include <cstdint>

namespace foldkit {

// r: n doubles in [-1, 1), a splitmix64 stream whose state starts at the
// golden-ratio increment mixed with `seed` (seed 0: the stream eigen_solve
// has always started its runs from). Different seeds give unrelated
// vectors (fresh vectors after a breakdown, deflated searches).
void start_vector(double* r, long n, std::uint64_t seed);

}  // namespace foldkit
