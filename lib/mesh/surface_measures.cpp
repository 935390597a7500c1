#include "mesh/surface_measures.hpp"
#include <Eigen/Geometry>

#include <algorithm>
#include <limits>
#include <vector>

#include "core/error.hpp"
#include "mesh/edge_topology.hpp"

namespace foldkit {

namespace {
Eigen::Vector3d row(const Points& p, int i) {
  return p.row(i).transpose();
}
}  // namespace

double total_area(const Points& points, const Tris& tris) {
  double sum = 0.0;
  for (Eigen::Index f = 0; f < tris.rows(); ++f) {
    const Eigen::Vector3d a = row(points, tris(f, 0)), b = row(points, tris(f, 1)),
                          c = row(points, tris(f, 2));
    sum += 0.5 * (b - a).cross(c - a).norm();
  }
  return sum;
}

double enclosed_volume(const Points& points, const Tris& tris) {
  Eigen::Vector3d o = Eigen::Vector3d::Zero();
  if (points.rows() > 0) o = points.colwise().mean().transpose();
  double sum = 0.0;
  for (Eigen::Index f = 0; f < tris.rows(); ++f) {
    const Eigen::Vector3d a = row(points, tris(f, 0)) - o, b = row(points, tris(f, 1)) - o,
                          c = row(points, tris(f, 2)) - o;
    sum += a.dot(b.cross(c));
  }
  return sum / 6.0;
}

EdgeCounts boundary_edge_count(const Tris& tris) {
  const EdgeTopology t = edge_topology(tris);
  return {t.boundary, t.nonmanifold};
}

double extent_along(const Points& points, const Tris& tris, const Eigen::Vector3d& axis) {
  const double len = axis.norm();
  if (!(len > 0)) throw Error("extent along a zero axis");
  const Eigen::Vector3d u = axis / len;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  auto visit = [&](int i) {
    const double s = row(points, i).dot(u);
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  };
  if (tris.rows() == 0)
    for (Eigen::Index i = 0; i < points.rows(); ++i) visit(static_cast<int>(i));
  else
    for (Eigen::Index f = 0; f < tris.rows(); ++f)
      for (int k = 0; k < 3; ++k) visit(tris(f, k));
  if (!(hi >= lo)) throw Error("extent of an empty point set");
  return hi - lo;
}

}  // namespace foldkit
