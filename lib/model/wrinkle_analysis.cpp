#include "model/wrinkle_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "core/error.hpp"

namespace foldkit {

WrinkleMeasure wrinkle_measure(const State& s, std::vector<ProfilePoint>* profile) {
  const Eigen::Index nv = s.X.rows();
  if (nv == 0 || s.y.size() != nv || s.x.rows() != nv)
    throw Error("wrinkle measure: state has no nodes or inconsistent arrays");
  const double a = s.mesh_spacing > 0 ? s.mesh_spacing : 1.0;
  // Top nodes: distance to surface 0; of those, the plane of smallest
  // reference y (plane strain: all y planes are alike).
  double ymin = INFINITY;
  for (Eigen::Index i = 0; i < nv; ++i)
    if (std::abs(s.y(i)) < 1e-9 * a) ymin = std::min(ymin, s.X(i, 1));
  std::vector<ProfilePoint> p;
  for (Eigen::Index i = 0; i < nv; ++i)
    if (std::abs(s.y(i)) < 1e-9 * a && std::abs(s.X(i, 1) - ymin) < 1e-6 * a)
      p.push_back({s.X(i, 0), s.x(i, 0), s.x(i, 2), s.x(i, 2) - s.X(i, 2)});
  if (p.size() < 4)
    throw Error("wrinkle measure: only " + std::to_string(p.size()) +
                " top nodes (distance_to_surface 0) on the y = min plane; not a slab state?");
  std::sort(p.begin(), p.end(),
            [](const ProfilePoint& l, const ProfilePoint& r) { return l.X < r.X; });

  WrinkleMeasure m;
  m.t = s.t;
  m.ga = s.ga;
  if (s.params_set) {
    const ModelParams& q = s.params;
    m.film_thickness = q.thickness_initial + q.thickening * s.t;
    // gm at ybar = 0 (the surface): 1 / (1 + exp(-10)).
    m.g = 1.0 + q.alpha * s.t / (1.0 + std::exp(-10.0));
    m.strain = 1.0 - 1.0 / m.g;
  }
  const std::size_t n = p.size();
  m.top_nodes = static_cast<int>(n);
  m.length = p.back().X - p.front().X;
  if (!(m.length > 0)) throw Error("wrinkle measure: top profile has zero length");

  // Trapezoidal weights on the (possibly non-uniform) reference abscissae.
  std::vector<double> wt(n, 0.0);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double d = 0.5 * (p[i + 1].X - p[i].X);
    wt[i] += d;
    wt[i + 1] += d;
  }
  double mean = 0;
  for (std::size_t i = 0; i < n; ++i) mean += wt[i] * p[i].w;
  mean /= m.length;
  m.thickening = mean;
  double ms = 0, lo = INFINITY, hi = -INFINITY;
  for (std::size_t i = 0; i < n; ++i) {
    const double d = p[i].w - mean;
    ms += wt[i] * d * d;
    lo = std::min(lo, p[i].w);
    hi = std::max(hi, p[i].w);
  }
  m.amplitude_rms = std::sqrt(ms / m.length);
  m.amplitude_half_range = 0.5 * (hi - lo);

  // Cosine coefficients c_k = (2/L) int (w - mean) cos(k pi X / L) dX, for
  // wavelengths of at least 4 node spacings.
  const int kmax = std::max(1, static_cast<int>(n - 1) / 2);
  std::vector<double> c(static_cast<std::size_t>(kmax) + 2, 0.0);
  for (int k = 1; k <= kmax; ++k) {
    double acc = 0;
    for (std::size_t i = 0; i < n; ++i)
      acc += wt[i] * (p[i].w - mean) *
             std::cos(k * std::numbers::pi * (p[i].X - p.front().X) / m.length);
    c[static_cast<std::size_t>(k)] = std::abs(2.0 * acc / m.length);
  }
  int best = 1;
  for (int k = 2; k <= kmax; ++k)
    if (c[static_cast<std::size_t>(k)] > c[static_cast<std::size_t>(best)]) best = k;
  m.dominant_mode = best;
  m.dominant_coefficient = c[static_cast<std::size_t>(best)];
  m.wavelength = 2.0 * m.length / best;
  double kstar = best;
  if (best > 1 && best < kmax) {
    const double cm = c[static_cast<std::size_t>(best) - 1], c0 = c[static_cast<std::size_t>(best)],
                 cp = c[static_cast<std::size_t>(best) + 1];
    const double den = cm - 2 * c0 + cp;
    if (den < 0) kstar = best + 0.5 * (cm - cp) / den;
  }
  m.wavelength_interpolated = 2.0 * m.length / kstar;

  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double ax = p[i].x - p[i - 1].x, az = p[i].z - p[i - 1].z;
    const double bx = p[i + 1].x - p[i].x, bz = p[i + 1].z - p[i].z;
    const double turn = std::atan2(ax * bz - az * bx, ax * bx + az * bz);
    m.max_turn_deg = std::max(m.max_turn_deg, std::abs(turn) * 180.0 / std::numbers::pi);
  }
  for (double v : {m.g, m.strain, m.amplitude_rms, m.amplitude_half_range, m.wavelength,
                   m.wavelength_interpolated, m.max_turn_deg, m.thickening})
    if (!std::isfinite(v)) throw Error("wrinkle measure: non-finite result (state corrupt?)");
  if (profile) *profile = std::move(p);
  return m;
}

}  // namespace foldkit
