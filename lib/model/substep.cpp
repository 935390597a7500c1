#include "model/substep.hpp"

#include <cmath>

namespace foldkit {

namespace {
constexpr int kParallelMinNodes = 2048;
}

double step_displacement(const double* v, const double* f, const std::vector<double>& vn0,
                         const double* mask, double rho, double gamma, double h) {
  const int nv = static_cast<int>(vn0.size());
  double vmax2 = 0.0;
  // The same expressions, in the same order, as Simulation's step, so that
  // a whole step predicted within the trigger moves exactly what was predicted.
#pragma omp parallel for schedule(static) reduction(max : vmax2) if (nv >= kParallelMinNodes)
  for (int i = 0; i < nv; ++i) {
    const double V0 = vn0[i], inv_m = 1.0 / (rho * V0);
    double s = 0.0;
    for (int c = 0; c < 3; ++c) {
      const double v0 = v[3 * i + c];
      const double fi = f[3 * i + c] - gamma * V0 * v0;
      double vi = v0 + fi * inv_m * h;
      if (mask) vi *= mask[3 * i + c];
      s += vi * vi;
    }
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
