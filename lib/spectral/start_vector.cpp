#include "spectral/start_vector.hpp"

namespace foldkit {

void start_vector(double* r, long n, std::uint64_t seed) {
  constexpr std::uint64_t kGolden = 0x9E3779B97F4A7C15ull;
  std::uint64_t s = kGolden ^ (seed * 0xD1B54A32D192ED03ull);
  for (long i = 0; i < n; ++i) {
    std::uint64_t z = (s += kGolden);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    r[i] = static_cast<double>(z >> 11) * (2.0 / 9007199254740992.0) - 1.0;
  }
}

}  // namespace foldkit
