// libFuzzer target: the legacy VTK .vtk reader (ASCII and BINARY).
// Invariant (tests/fuzz/fuzz_check.hpp): foldkit::Error, or a mesh that
// validates.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz/fuzz_check.hpp"
#include "io/formats.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  foldkit::fuzz::fuzz_mesh_format(foldkit::vtk_format(), bytes);
  return 0;
}
