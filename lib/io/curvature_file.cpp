#include "io/curvature_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace foldkit {
namespace {

std::int32_t int32_at(const std::string& b, std::size_t at, bool swap) {
  unsigned char raw[4];
  std::memcpy(raw, b.data() + at, 4);
  if (swap) std::reverse(raw, raw + 4);
  std::int32_t v;
  std::memcpy(&v, raw, 4);
  return v;
}

float float_at(const std::string& b, std::size_t at, bool swap) {
  unsigned char raw[4];
  std::memcpy(raw, b.data() + at, 4);
  if (swap) std::reverse(raw, raw + 4);
  float v;
  std::memcpy(&v, raw, 4);
  return v;
}

// True when the header read with this byte order describes this file.
bool consistent(const std::string& b, bool swap) {
  const std::int32_t nv = int32_at(b, 3, swap), per = int32_at(b, 11, swap);
  return nv >= 0 && per == 1 && b.size() - 15 >= static_cast<std::size_t>(nv) * 4;
}

}  // namespace

std::vector<double> parse_curvature(const std::string& b, const std::string& source) {
  return with_context(source, [&] {
    if (b.size() < 3 || static_cast<unsigned char>(b[0]) != 0xFF ||
        static_cast<unsigned char>(b[1]) != 0xFF || static_cast<unsigned char>(b[2]) != 0xFF)
      throw Error(
          "not a FreeSurfer curv file (new-format magic FF FF FF missing; old-format files "
          "are not supported)");
    if (b.size() < 15) throw Error("curv file truncated before the end of its header");
    // FreeSurfer writes big-endian; little-endian only when that reading
    // makes sense and the big-endian one does not.
    bool swap = true;
    if (!consistent(b, true)) {
      if (!consistent(b, false)) {
        const std::int32_t nv = int32_at(b, 3, true), per = int32_at(b, 11, true);
        if (per != 1)
          throw Error("curv file has " + std::to_string(per) +
                      " values per vertex; only 1 is supported");
        throw Error("curv file truncated: " + std::to_string(nv) + " values need " +
                    std::to_string(static_cast<long long>(nv) * 4) + " bytes, " +
                    std::to_string(b.size() - 15) + " follow the header");
      }
      swap = false;
    }
    const std::int32_t nv = int32_at(b, 3, swap);
    std::vector<double> v(static_cast<std::size_t>(nv));
    for (std::int32_t i = 0; i < nv; ++i) {
      const float x = float_at(b, 15 + static_cast<std::size_t>(i) * 4, swap);
      if (!std::isfinite(x))
        throw Error("curv file: value " + std::to_string(i) + " is not finite");
      v[static_cast<std::size_t>(i)] = x;
    }
    return v;
  });
}

std::vector<double> read_curvature(const std::string& path) {
  return parse_curvature(read_file(path), path == "-" ? std::string("stdin") : path);
}

std::string curvature_name(const std::string& path) {
  const auto slash = path.find_last_of('/');
  const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  if (base.size() > 3 && (base.rfind("lh.", 0) == 0 || base.rfind("rh.", 0) == 0))
    return base.substr(3);
  return base;
}

}  // namespace foldkit
