// Vectorised replacements for the Level-2 BLAS routines dgemv_ and dger_,
// which dominate ARPACK's time (docs/design.md section 5). Defined in
// arpack_blas.cpp, they interpose over the reference libblas for libarpack
// (ELF symbol interposition), single-threaded and deterministic.
#pragma once

namespace foldkit {

// Returns 1. Calling it from the eigen-solver makes the linker keep
// arpack_blas.o, and with it the interposing symbols, in every executable
// that uses ARPACK (a static library member nobody references is dropped).
int arpack_blas_kernels();

}  // namespace foldkit
