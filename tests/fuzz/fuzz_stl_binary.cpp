// libFuzzer target: the STL reader on binary files. The harness writes the
// triangle count the size implies into the header (when the input does not
// start like ASCII STL), so mutations exercise the record decoding rather
// than only the size check.
// Invariant (tests/fuzz/fuzz_check.hpp): foldkit::Error, or a mesh that
// validates, with exactly the announced number of triangles and at most
// three vertices per triangle.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include "fuzz/fuzz_check.hpp"
#include "io/formats.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string bytes(reinterpret_cast<const char*>(data), size);
  std::uint32_t n = 0;
  const bool binary = bytes.size() >= 84 &&
                      bytes.find_first_not_of(" \t\r\n") != std::string::npos &&
                      bytes.compare(bytes.find_first_not_of(" \t\r\n"), 5, "solid") != 0;
  if (binary) {
    n = static_cast<std::uint32_t>((bytes.size() - 84) / 50);
    bytes.resize(84 + 50 * static_cast<std::size_t>(n));
    std::memcpy(bytes.data() + 80, &n, 4);
  }
  foldkit::Mesh m;
  if (!foldkit::fuzz::fuzz_mesh_format(foldkit::stl_format(), bytes, &m) || !binary) return 0;
  foldkit::fuzz::require(m.num_cells() == n, "triangle count differs from the header's");
  foldkit::fuzz::require(m.num_points() <= 3 * static_cast<Eigen::Index>(n),
                         "more vertices than three per triangle");
  return 0;
}
