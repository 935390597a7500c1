// The simulation state: everything `grow` needs to continue a run exactly
// (docs/design.md section 3.1). A plain struct: the physics reads and writes
// it, io/state_io.hpp maps it onto a .vtu file.
#pragma once
#include <Eigen/Core>

#include "mesh/mesh.hpp"
#include "model/growth_schedule.hpp"
#include "model/model_params.hpp"

namespace foldkit {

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

}  // namespace foldkit
