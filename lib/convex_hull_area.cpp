#include "convex_hull_area.hpp"
#include <Eigen/Geometry>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <cmath>
#include <string>
#include <vector>

#include "error.hpp"

namespace foldkit {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P3 = K::Point_3;

// True when some four of the points span a tetrahedron (exact predicates).
bool spans_3d(const std::vector<P3>& p) {
  std::size_t i1 = 1;
  while (i1 < p.size() && p[i1] == p[0]) ++i1;
  if (i1 == p.size()) return false;
  std::size_t i2 = i1 + 1;
  while (i2 < p.size() && CGAL::collinear(p[0], p[i1], p[i2])) ++i2;
  if (i2 >= p.size()) return false;
  for (std::size_t i3 = i2 + 1; i3 < p.size(); ++i3)
    if (CGAL::orientation(p[0], p[i1], p[i2], p[i3]) != CGAL::COPLANAR) return true;
  return false;
}
}  // namespace

ConvexHullArea convex_hull_area(const Points& points) {
  const Eigen::Index n = points.rows();
  if (n < 4) throw Error("convex hull needs at least 4 points, got " + std::to_string(n));
  std::vector<P3> p;
  p.reserve(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!std::isfinite(points(i, 0)) || !std::isfinite(points(i, 1)) ||
        !std::isfinite(points(i, 2)))
      throw Error("convex hull: point " + std::to_string(i) + " is not finite");
    p.emplace_back(points(i, 0), points(i, 1), points(i, 2));
  }
  if (!spans_3d(p))
    throw Error("convex hull of " + std::to_string(n) +
                " points is degenerate: all points are coplanar (or collinear)");
  CGAL::Surface_mesh<P3> hull;
  CGAL::convex_hull_3(p.begin(), p.end(), hull);
  ConvexHullArea r;
  for (auto f : hull.faces()) {
    std::vector<P3> v;
    for (auto h : CGAL::halfedges_around_face(hull.halfedge(f), hull))
      v.push_back(hull.point(hull.target(h)));
    // convex_hull_3 gives triangles; fan any polygon all the same.
    for (std::size_t k = 1; k + 1 < v.size(); ++k) {
      const Eigen::Vector3d a(v[0].x(), v[0].y(), v[0].z()), b(v[k].x(), v[k].y(), v[k].z()),
          c(v[k + 1].x(), v[k + 1].y(), v[k + 1].z());
      r.area += 0.5 * (b - a).cross(c - a).norm();
      ++r.hull_faces;
    }
  }
  r.hull_vertices = static_cast<long long>(hull.number_of_vertices());
  if (!(r.area > 0) || !std::isfinite(r.area))
    throw Error("convex hull area is " + std::to_string(r.area) + " (degenerate point set)");
  return r;
}

}  // namespace foldkit
