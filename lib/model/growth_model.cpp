#include "model/growth_model.hpp"

namespace foldkit {

Eigen::Matrix3d growth_tensor(double g, const Eigen::Vector3d& n) {
  return g * Eigen::Matrix3d::Identity() + (1.0 - g) * n * n.transpose();
}

}  // namespace foldkit
