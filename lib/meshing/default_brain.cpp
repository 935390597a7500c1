#include "meshing/default_brain.hpp"

#include <algorithm>
#include <cmath>

namespace foldkit {

namespace {
double smin(double a, double b, double k) {
  if (k <= 0) return std::min(a, b);
  const double h = std::max(k - std::fabs(a - b), 0.0) / k;
  return std::min(a, b) - 0.25 * k * h * h;
}

double hemisphere(double x, double y_local, double z, const DefaultBrainShape& s) {
  const double w = s.ay * (1.0 - s.taper * x);
  const double h = z >= 0 ? (z / s.az_top) * (z / s.az_top)
                          : std::pow(std::fabs(z / s.az_bottom), s.bottom_exponent);
  // pow only off the default, so the default shape keeps its bytes.
  const double px = s.pole_exponent == 2.0 ? x * x : std::pow(std::fabs(x), s.pole_exponent);
  const double g = px + (y_local / w) * (y_local / w) + h;
  return (std::sqrt(g) - 1.0) * s.distance_scale;
}
}  // namespace

double default_brain_implicit(const Eigen::Vector3d& p, const DefaultBrainShape& s) {
  const double left = hemisphere(p.x(), p.y() - s.hemisphere_offset, p.z(), s);
  if (s.half) return -smin(-left, p.y(), s.blend);
  const double right = hemisphere(p.x(), -p.y() - s.hemisphere_offset, p.z(), s);
  return smin(left, right, s.blend);
}

void default_brain_bounding_ball(const DefaultBrainShape& s, Eigen::Vector3d& centre,
                                 double& radius) {
  // Generous: the hemispheres reach x = +-1 for any pole exponent (|x| <= 1
  // wherever G <= 1), |y| <= s + ay (1 + taper), and
  // z in [-az_bottom, az_top]; the blend only adds about blend / 4.
  centre.setZero();
  const double ymax = s.hemisphere_offset + s.ay * (1.0 + s.taper) + s.blend;
  const double zmax = std::max(s.az_top, s.az_bottom) + s.blend;
  radius = 1.05 * std::sqrt((1.0 + s.blend) * (1.0 + s.blend) + ymax * ymax + zmax * zmax);
}

}  // namespace foldkit
