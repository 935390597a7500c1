#include "model/tet_stability.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace foldkit {

TetStability tet_stability(const Points& X, const Tets& T, bool skip_nonpositive) {
  if (T.rows() == 0) throw Error("tet stability: no tetrahedra");
  constexpr double inf = std::numeric_limits<double>::infinity();
  TetStability r;
  r.min_altitude = r.min_edge = r.min_volume = r.min_nodal_length = inf;
  std::vector<double> vn(static_cast<std::size_t>(X.rows()), 0.0),
      stiff(static_cast<std::size_t>(X.rows()), 0.0);
  std::vector<char> flat(static_cast<std::size_t>(X.rows()), 0);
  static constexpr int kFace[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};
  for (Eigen::Index t = 0; t < T.rows(); ++t) {
    Eigen::Vector3d p[4];
    for (int k = 0; k < 4; ++k) {
      const int i = T(t, k);
      if (i < 0 || i >= X.rows())
        throw Error("tet " + std::to_string(t) + ": vertex index " + std::to_string(i) +
                    " out of range");
      p[k] = X.row(i).transpose();
    }
    const double vol = (p[1] - p[0]).dot((p[2] - p[0]).cross(p[3] - p[0])) / 6.0;
    if (skip_nonpositive && !(vol > 0)) {
      ++r.nonpositive;
      r.min_volume = std::min(r.min_volume, vol);
      continue;
    }
    double area[4], amax = 0;
    for (int k = 0; k < 4; ++k) {
      const auto& f = kFace[k];  // the face opposite vertex k
      area[k] = 0.5 * (p[f[1]] - p[f[0]]).cross(p[f[2]] - p[f[0]]).norm();
      amax = std::max(amax, area[k]);
    }
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) r.min_edge = std::min(r.min_edge, (p[j] - p[i]).norm());
    // A flat or inverted tet has altitude 0 (as unstable as a flat one;
    // orientation is reported by min_volume). NaN coordinates count as worst.
    double h = amax > 0 ? 3.0 * std::max(vol, 0.0) / amax : 0.0;
    if (std::isnan(h)) h = 0.0;
    if (h < r.min_altitude) {
      r.min_altitude = h;
      r.worst_tet = t;
    }
    r.min_volume = std::min(r.min_volume, vol);
    r.nonpositive += !(vol > 0);
    for (int k = 0; k < 4; ++k) {
      const auto n = static_cast<std::size_t>(T(t, k));
      if (!(vol > 0)) {
        flat[n] = 1;
        continue;
      }
      vn[n] += vol / 4.0;
      stiff[n] += area[k] * area[k] / (9.0 * vol);  // V / h_k^2 with h_k = 3 V / area_k
    }
  }
  for (std::size_t n = 0; n < vn.size(); ++n) {
    if (!flat[n] && !(stiff[n] > 0)) continue;  // used by no tet
    const double h = flat[n] ? 0.0 : std::sqrt(vn[n] / stiff[n]);
    if (h < r.min_nodal_length || std::isnan(h)) {
      r.min_nodal_length = std::isnan(h) ? 0.0 : h;
      r.worst_node = static_cast<Eigen::Index>(n);
    }
  }
  return r;
}

double cfl_dt_scale(double h, double a, const ModelParams& p) {
  const double mu = std::max(p.mu_grey, p.mu_white);
  return (h / a) / (0.05 * std::sqrt((p.bulk + 4.0 / 3.0 * mu) / p.bulk));
}

DtScaleBounds dt_scale_bounds(const TetStability& st, double a, const ModelParams& p) {
  DtScaleBounds b;
  const double h_eff = a * std::pow(std::max(st.min_altitude, 0.0) / a, kAltitudeExponent);
  const double altitude = kUnstableOverAltitudeCfl * cfl_dt_scale(h_eff, a, p);
  const double nodal = cfl_dt_scale(st.min_nodal_length, a, p);
  b.refuse = std::max(kUnstableOverNodalCfl * nodal, altitude);
  b.estimate = std::min(kStableOverNodalCfl * nodal, 0.5 * altitude);
  return b;
}

}  // namespace foldkit
