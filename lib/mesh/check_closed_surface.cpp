#include "mesh/check_closed_surface.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "mesh/edge_topology.hpp"

namespace foldkit {

long euler_characteristic(const Tris& F) {
  const EdgeTopology t = edge_topology(F);
  return static_cast<long>(t.used_vertices) - static_cast<long>(t.num_edges()) +
         static_cast<long>(F.rows());
}

void check_closed_surface(const Points& V, const Tris& F) {
  if (F.rows() == 0) throw Error("surface has no triangles");
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    if (F(f, 0) == F(f, 1) || F(f, 1) == F(f, 2) || F(f, 0) == F(f, 2))
      throw Error("triangle " + std::to_string(f) + " repeats a vertex");
    for (int k = 0; k < 3; ++k)
      if (F(f, k) < 0 || F(f, k) >= V.rows())
        throw Error("triangle " + std::to_string(f) + ": vertex index out of range");
  }
  const EdgeTopology t = edge_topology(F);
  // The first offending edge in edge order, whichever its problem.
  for (Eigen::Index e = 0; e < t.num_edges(); ++e) {
    const int m = t.incidence(e), s = t.offset[e];
    auto edge = [&] {
      std::string name = "(";
      name += std::to_string(t.edges(e, 0));
      name += ", ";
      name += std::to_string(t.edges(e, 1));
      name += ")";
      return name;
    };
    if (m > 2)
      throw Error("non-manifold surface: edge " + edge() + " is shared by " + std::to_string(m) +
                  " triangles");
    if (m == 2 && !t.agree[e])
      throw Error("inconsistently oriented surface: triangles " + std::to_string(t.face[s]) +
                  " and " + std::to_string(t.face[s + 1]) + " disagree on edge " + edge());
  }
  if (t.boundary > 0)
    throw Error("open surface: " + std::to_string(t.boundary) +
                " boundary edges (each edge must be shared by exactly two triangles)");
  if (t.num_components() != 1)
    throw Error("surface has " + std::to_string(t.num_components()) +
                " connected components; expected one closed surface");
  // Vertex manifoldness: the triangles around each used vertex form one fan
  // (a closed edge-manifold surface can still pinch at a vertex).
  const std::vector<int> fans = vertex_fans(F, t);
  for (std::size_t v = 0; v < fans.size(); ++v)
    if (fans[v] > 1)
      throw Error("non-manifold surface: vertex " + std::to_string(v) + " joins " +
                  std::to_string(fans[v]) + " separate fans of triangles");
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using SM = CGAL::Surface_mesh<K::Point_3>;
  SM sm;
  std::vector<SM::Vertex_index> vi;
  for (Eigen::Index i = 0; i < V.rows(); ++i)
    vi.push_back(sm.add_vertex(K::Point_3(V(i, 0), V(i, 1), V(i, 2))));
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    if (sm.add_face(vi[F(f, 0)], vi[F(f, 1)], vi[F(f, 2)]) == SM::null_face())
      throw Error("non-manifold surface at triangle " + std::to_string(f));
  if (CGAL::Polygon_mesh_processing::does_self_intersect(sm))
    throw Error("self-intersecting surface: some triangles cross each other");
}

}  // namespace foldkit
