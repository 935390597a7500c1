// Which vector instruction set the hot kernels run with (docs/design.md
// section 8.1): chosen once per process at run time, so one binary built for
// the generic x86-64 baseline still reaches its AVX2 and AVX-512 code, and
// one machine can measure all three.
//
//   FOLDKIT_SIMD unset or "auto": the widest path this CPU supports
//   FOLDKIT_SIMD=scalar|avx2|avx512: that path (Error if the CPU lacks it,
//                 or for any other value)
//
// avx2 needs the CPU's avx2 and fma; avx512 needs avx512f, avx512dq,
// avx512vl, avx512bw and avx512cd (the x86-64-v4 level its code is built for).
// On other architectures only scalar exists.
#pragma once

namespace foldkit {

enum class SimdPath { scalar, avx2, avx512 };

// "scalar", "avx2", "avx512".
const char* simd_path_name(SimdPath p);
// Whether this CPU can run path p.
bool simd_path_supported(SimdPath p);
// The widest supported path.
SimdPath simd_path_best();
// The path selected by `value` (the text of FOLDKIT_SIMD; nullptr or "" or
// "auto": simd_path_best()). Throws Error for an unknown value or a path
// this CPU lacks.
SimdPath simd_path_from(const char* value);
// simd_path_from(getenv("FOLDKIT_SIMD")), evaluated once per process.
SimdPath simd_path();

}  // namespace foldkit
