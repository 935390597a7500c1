// Pairs of triangles of a surface that intersect each other (CGAL
// Polygon_mesh_processing::self_intersections, exact predicates): the
// interpenetration measure of a grown brain's outer surface. Triangles that
// share an edge or a vertex count only if they meet elsewhere too.
// Kept in its own file because the CGAL translation unit compiles slowly.
#pragma once
#include <array>
#include <vector>

#include "mesh/mesh.hpp"

namespace foldkit {

// V #V by 3 vertex positions (any unit), F #F by 3 triangles (0-based) of an
// oriented 2-manifold (open or closed; a grown state's outer surface always
// is, however much it interpenetrates geometrically). Returns the
// intersecting pairs {f, g}, f < g, rows of F, sorted. Throws Error for an
// index out of range, a triangle repeating a vertex, a non-finite
// coordinate, or a triangle CGAL cannot add to a manifold mesh (naming it).
std::vector<std::array<int, 2>> self_intersections(const Points& V, const Tris& F);

}  // namespace foldkit
