// Placeholder until the real vtk reader/writer lands.
#include "error.hpp"
#include "formats.hpp"

namespace foldkit {
namespace {
bool sniff(std::string_view) { return false; }
Mesh read(const std::string&, const std::string& source) {
  throw Error(source + ": the vtk reader is not implemented yet");
}
void write(const Mesh&, std::ostream&) { throw Error("the vtk writer is not implemented yet"); }
}  // namespace
const MeshFormat& vtk_format() {
  static const MeshFormat f{"vtk", {".vtk"}, true, true, sniff, read, write};
  return f;
}
}  // namespace foldkit
