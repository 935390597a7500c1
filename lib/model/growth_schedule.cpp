#include "model/growth_schedule.hpp"

#include <cmath>

#include "core/error.hpp"

namespace foldkit {

namespace {
double cubic(double ga) {
  return ((6.926e-5 * ga - 0.00665) * ga + 0.250) * ga - 3.0189;
}
}  // namespace

// The published cubic gives t(22) = -2.0e-5, not 0; shifting it by that
// constant makes GA 22 the exact origin of the global step grid and changes
// no printed digit of the study's t values.
double t_of_ga(double ga) {
  return cubic(ga) - cubic(kGaMin);
}

double ga_of_t(double t) {
  double lo = kGaMin, hi = kGaMax;
  const double tlo = t_of_ga(lo), thi = t_of_ga(hi);
  // Tolerate round-off at the ends: t(22) is -0.0000 something, not exactly 0.
  if (!(t >= tlo - 1e-12 && t <= thi + 1e-12))
    throw Error("model time t = " + std::to_string(t) + " is outside [" + std::to_string(tlo) +
                ", " + std::to_string(thi) + "] (GA 22 to 44 weeks)");
  for (int i = 0; i < 200 && hi - lo > 0; ++i) {
    double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    if (t_of_ga(mid) < t)
      lo = mid;
    else
      hi = mid;
  }
  return std::fabs(t_of_ga(lo) - t) <= std::fabs(t_of_ga(hi) - t) ? lo : hi;
}

BllModel parse_bll_model(const std::string& name) {
  if (name == "wang") return BllModel::Wang;
  if (name == "tallinen") return BllModel::Tallinen;
  throw Error("unknown BLL model '" + name + "' (expected wang or tallinen)");
}

std::string to_string(BllModel m) {
  return m == BllModel::Wang ? "wang" : "tallinen";
}

double bll_wang_mm(double ga) {
  return (-0.067 * ga + 7.16) * ga - 66.05;
}
double bll_tallinen_mm(double ga) {
  return 59.0 / (1.0 - 0.55 * t_of_ga(ga));
}
double bll_mm(BllModel m, double ga) {
  return m == BllModel::Wang ? bll_wang_mm(ga) : bll_tallinen_mm(ga);
}

double volume_reference_ml(double ga) {
  return (0.59 * ga - 12.77) * ga + 53.46;
}

}  // namespace foldkit
