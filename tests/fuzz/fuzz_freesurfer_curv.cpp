// libFuzzer target: the FreeSurfer curv reader (lh.curv, lh.sulc, ...).
// Invariant: foldkit::Error, or one finite value per vertex the header
// announces (in one of the two byte orders).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include "fuzz/fuzz_check.hpp"
#include "io/curvature_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  std::vector<double> v;
  if (!foldkit::fuzz::returns([&] { v = foldkit::parse_curvature(bytes, "fuzz"); })) return 0;
  foldkit::fuzz::require(bytes.size() >= 15, "accepted a file shorter than the header");
  unsigned char raw[4];
  std::memcpy(raw, bytes.data() + 3, 4);
  std::int32_t le, be;
  std::memcpy(&le, raw, 4);
  std::reverse(raw, raw + 4);
  std::memcpy(&be, raw, 4);
  const auto n = static_cast<long long>(v.size());
  foldkit::fuzz::require(n == be || n == le, "value count differs from the header's");
  foldkit::fuzz::require(bytes.size() >= 15 + 4 * v.size(), "more values than bytes");
  for (double x : v) foldkit::fuzz::require(std::isfinite(x), "non-finite value");
  return 0;
}
