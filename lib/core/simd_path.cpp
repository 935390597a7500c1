#include "core/simd_path.hpp"

#include <cstdlib>
#include <cstring>
#include <string>

#include "core/error.hpp"

namespace foldkit {

const char* simd_path_name(SimdPath p) {
  switch (p) {
    case SimdPath::avx2:
      return "avx2";
    case SimdPath::avx512:
      return "avx512";
    default:
      return "scalar";
  }
}

bool simd_path_supported(SimdPath p) {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  switch (p) {
    case SimdPath::scalar:
      return true;
    case SimdPath::avx2:
      return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    case SimdPath::avx512:
      return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
             __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512bw") &&
             __builtin_cpu_supports("avx512cd") && simd_path_supported(SimdPath::avx2);
  }
  return false;
#else
  return p == SimdPath::scalar;
#endif
}

SimdPath simd_path_best() {
  if (simd_path_supported(SimdPath::avx512)) return SimdPath::avx512;
  if (simd_path_supported(SimdPath::avx2)) return SimdPath::avx2;
  return SimdPath::scalar;
}

SimdPath simd_path_from(const char* value) {
  if (value == nullptr || *value == '\0' || std::strcmp(value, "auto") == 0)
    return simd_path_best();
  for (SimdPath p : {SimdPath::scalar, SimdPath::avx2, SimdPath::avx512})
    if (std::strcmp(value, simd_path_name(p)) == 0) {
      if (!simd_path_supported(p))
        throw Error(std::string("FOLDKIT_SIMD=") + value + ": this CPU does not support it");
      return p;
    }
  throw Error(std::string("FOLDKIT_SIMD=") + value + ": expected auto, scalar, avx2 or avx512");
}

SimdPath simd_path() {
  static const SimdPath p = simd_path_from(std::getenv("FOLDKIT_SIMD"));
  return p;
}

}  // namespace foldkit
