// Placeholder until the real stl reader/writer lands.
#include "error.hpp"
#include "formats.hpp"

namespace foldkit {
namespace {
bool sniff(std::string_view) { return false; }
Mesh read(const std::string&, const std::string& source) {
  throw Error(source + ": the stl reader is not implemented yet");
}
void write(const Mesh&, std::ostream&) { throw Error("the stl writer is not implemented yet"); }
}  // namespace
const MeshFormat& stl_format() {
  static const MeshFormat f{"stl", {".stl"}, true, true, sniff, read, write};
  return f;
}
}  // namespace foldkit
