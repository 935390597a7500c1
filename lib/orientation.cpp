// Placeholder until the real orientation repair lands.
#include "orientation.hpp"
namespace foldkit {
std::size_t repair_orientation(Mesh&) { return 0; }
}  // namespace foldkit
