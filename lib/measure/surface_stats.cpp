#include "measure/surface_stats.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <limits>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "mesh/edge_topology.hpp"

namespace foldkit {

SurfaceStats surface_stats(const Points& V, const Tris& F) {
  if (F.rows() == 0) throw Error("surface has no triangles");
  SurfaceStats s;
  s.triangles = F.rows();
  std::vector<char> used(static_cast<std::size_t>(V.rows()), 0);
  s.min_area = std::numeric_limits<double>::infinity();
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int i = F(f, k);
      if (i < 0 || i >= V.rows())
        throw Error("triangle " + std::to_string(f) + ": vertex index " + std::to_string(i) +
                    " out of range");
      used[static_cast<std::size_t>(i)] = 1;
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
  const EdgeTopology t = edge_topology(F);
  s.edges = t.num_edges();
  s.boundary_edges = t.boundary;
  s.nonmanifold_edges = t.nonmanifold;
  s.misoriented_edges = t.misoriented;
  s.components = t.num_components();
  return s;
}

}  // namespace foldkit
