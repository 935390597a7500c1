#include "render/drawable_surface.hpp"

#include "core/error.hpp"
#include "mesh/boundary.hpp"

namespace foldkit {

Tris drawable_triangles(const Mesh& m, const std::string& source) {
  Tris F;
  if (m.is_tet())
    F = boundary_faces(Tets(m.cells));
  else if (m.is_surface())
    F = Tris(m.cells);
  else
    throw Error(source + ": no triangles or tetrahedra to draw");
  if (F.rows() == 0) throw Error(source + ": the surface has no triangles");
  return F;
}

}  // namespace foldkit
