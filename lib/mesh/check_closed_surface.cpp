#include "mesh/check_closed_surface.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <numeric>
#include <vector>

#include "core/error.hpp"
#include "mesh/boundary.hpp"

namespace foldkit {

namespace {
struct HalfEdge {
  int a, b, face;  // directed edge a -> b of triangle `face`
};
std::array<int, 2> key(const HalfEdge& h) {
  return {std::min(h.a, h.b), std::max(h.a, h.b)};
}

std::vector<HalfEdge> sorted_half_edges(const Tris& F) {
  std::vector<HalfEdge> h;
  h.reserve(static_cast<std::size_t>(F.rows()) * 3);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) h.push_back({F(f, k), F(f, (k + 1) % 3), static_cast<int>(f)});
  std::sort(h.begin(), h.end(), [](const HalfEdge& x, const HalfEdge& y) {
    return key(x) != key(y) ? key(x) < key(y) : x.face < y.face;
  });
  return h;
}

int find(std::vector<int>& p, int i) {
  while (p[i] != i) i = p[i] = p[p[i]];
  return i;
}
}  // namespace

long euler_characteristic(const Tris& F) {
  const auto h = sorted_half_edges(F);
  long edges = 0;
  for (std::size_t i = 0; i < h.size(); ++i) edges += i == 0 || key(h[i]) != key(h[i - 1]);
  return static_cast<long>(face_vertices(F).size()) - edges + static_cast<long>(F.rows());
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
  const auto h = sorted_half_edges(F);
  std::size_t open = 0;
  std::vector<int> parent(static_cast<std::size_t>(F.rows()));
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t i = 0; i < h.size();) {
    std::size_t j = i;
    while (j < h.size() && key(h[j]) == key(h[i])) ++j;
    const auto k = key(h[i]);
    if (j - i == 1) ++open;
    if (j - i > 2)
      throw Error("non-manifold surface: edge (" + std::to_string(k[0]) + ", " +
                  std::to_string(k[1]) + ") is shared by " + std::to_string(j - i) + " triangles");
    if (j - i == 2) {
      if (h[i].a == h[i + 1].a)
        throw Error("inconsistently oriented surface: triangles " + std::to_string(h[i].face) +
                    " and " + std::to_string(h[i + 1].face) + " disagree on edge (" +
                    std::to_string(k[0]) + ", " + std::to_string(k[1]) + ")");
      parent[find(parent, h[i].face)] = find(parent, h[i + 1].face);
    }
    i = j;
  }
  if (open > 0)
    throw Error("open surface: " + std::to_string(open) +
                " boundary edges (each edge must be shared by exactly two triangles)");
  std::size_t components = 0;
  for (Eigen::Index f = 0; f < F.rows(); ++f) components += find(parent, static_cast<int>(f)) == f;
  if (components != 1)
    throw Error("surface has " + std::to_string(components) +
                " connected components; expected one closed surface");
  // Vertex manifoldness: the triangles around a vertex form one fan. On a
  // closed edge-manifold surface a vertex with two fans has more incident
  // edges than expected; count fans via the link cycles.
  {
    // Per vertex, its incident triangles; union those sharing an edge at v.
    std::vector<std::vector<int>> around(static_cast<std::size_t>(V.rows()));
    for (Eigen::Index f = 0; f < F.rows(); ++f)
      for (int k = 0; k < 3; ++k) around[F(f, k)].push_back(static_cast<int>(f));
    for (Eigen::Index v = 0; v < V.rows(); ++v) {
      const auto& fs = around[v];
      if (fs.empty()) continue;
      // Each incident triangle contributes the two link vertices; a single
      // fan means the link edges form one cycle.
      std::vector<std::array<int, 2>> link;
      for (int f : fs) {
        std::array<int, 2> e{};
        int n = 0;
        for (int k = 0; k < 3; ++k)
          if (F(f, k) != v) e[n++] = F(f, k);
        link.push_back(e);
      }
      std::vector<int> ids;
      for (auto& e : link) ids.insert(ids.end(), e.begin(), e.end());
      std::sort(ids.begin(), ids.end());
      ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
      std::vector<int> p(ids.size());
      std::iota(p.begin(), p.end(), 0);
      auto idx = [&](int x) {
        return static_cast<int>(std::lower_bound(ids.begin(), ids.end(), x) - ids.begin());
      };
      for (auto& e : link) p[find(p, idx(e[0]))] = find(p, idx(e[1]));
      std::size_t cycles = 0;
      for (std::size_t i = 0; i < p.size(); ++i)
        cycles += find(p, static_cast<int>(i)) == static_cast<int>(i);
      if (cycles != 1)
        throw Error("non-manifold surface: vertex " + std::to_string(v) + " joins " +
                    std::to_string(cycles) + " separate fans of triangles");
    }
  }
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
