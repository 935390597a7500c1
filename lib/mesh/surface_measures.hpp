// Measures of a triangle surface: area, enclosed volume, extent along an axis.
//
// All three take the surface as
//   points  #V x 3 vertex positions (any length unit L)
//   tris    #F x 3 0-based vertex indices, outward oriented (counter-clockwise
//           seen from outside) for enclosed_volume
// and sum in face order, so the result does not depend on threads.
#pragma once
#include <Eigen/Core>

#include "mesh/mesh.hpp"

namespace foldkit {

// Sum of the triangle areas, L^2.
double total_area(const Points& points, const Tris& tris);

// Volume enclosed by a closed, outward-oriented surface by the divergence
// theorem (sum of signed tets against the vertex centroid, which keeps round-off
// independent of where the surface sits), L^3. Positive when outward.
// The caller checks closedness (see boundary_edge_count); an open surface gives
// a number that depends on the reference point and means nothing.
double enclosed_volume(const Points& points, const Tris& tris);

// Number of edges used by exactly one triangle (0 for a closed surface) and
// number of edges used by more than two (0 for a manifold), from
// mesh/edge_topology.hpp. Needed where a number is only meaningful on a
// closed surface: volume-fit refuses a surface with either count non-zero
// (its enclosed volume is undefined), gi warns about boundary edges (the
// GI itself is defined on an open surface). docs/design.md section 5.3.
struct EdgeCounts {
  long long boundary = 0, nonmanifold = 0;
};
EdgeCounts boundary_edge_count(const Tris& tris);

// max_i p_i . axis - min_i p_i . axis over the vertices used by `tris` (all
// vertices when `tris` has no rows), L. `axis` need not be unit length; it is
// normalised (throws Error if zero).
double extent_along(const Points& points, const Tris& tris, const Eigen::Vector3d& axis);

}  // namespace foldkit
