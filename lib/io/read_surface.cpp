#include "io/read_surface.hpp"

#include "core/error.hpp"
#include "io/mesh_io.hpp"

namespace foldkit {

Mesh read_surface(const std::string& path, std::string* source) {
  Mesh m = read_mesh(path);
  const std::string src = path == "-" ? "stdin" : path;
  if (m.is_tet())
    throw Error(src + ": is a tetrahedral mesh; run surface-extract to get its surface");
  if (source) *source = src;
  return m;
}

}  // namespace foldkit
