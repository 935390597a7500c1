// Placeholder until the real netgen reader/writer lands.
#include "error.hpp"
#include "formats.hpp"

namespace foldkit {
namespace {
bool sniff(std::string_view) { return false; }
Mesh read(const std::string&, const std::string& source) {
  throw Error(source + ": the netgen reader is not implemented yet");
}
void write(const Mesh&, std::ostream&) { throw Error("the netgen writer is not implemented yet"); }
}  // namespace
const MeshFormat& netgen_format() {
  static const MeshFormat f{"mesh", {".mesh"}, true, true, sniff, read, write};
  return f;
}
}  // namespace foldkit
