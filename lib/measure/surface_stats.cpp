#include "measure/surface_stats.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace foldkit {

namespace {
int find(std::vector<int>& p, int i) {
  while (p[i] != i) i = p[i] = p[p[i]];
  return i;
}
}  // namespace

SurfaceStats surface_stats(const Points& V, const Tris& F) {
  if (F.rows() == 0) throw Error("surface has no triangles");
  SurfaceStats s;
  s.triangles = F.rows();
  std::vector<char> used(static_cast<std::size_t>(V.rows()), 0);
  s.min_area = std::numeric_limits<double>::infinity();
  // Directed edge (a, b) of face f, keyed by the undirected pair.
  struct Half {
    int lo, hi, face;
    bool forward;
  };
  std::vector<Half> h;
  h.reserve(static_cast<std::size_t>(F.rows()) * 3);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int i = F(f, k);
      if (i < 0 || i >= V.rows())
        throw Error("triangle " + std::to_string(f) + ": vertex index " + std::to_string(i) +
                    " out of range");
      used[static_cast<std::size_t>(i)] = 1;
    }
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, k), b = F(f, (k + 1) % 3);
      h.push_back({std::min(a, b), std::max(a, b), static_cast<int>(f), a < b});
    }
    const Eigen::Vector3d p0 = V.row(F(f, 0)).transpose(), p1 = V.row(F(f, 1)).transpose(),
                          p2 = V.row(F(f, 2)).transpose();
    const double area = 0.5 * (p1 - p0).cross(p2 - p0).norm();
    s.total_area += area;
    if (!(area >= s.min_area)) {
      s.min_area = area;
      s.min_area_triangle = f;
    }
  }
  s.vertices = std::count(used.begin(), used.end(), 1);
  std::sort(h.begin(), h.end(), [](const Half& x, const Half& y) {
    return x.lo != y.lo ? x.lo < y.lo : x.hi != y.hi ? x.hi < y.hi : x.face < y.face;
  });
  std::vector<int> parent(static_cast<std::size_t>(F.rows()));
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t i = 0; i < h.size();) {
    std::size_t j = i;
    while (j < h.size() && h[j].lo == h[i].lo && h[j].hi == h[i].hi) ++j;
    ++s.edges;
    if (j - i == 1) ++s.boundary_edges;
    if (j - i > 2) ++s.nonmanifold_edges;
    if (j - i == 2 && h[i].forward == h[i + 1].forward) ++s.misoriented_edges;
    const int first = h[i].face;
    for (++i; i < j; ++i) parent[find(parent, h[i].face)] = find(parent, first);
  }
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    s.components += find(parent, static_cast<int>(f)) == static_cast<int>(f);
  return s;
}

}  // namespace foldkit
