// How a State maps onto a .vtu file (docs/design.md section 3.1).
//
// File layout (names are the contract between mesh-prep, grow and
// surface-extract):
//   points                      current positions x, model units   #V x 3
//   point  reference_position   reference positions X               #V x 3
//   point  velocity             model units per unit t              #V x 3
//   point  distance_to_surface  y in the reference configuration    #V
//   point  contact_anchor       surface positions at the last contact-list
//                               rebuild (grow's bookkeeping; optional)  #V x 3
//   point  velocity_mask        optional per-component velocity factor in
//                               [0, 1] (0 = fixed, e.g. boundary conditions);
//                               grow multiplies v by it after every update #V x 3
//   cell   tet_normal           unit normal n of each tet           #T x 3
//   cell   growth_mask          gr in [0, 1]                        #T
//   field  t GA step            the clock (step is the global step index)
//   field  mesh_spacing         a, model units
//   field  cog_x cog_y cog_z maxd   normalisation: model = (input - cog) / maxd
//   field  long_axis_x/_y/_z    unit longitudinal (anterior-posterior) axis
//   field  hemispheres          1 (half brain) or 2 (whole brain)
//   field  midplane_axis midplane_offset  whole brains: the plane
//                               x[axis] = offset separating the hemispheres
//   field  param_*              model parameters, see ModelParams; present once
//                               grow has run (params_set = 1)
#pragma once
#include <string>

#include "mesh/mesh.hpp"
#include "model/state.hpp"

namespace foldkit {

// Conversion to and from the file container. state_from_mesh validates every
// array's presence and shape and throws Error naming the array.
Mesh state_to_mesh(const State& s);
State state_from_mesh(const Mesh& m);

// The container of a state file (or a checkpoint) as stored: validated
// (indices, finite values) but not re-oriented. A state's points are the
// current positions, and a tet the deformation inverted must keep the node
// order of its reference; read_mesh's orientation repair would swap two of
// its nodes (docs/design.md section 3.2). Errors name the file.
Mesh read_state_mesh(const std::string& path);

// Read/write a state file; errors carry "reading <path>" context.
State read_state(const std::string& path);
void write_state(const State& s, const std::string& path);

}  // namespace foldkit
