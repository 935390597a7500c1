#include "measure/convex_hull_area.hpp"
#include <Eigen/Geometry>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/format_number.hpp"

namespace foldkit {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P3 = K::Point_3;

// Dimension of the affine hull of the points (exact predicates): 0 all
// identical, 1 collinear, 2 coplanar, 3 some four span a tetrahedron.
int affine_dimension(const std::vector<P3>& p) {
  std::size_t i1 = 1;
  while (i1 < p.size() && p[i1] == p[0]) ++i1;
  if (i1 >= p.size()) return 0;
  std::size_t i2 = i1 + 1;
  while (i2 < p.size() && CGAL::collinear(p[0], p[i1], p[i2])) ++i2;
  if (i2 >= p.size()) return 1;
  for (std::size_t i3 = i2 + 1; i3 < p.size(); ++i3)
    if (CGAL::orientation(p[0], p[i1], p[i2], p[i3]) != CGAL::COPLANAR) return 3;
  return 2;
}

std::string g17(double v) {
  return format_number(v, "%.17g");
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
  const int dim = affine_dimension(p);
  if (dim == 0)
    throw Error("convex hull of " + std::to_string(n) + " points is degenerate: all points " +
                "coincide (at (" + g17(points(0, 0)) + ", " + g17(points(0, 1)) + ", " +
                g17(points(0, 2)) + ")), the hull has no area");
  if (dim == 1)
    throw Error("convex hull of " + std::to_string(n) +
                " points is degenerate: all points are collinear, the hull has no area");
  if (dim == 2)
    throw Error("convex hull of " + std::to_string(n) +
                " points is degenerate: all points are coplanar, the hull is flat (no interior)");
  CGAL::Surface_mesh<P3> hull;
  CGAL::convex_hull_3(p.begin(), p.end(), hull);
  ConvexHullArea r;
  std::vector<double> areas;
  for (auto f : hull.faces()) {
    std::vector<P3> v;
    for (auto h : CGAL::halfedges_around_face(hull.halfedge(f), hull))
      v.push_back(hull.point(hull.target(h)));
    // convex_hull_3 gives triangles; fan any polygon all the same. Each
    // triangle starts at its lexicographically smallest corner so its area's
    // bits do not depend on which halfedge CGAL hands out first.
    for (std::size_t k = 1; k + 1 < v.size(); ++k) {
      std::array<Eigen::Vector3d, 3> t = {
          Eigen::Vector3d(v[0].x(), v[0].y(), v[0].z()),
          Eigen::Vector3d(v[k].x(), v[k].y(), v[k].z()),
          Eigen::Vector3d(v[k + 1].x(), v[k + 1].y(), v[k + 1].z())};
      auto less = [](const Eigen::Vector3d& p, const Eigen::Vector3d& q) {
        return std::lexicographical_compare(p.data(), p.data() + 3, q.data(), q.data() + 3);
      };
      const int first = less(t[1], t[0]) ? (less(t[2], t[1]) ? 2 : 1) : (less(t[2], t[0]) ? 2 : 0);
      std::rotate(t.begin(), t.begin() + first, t.end());
      areas.push_back(0.5 * (t[1] - t[0]).cross(t[2] - t[0]).norm());
      ++r.hull_faces;
    }
  }
  // CGAL's face order follows heap addresses (it differs between two reads
  // of the same points), so sum in sorted order: the same faces give the
  // same bits whatever the allocation history or thread count.
  std::sort(areas.begin(), areas.end());
  for (double a : areas) r.area += a;
  r.hull_vertices = static_cast<long long>(hull.number_of_vertices());
  // With exact predicates a hull that spans 3D has a positive area; zero or
  // infinity here means the squared lengths underflowed or overflowed.
  if (!(r.area > 0) || !std::isfinite(r.area))
    throw Error("convex hull area is " + g17(r.area) +
                " although the points span 3D: coordinates too small or too large for double "
                "precision areas (rescale the points)");
  return r;
}

}  // namespace foldkit
