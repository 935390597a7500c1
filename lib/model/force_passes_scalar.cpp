// The force passes built for scalar (force_passes.hpp; the Makefile sets this
// file's instruction set).
#define FOLDKIT_FP_ENTRY force_passes_scalar
#define FOLDKIT_FP_SUB 1
#include "model/force_passes_body.hpp"
