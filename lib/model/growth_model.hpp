// Growth of the cortex at model time t (docs/design.md section 4): cortical
// thickness H(t), the grey-matter indicator gm of a tet, the tangential
// expansion g and the growth tensor G. All model units (dimensionless).
#pragma once
#include <Eigen/Core>
#include <cmath>

#include "model/model_params.hpp"

namespace foldkit {

// H(t) = Hi + beta t, model units.
inline double cortical_thickness(const ModelParams& p, double t) {
  return p.thickness_initial + p.thickening * t;
}

// alpha(t) = alpha t; g = 1 + alpha(t) gm.
inline double growth_amplitude(const ModelParams& p, double t) {
  return p.alpha * t;
}

// gm = gr / (1 + exp(10 (ybar / H - 1))).
//   ybar  mean distance to surface of the tet's 4 nodes (reference), model units
//   H     cortical thickness, model units
//   gr    growth mask of the tet in [0, 1]
// For arguments beyond 40 the logistic is below 4e-18 of its maximum and is
// returned as 0, which also skips exp() for the deep white matter.
inline double grey_matter_indicator(double ybar, double H, double gr) {
  const double z = 10.0 * (ybar / H - 1.0);
  if (z > 40.0) return 0.0;
  return gr / (1.0 + std::exp(z));
}

inline double tangential_growth(double amplitude, double gm) {
  return 1.0 + amplitude * gm;
}

// G = g I + (1 - g) n n^T for a unit normal n: expansion g in the tangent
// plane, none along n. det G = g^2.
Eigen::Matrix3d growth_tensor(double g, const Eigen::Vector3d& n);

}  // namespace foldkit
