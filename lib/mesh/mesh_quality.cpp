#include "mesh/mesh_quality.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "core/error.hpp"
#include "mesh/boundary.hpp"

namespace foldkit {

namespace {
double median(std::vector<double>& v) {
  const std::size_t m = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(m), v.end());
  double hi = v[m];
  if (v.size() % 2) return hi;
  double lo = *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(m));
  return 0.5 * (lo + hi);
}
}  // namespace

MeshQuality mesh_quality(const Points& V, const Tets& T) {
  if (T.rows() == 0) throw Error("mesh quality: no tetrahedra");
  const Eigen::Index nt = T.rows();
  std::vector<double> dihedral(static_cast<std::size_t>(nt) * 6),
      ratio(static_cast<std::size_t>(nt)), volume(static_cast<std::size_t>(nt));
  // Edge (i, j) is opposite edge (k, l); the dihedral angle at edge (i, j) is
  // the angle between the faces (i, j, k) and (i, j, l).
  static constexpr int kEdge[6][4] = {{0, 1, 2, 3}, {0, 2, 1, 3}, {0, 3, 1, 2},
                                      {1, 2, 0, 3}, {1, 3, 0, 2}, {2, 3, 0, 1}};
#pragma omp parallel for schedule(static)
  for (Eigen::Index t = 0; t < nt; ++t) {
    Eigen::Vector3d p[4];
    for (int k = 0; k < 4; ++k) p[k] = V.row(T(t, k)).transpose();
    for (int e = 0; e < 6; ++e) {
      const Eigen::Vector3d& a = p[kEdge[e][0]];
      const Eigen::Vector3d& b = p[kEdge[e][1]];
      const Eigen::Vector3d u = (b - a).normalized();
      Eigen::Vector3d c = p[kEdge[e][2]] - a, d = p[kEdge[e][3]] - a;
      c -= c.dot(u) * u;
      d -= d.dot(u) * u;
      const double cosang = std::clamp(c.dot(d) / (c.norm() * d.norm()), -1.0, 1.0);
      dihedral[static_cast<std::size_t>(t) * 6 + e] = std::acos(cosang) * 180.0 / std::numbers::pi;
    }
    // Circumcentre of the tet relative to p0: solve 2 A^T c = |edges|^2.
    Eigen::Matrix3d A;
    A.row(0) = p[1] - p[0];
    A.row(1) = p[2] - p[0];
    A.row(2) = p[3] - p[0];
    const Eigen::Vector3d rhs(A.row(0).squaredNorm(), A.row(1).squaredNorm(),
                              A.row(2).squaredNorm());
    const double det = A.determinant();
    double R = std::numeric_limits<double>::infinity();
    if (det != 0) R = (0.5 * A.inverse() * rhs).norm();
    double lmin = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) lmin = std::min(lmin, (p[i] - p[j]).norm());
    ratio[static_cast<std::size_t>(t)] = R / lmin;
    volume[static_cast<std::size_t>(t)] = tet_volume(p[0], p[1], p[2], p[3]);
  }
  MeshQuality q;
  q.min_dihedral_deg = *std::min_element(dihedral.begin(), dihedral.end());
  q.max_dihedral_deg = *std::max_element(dihedral.begin(), dihedral.end());
  q.max_radius_edge = *std::max_element(ratio.begin(), ratio.end());
  q.min_volume = *std::min_element(volume.begin(), volume.end());
  for (Eigen::Index t = 0; t < nt; ++t)
    q.tets_below_10deg +=
        *std::min_element(dihedral.begin() + t * 6, dihedral.begin() + t * 6 + 6) < 10.0;
  q.median_dihedral_deg = median(dihedral);
  q.median_radius_edge = median(ratio);
  return q;
}

}  // namespace foldkit
