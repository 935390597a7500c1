// libFuzzer target: the FreeSurfer binary surface reader (lh.white, ...).
// Invariant (tests/fuzz/fuzz_check.hpp): foldkit::Error, or a mesh that
// validates, with the vertex and face counts the file announces after its
// comment line (parsed here independently of the reader).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include "fuzz/fuzz_check.hpp"
#include "io/formats.hpp"

namespace {
std::int32_t int32_at(const std::string& b, std::size_t at, bool big_endian) {
  unsigned char raw[4];
  std::memcpy(raw, b.data() + at, 4);
  if (big_endian) std::reverse(raw, raw + 4);
  std::int32_t v;
  std::memcpy(&v, raw, 4);
  return v;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  foldkit::Mesh m;
  if (!foldkit::fuzz::fuzz_mesh_format(foldkit::freesurfer_format(), bytes, &m)) return 0;
  foldkit::fuzz::require(bytes.size() >= 3, "accepted a file shorter than its magic");
  const bool big = static_cast<unsigned char>(bytes[0]) == 0xFF;
  std::size_t at = bytes.find('\n', 3);
  foldkit::fuzz::require(at != std::string::npos, "accepted a file without a comment line");
  ++at;
  if (at < bytes.size() && bytes[at] == '\n') ++at;
  foldkit::fuzz::require(bytes.size() >= at + 8, "accepted a file without counts");
  foldkit::fuzz::require(m.num_points() == int32_at(bytes, at, big), "vertex count differs");
  foldkit::fuzz::require(m.num_cells() == int32_at(bytes, at + 4, big), "face count differs");
  return 0;
}
