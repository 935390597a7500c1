#include "measure/self_intersections.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <string>
#include <utility>

#include "core/error.hpp"

namespace foldkit {

std::vector<std::array<int, 2>> self_intersections(const Points& V, const Tris& F) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using SM = CGAL::Surface_mesh<K::Point_3>;
  for (Eigen::Index i = 0; i < V.rows(); ++i)
    if (!V.row(i).allFinite())
      throw Error("vertex " + std::to_string(i) + " has a non-finite coordinate");
  SM sm;
  std::vector<SM::Vertex_index> vi;
  vi.reserve(static_cast<std::size_t>(V.rows()));
  for (Eigen::Index i = 0; i < V.rows(); ++i)
    vi.push_back(sm.add_vertex(K::Point_3(V(i, 0), V(i, 1), V(i, 2))));
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    for (int k = 0; k < 3; ++k)
      if (F(f, k) < 0 || F(f, k) >= V.rows())
        throw Error("triangle " + std::to_string(f) + ": vertex index " + std::to_string(F(f, k)) +
                    " out of range");
    if (F(f, 0) == F(f, 1) || F(f, 1) == F(f, 2) || F(f, 0) == F(f, 2))
      throw Error("triangle " + std::to_string(f) + " repeats a vertex");
    // Face f of sm is row f of F as long as every add_face succeeds.
    if (sm.add_face(vi[F(f, 0)], vi[F(f, 1)], vi[F(f, 2)]) == SM::null_face())
      throw Error("triangle " + std::to_string(f) +
                  " cannot be added to an oriented 2-manifold mesh (non-manifold edge or vertex, "
                  "or inconsistent orientation)");
  }
  std::vector<std::pair<SM::Face_index, SM::Face_index>> pairs;
  CGAL::Polygon_mesh_processing::self_intersections(sm, std::back_inserter(pairs));
  std::vector<std::array<int, 2>> r;
  r.reserve(pairs.size());
  for (const auto& [f, g] : pairs) {
    const int a = static_cast<int>(f.idx()), b = static_cast<int>(g.idx());
    r.push_back({std::min(a, b), std::max(a, b)});
  }
  std::sort(r.begin(), r.end());
  r.erase(std::unique(r.begin(), r.end()), r.end());
  return r;
}

}  // namespace foldkit
