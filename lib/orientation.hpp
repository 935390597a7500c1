// Orientation repair applied on read (DESIGN section 3).
#pragma once
#include "mesh.hpp"

namespace foldkit {

// Tet meshes: swaps two vertices of every negative tet. Surfaces: makes each
// connected component consistently oriented and outward (positive enclosed
// volume for closed components). Returns the number of cells flipped.
// Throws Error if a surface cannot be oriented consistently (non-orientable
// or an edge shared by more than two triangles).
std::size_t repair_orientation(Mesh& m);

}  // namespace foldkit
