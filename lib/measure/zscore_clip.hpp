// Outlier clipping of a per-vertex field by z-score, as slam's spangy
// examples do to mean curvature before the spectral analysis.
#pragma once
#include <Eigen/Core>

namespace foldkit {

// In place on x (#V values): with mean m and population standard deviation
// s, values with (x - m)/s > z become the largest inlier (|z-score| <= z)
// and values below -z the smallest inlier. Returns the number of values
// changed. s = 0 changes nothing.
int zscore_clip(Eigen::VectorXd& x, double z = 3.0);

}  // namespace foldkit
