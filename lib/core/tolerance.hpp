// Numeric tolerance shared by the comparison tools (mesh-diff, json-diff).
#pragma once
#include <algorithm>
#include <cmath>

namespace foldkit {

// a and b agree when |a - b| <= abs + rel * max(|a|, |b|). NaN equals only
// NaN; infinities equal only themselves.
struct Tolerance {
  double rel = 0, abs = 0;

  bool close(double a, double b) const {
    if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
    if (a == b) return true;
    if (std::isinf(a) || std::isinf(b)) return false;
    return std::fabs(a - b) <= abs + rel * std::max(std::fabs(a), std::fabs(b));
  }
};

}  // namespace foldkit
