// The simulation state: everything `grow` needs to continue a run exactly,
// and how it maps onto a .vtu file (DESIGN section 3).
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

#include "growth_schedule.hpp"
#include "mesh.hpp"

namespace foldkit {

// Model parameters (DESIGN section 4), model units unless stated.
struct ModelParams {
  double thickness_initial = 2.48 / kMmPerModelUnit;  // Hi
  double thickening = 0.3 / kMmPerModelUnit;          // beta: H(t) = Hi + beta t
  double alpha = 1.8284271247461903;                  // sqrt(8) - 1: g = 1 + alpha t gm
  double mu_grey = 1.0, mu_white = 1.167, bulk = 5.0;
  double density = 0.01, damping = 0.5;
  double dt_scale = 1.0;  // dt = 0.05 dt_scale sqrt(density a^2 / bulk)
  bool contact = true;
  double contact_stiffness = 10.0;  // kc / K
  BllModel bll_model = BllModel::Wang;
};

struct State {
  Points x, X, v;               // #V x 3
  Eigen::VectorXd y;            // #V distance to surface (reference)
  Points contact_anchor;        // #V x 3, or 0 rows when no list was built yet
  Points velocity_mask;         // #V x 3 in [0, 1], or 0 rows: no constraint
  Tets tets;                    // #T x 4, every tet of positive reference volume
  Points tet_normal;            // #T x 3
  Eigen::VectorXd growth_mask;  // #T

  double t = 0.0, ga = kGaMin;
  long long step = 0;
  double mesh_spacing = 0.0;
  Eigen::Vector3d cog = Eigen::Vector3d::Zero();
  double maxd = 1.0;
  Eigen::Vector3d long_axis = Eigen::Vector3d::UnitX();
  int hemispheres = 1;
  int midplane_axis = 0;
  double midplane_offset = 0.0;

  bool params_set = false;
  ModelParams params;
};

// Conversion to and from the file container. state_from_mesh validates every
// array's presence and shape and throws Error naming the array.
Mesh state_to_mesh(const State& s);
State state_from_mesh(const Mesh& m);

// Read/write a state file; errors carry "reading <path>" context.
State read_state(const std::string& path);
void write_state(const State& s, const std::string& path);

}  // namespace foldkit
