// Orientation repair applied on read (docs/design.md section 3).
#pragma once
#include "mesh/mesh.hpp"

namespace foldkit {

// Tet meshes: swaps two vertices of every negative tet. Surfaces: makes each
// connected component consistently oriented and outward (positive enclosed
// volume for closed components). Returns the number of cells flipped.
// Never throws for surfaces: read_mesh() calls this on every read, and gi,
// spangy etc. report defects with their own messages. Edges shared by more
// than two triangles are not crossed; a non-orientable or open component
// keeps the orientation of the majority of its input faces (details in
// orientation.cpp). Zero-volume tets are left as they are.
std::size_t repair_orientation(Mesh& m);

}  // namespace foldkit
