// The triangles render draws for a mesh: a surface's own, or the boundary of
// a tet mesh.
#pragma once
#include <string>

#include "mesh/mesh.hpp"

namespace foldkit {

// #F by 3 triangles indexing mesh.points. Throws Error "<source>: no
// triangles or tetrahedra to draw" for other cells and "<source>: the
// surface has no triangles" when there are none.
Tris drawable_triangles(const Mesh& mesh, const std::string& source);

}  // namespace foldkit
