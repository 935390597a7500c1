// Combinatorial and size summary of a triangle surface, for surface-check:
// is it closed, manifold, in one piece, and how small is its smallest
// triangle. Self-intersection is in self_intersections.hpp (CGAL).
//
// Unlike the checkers (check_closed_surface for mesh-prep, surface_check for
// spangy) this reports rather than refuses: surface-check is the tool that
// tells a user what is wrong with a surface, so every count is computed on
// any triangle list with valid indices (open, non-manifold, misoriented,
// in pieces, with repeated vertices). The edge counts and components come
// from mesh/edge_topology.hpp; docs/design.md section 5.3.
#pragma once
#include <Eigen/Core>

#include "mesh/mesh.hpp"

namespace foldkit {

struct SurfaceStats {
  Eigen::Index vertices = 0;  // vertices used by a triangle
  Eigen::Index triangles = 0;
  long long edges = 0;                  // distinct undirected edges
  long long boundary_edges = 0;         // in exactly one triangle
  long long nonmanifold_edges = 0;      // in more than two triangles
  long long misoriented_edges = 0;      // two triangles traversing it the same way
  Eigen::Index components = 0;          // edge-connected components of triangles
  double min_area = 0, total_area = 0;  // triangle areas, input units^2
  Eigen::Index min_area_triangle = -1;  // row of F with the smallest area
};

// V #V by 3 vertex positions, F #F by 3 triangles (0-based). Deterministic
// (sums in triangle order). Throws Error for an index out of range or no
// triangles.
SurfaceStats surface_stats(const Points& V, const Tris& F);

}  // namespace foldkit
