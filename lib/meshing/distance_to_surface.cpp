#include "meshing/distance_to_surface.hpp"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/property_map.h>

#include <Eigen/Dense>
#include <cmath>
#include <tuple>

#include "core/error.hpp"
#include "mesh/boundary.hpp"

namespace foldkit {

DistanceMethod parse_distance_method(const std::string& name) {
  if (name == "triangle") return DistanceMethod::Triangle;
  if (name == "node") return DistanceMethod::Node;
  throw Error("unknown distance method '" + name + "' (expected triangle or node)");
}
std::string to_string(DistanceMethod m) {
  return m == DistanceMethod::Triangle ? "triangle" : "node";
}

void distance_to_surface(const Points& V, const Tris& F, DistanceMethod method, Eigen::VectorXd& y,
                         std::vector<int>& nearest) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Point = K::Point_3;
  const std::vector<int> sn = face_vertices(F);
  if (sn.empty()) throw Error("distance to surface: the surface has no triangles");
  const Eigen::Index nv = V.rows();
  auto P = [&](Eigen::Index i) { return Point(V(i, 0), V(i, 1), V(i, 2)); };

  // Nearest surface node: k-d tree over (point, node index).
  using Entry = std::tuple<Point, int>;
  using Base = CGAL::Search_traits_3<K>;
  using Traits =
      CGAL::Search_traits_adapter<Entry, CGAL::Nth_of_tuple_property_map<0, Entry>, Base>;
  using Search = CGAL::Orthogonal_k_neighbor_search<Traits>;
  using KdTree = typename Search::Tree;
  std::vector<Entry> entries;
  entries.reserve(sn.size());
  for (int i : sn) entries.emplace_back(P(i), i);
  KdTree kd(entries.begin(), entries.end());
  kd.build();  // before the parallel queries: the tree builds lazily otherwise

  using Tri = K::Triangle_3;
  using Prim = CGAL::AABB_triangle_primitive<K, std::vector<Tri>::const_iterator>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Prim>>;
  std::vector<Tri> tris;
  Tree tree;
  if (method == DistanceMethod::Triangle) {
    tris.reserve(static_cast<std::size_t>(F.rows()));
    for (Eigen::Index f = 0; f < F.rows(); ++f)
      tris.emplace_back(P(F(f, 0)), P(F(f, 1)), P(F(f, 2)));
    tree.insert(tris.begin(), tris.end());
    tree.build();
    tree.accelerate_distance_queries();
    // A first query builds the search structure, not thread-safe otherwise.
    (void)tree.squared_distance(P(0));
  }

  std::vector<char> on_surface(static_cast<std::size_t>(nv), 0);
  for (int i : sn) on_surface[static_cast<std::size_t>(i)] = 1;
  y.resize(nv);
  nearest.assign(static_cast<std::size_t>(nv), -1);
  bool bad = false;
#pragma omp parallel for schedule(static) reduction(|| : bad)
  for (Eigen::Index i = 0; i < nv; ++i) {
    if (on_surface[static_cast<std::size_t>(i)]) {
      y[i] = 0.0;
      nearest[static_cast<std::size_t>(i)] = static_cast<int>(i);
      continue;
    }
    const Point p = P(i);
    Search search(kd, p, 1);
    const auto it = search.begin();
    nearest[static_cast<std::size_t>(i)] = std::get<1>(it->first);
    const double d2 = method == DistanceMethod::Node ? CGAL::to_double(it->second)
                                                     : CGAL::to_double(tree.squared_distance(p));
    y[i] = std::sqrt(d2);
    if (!std::isfinite(y[i])) bad = true;
  }
  if (bad) throw Error("distance to surface: non-finite distance");
}

}  // namespace foldkit
