// Placeholder until the real vtu reader/writer lands.
#include "error.hpp"
#include "formats.hpp"

namespace foldkit {
namespace {
bool sniff(std::string_view) { return false; }
Mesh read(const std::string&, const std::string& source) {
  throw Error(source + ": the vtu reader is not implemented yet");
}
void write(const Mesh&, std::ostream&) { throw Error("the vtu writer is not implemented yet"); }
}  // namespace
const MeshFormat& vtu_format() {
  static const MeshFormat f{"vtu", {".vtu"}, true, true, sniff, read, write};
  return f;
}
}  // namespace foldkit
