// GCC 12 reports false -Wmaybe-uninitialized inside Eigen's AVX-512 kernels;
// the pragma must precede every Eigen include to take effect.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include "measure/zscore_clip.hpp"

#include <cmath>
#include <limits>

namespace foldkit {

int zscore_clip(Eigen::VectorXd& x, double z) {
  const Eigen::Index n = x.size();
  if (n == 0) return 0;
  const double mean = x.mean();
  const double sd = std::sqrt((x.array() - mean).square().sum() / double(n));
  if (!(sd > 0)) return 0;
  double hi = -std::numeric_limits<double>::infinity(), lo = -hi;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double s = (x[i] - mean) / sd;
    if (s <= z && s >= -z) {
      hi = std::max(hi, x[i]);
      lo = std::min(lo, x[i]);
    }
  }
  int changed = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double s = (x[i] - mean) / sd;
    if (s > z) {
      x[i] = hi;
      ++changed;
    } else if (s < -z) {
      x[i] = lo;
      ++changed;
    }
  }
  return changed;
}

}  // namespace foldkit
