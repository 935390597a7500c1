#include "model/substep.hpp"

#include "model/node_step.hpp"

#include <cmath>

namespace foldkit {

double step_displacement(const double* v, const double* f, const std::vector<double>& vn0,
                         const double* mask, double rho, double gamma, double h) {
  const int nv = static_cast<int>(vn0.size());
  double vmax2 = 0.0;
  // Simulation's step calls the same node_step, so that a whole step
  // predicted within the trigger moves exactly what was predicted.
#pragma omp parallel for schedule(static) reduction(max : vmax2) if (nv >= kParallelMinNodes)
  for (int i = 0; i < nv; ++i) {
    const double s =
        node_step<false>(i, nullptr, v, f, vn0[i], mask, rho, gamma, h, nullptr, nullptr, nullptr);
    vmax2 = (s > vmax2 || s != s) ? (s != s ? INFINITY : s) : vmax2;
  }
  return std::sqrt(vmax2) * h;
}

int substep_level(int level, const std::function<double(int)>& displacement,
                  const SubstepRule& rule) {
  if (level >= rule.max_level || displacement(level) <= rule.trigger) return level;
  for (int k = level + 1; k < rule.max_level; ++k)
    if (displacement(k) <= rule.target) return k;
  return rule.max_level;
}

int deformed_level(double bound_ref, double bound_now, int max_level) {
  if (!(bound_now > 0)) return max_level;
  int k = 0;
  while (k < max_level && std::ldexp(bound_now, k) < bound_ref) ++k;
  return k;
}

}  // namespace foldkit
