// Boundary of a tetrahedral mesh.
#pragma once
#include <vector>

#include "mesh/mesh.hpp"

namespace foldkit {

// Faces that belong to exactly one tet, oriented outward (counter-clockwise
// seen from outside) provided every tet has positive volume. Sorted by
// (owning tet, local face) so the result is deterministic.
//   tets  #T x 4 vertex indices
//   returns #F x 3 vertex indices into the same points
Tris boundary_faces(const Tets& tets);

// Sorted list of the distinct vertices used by `faces`.
std::vector<int> face_vertices(const Tris& faces);

// Signed volume of tet (a, b, c, d): positive when d is on the side of the
// triangle (a, b, c) its normal (b - a) x (c - a) points away from.
double tet_volume(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                  const Eigen::Vector3d& d);

}  // namespace foldkit
