// Placeholder until the real off reader/writer lands.
#include "error.hpp"
#include "formats.hpp"

namespace foldkit {
namespace {
bool sniff(std::string_view) { return false; }
Mesh read(const std::string&, const std::string& source) {
  throw Error(source + ": the off reader is not implemented yet");
}
void write(const Mesh&, std::ostream&) { throw Error("the off writer is not implemented yet"); }
}  // namespace
const MeshFormat& off_format() {
  static const MeshFormat f{"off", {".off"}, true, true, sniff, read, write};
  return f;
}
}  // namespace foldkit
