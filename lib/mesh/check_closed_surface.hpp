// Validity of a triangle surface as the boundary of a solid to mesh.
//
// mesh-prep needs it before tetrahedralising a surface (CGAL Mesh_3 through
// meshing/tetrahedralise.hpp): the surface must bound a solid, i.e. be
// closed (no boundary edge, else there is no inside), an edge- and
// vertex-manifold (each edge in two triangles, each vertex one fan, else
// the inside is ambiguous), consistently oriented (else inside and outside
// swap across an edge), in one piece (one brain, one solid) and free of
// self-intersections. Duplicate or unused vertices are harmless there and
// allowed. Edges, orientation, components and fans come from
// mesh/edge_topology.hpp; docs/design.md section 5.3.
#pragma once
#include <string>

#include "mesh/mesh.hpp"

namespace foldkit {

// Throws Error naming the first problem found: no triangles, a triangle
// with a repeated vertex, an open surface (edges in one triangle: "open
// surface: N boundary edges"), a non-manifold edge (in more than two
// triangles) or vertex (its triangles do not form one fan), inconsistent
// orientation, several connected components, or self-intersection (CGAL
// Polygon_mesh_processing::does_self_intersect).
//   V #V by 3 vertex positions, F #F by 3 triangles (0-based). Unused
//   vertices are allowed.
void check_closed_surface(const Points& V, const Tris& F);

// Euler characteristic V - E + F of the vertices used by F (2 for a closed
// surface of genus 0).
long euler_characteristic(const Tris& F);

}  // namespace foldkit
