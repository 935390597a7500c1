// The force passes built for avx2 (force_passes.hpp; the Makefile sets this
// file's instruction set).
#define FOLDKIT_FP_ENTRY force_passes_avx2
#define FOLDKIT_FP_SUB 4
#include "model/force_passes_body.hpp"
