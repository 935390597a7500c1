// Placeholder until the real gifti reader/writer lands.
#include "error.hpp"
#include "formats.hpp"

namespace foldkit {
namespace {
bool sniff(std::string_view) { return false; }
Mesh read(const std::string&, const std::string& source) {
  throw Error(source + ": the gifti reader is not implemented yet");
}
void write(const Mesh&, std::ostream&) { throw Error("the gifti writer is not implemented yet"); }
}  // namespace
const MeshFormat& gifti_format() {
  static const MeshFormat f{"gii", {".gii"}, true, true, sniff, read, write};
  return f;
}
}  // namespace foldkit
