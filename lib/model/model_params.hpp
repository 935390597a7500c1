// The growth model's parameters (docs/design.md section 4), model units
// unless stated; set by grow's first segment and stored in the state.
#pragma once

#include "model/growth_schedule.hpp"

namespace foldkit {

// Model parameters (docs/design.md section 4), model units unless stated.
struct ModelParams {
  double thickness_initial = 2.48 / kMmPerModelUnit;  // Hi
  double thickening = 0.3 / kMmPerModelUnit;          // beta: H(t) = Hi + beta t
  double alpha = 1.8284271247461903;                  // sqrt(8) - 1: g = 1 + alpha t gm
  double mu_grey = 1.0, mu_white = 1.167, bulk = 5.0;
  double density = 0.01, damping = 0.5;
  double dt_scale = 1.0;  // dt = 0.05 dt_scale sqrt(density a^2 / bulk)
  bool contact = true;
  double contact_stiffness = 10.0;  // kc / K
  // hc, model units; 0: 0.2 a (Tallinen's, a length of the mesh). A fixed
  // value makes the sulcal gap a length of the model (docs/design.md 4.7).
  double contact_distance = 0.0;
  BllModel bll_model = BllModel::Wang;
};

}  // namespace foldkit
