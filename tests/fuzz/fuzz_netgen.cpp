// libFuzzer target: the Netgen/Tallinen .mesh reader.
// Invariant (tests/fuzz/fuzz_check.hpp): foldkit::Error, or a mesh that
// validates, holds tetrahedra only, and has as many points as the first
// number of the file announces.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "fuzz/fuzz_check.hpp"
#include "io/formats.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  foldkit::Mesh m;
  if (!foldkit::fuzz::fuzz_mesh_format(foldkit::netgen_format(), bytes, &m)) return 0;
  foldkit::fuzz::require(m.num_cells() == 0 || m.is_tet(), "a .mesh file gave triangles");
  std::istringstream in(bytes);
  long long nn = -1;
  in >> nn;
  foldkit::fuzz::require(in && nn == m.num_points(), "point count differs from the announced one");
  return 0;
}
