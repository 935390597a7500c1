// Element quality of a tetrahedral mesh.
#pragma once
#include <cstddef>

#include "mesh/mesh.hpp"

namespace foldkit {

struct MeshQuality {
  double min_dihedral_deg = 0;     // smallest of the 6 #T dihedral angles
  double median_dihedral_deg = 0;  // median of all 6 #T dihedral angles
  double max_dihedral_deg = 0;
  // Radius-edge ratio: circumradius / shortest edge (0.612 for a regular tet;
  // slivers can have small ratios, hence the dihedral angles too).
  double median_radius_edge = 0;
  double max_radius_edge = 0;
  std::size_t tets_below_10deg = 0;  // tets with a dihedral angle < 10 degrees
  double min_volume = 0;             // smallest signed tet volume (input units^3)
};

// V #V by 3 vertex positions, T #T by 4 vertex indices. Throws Error when T
// is empty. Deterministic for any thread count.
MeshQuality mesh_quality(const Points& V, const Tets& T);

}  // namespace foldkit
