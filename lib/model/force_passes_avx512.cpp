// The force passes built for avx512 (force_passes.hpp; the Makefile sets this
// file's instruction set).
#define FOLDKIT_FP_ENTRY force_passes_avx512
#define FOLDKIT_FP_SUB 8
#include "model/force_passes_body.hpp"
