#include "mesh/surface_check.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <sstream>
#include <vector>

#include "core/error.hpp"
#include "mesh/edge_topology.hpp"

namespace foldkit {

namespace {

std::string point(const Points& V, int i) {
  char b[96];
  std::snprintf(b, sizeof b, "(%.9g, %.9g, %.9g)", V(i, 0), V(i, 1), V(i, 2));
  return b;
}

std::string list(const std::vector<std::string>& items, std::size_t total) {
  std::ostringstream s;
  for (std::size_t i = 0; i < items.size(); ++i) s << (i ? ", " : "") << items[i];
  if (total > items.size()) s << ", ...";
  return s.str();
}

// Boundary vertices that nearly coincide (within 1e-6 of the bounding box
// diagonal): copies of one point that differ by rounding (e.g. after a
// float conversion), which make a closed surface look cut open. "" if none.
std::string near_copies(const Points& V, std::vector<int> rim) {
  std::sort(rim.begin(), rim.end());
  rim.erase(std::unique(rim.begin(), rim.end()), rim.end());
  if (rim.size() < 2) return "";
  const double tol = 1e-6 * (V.colwise().maxCoeff() - V.colwise().minCoeff()).norm();
  std::sort(rim.begin(), rim.end(), [&](int a, int b) { return V(a, 0) < V(b, 0); });
  std::size_t count = 0;
  int a0 = -1, b0 = -1;
  std::vector<char> near(rim.size(), 0);
  for (std::size_t i = 0; i < rim.size(); ++i)
    for (std::size_t j = i + 1; j < rim.size() && V(rim[j], 0) - V(rim[i], 0) <= tol; ++j)
      if ((V.row(rim[i]) - V.row(rim[j])).norm() <= tol) {
        if (a0 < 0) a0 = std::min(rim[i], rim[j]), b0 = std::max(rim[i], rim[j]);
        count += !near[i] + !near[j];
        near[i] = near[j] = 1;
      }
  if (!count) return "";
  char d[32];
  std::snprintf(d, sizeof d, "%.3g", (V.row(a0) - V.row(b0)).norm());
  return "; " + std::to_string(count) +
         " boundary vertices lie within 1e-6 of the mesh size of another boundary vertex (e.g. " +
         std::to_string(a0) + " and " + std::to_string(b0) + " at " + point(V, a0) + ", distance " +
         d + "): nearly coincident copies of one point, merge them";
}

// Step 1: every index names a vertex.
void check_indices(const Points& V, const Tris& F) {
  const int n = static_cast<int>(V.rows());
  if (F.rows() == 0) throw Error("surface has no triangles");
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      if (F(f, k) < 0 || F(f, k) >= n)
        throw Error("triangle " + std::to_string(f) + " has vertex index " +
                    std::to_string(F(f, k)) + " out of range 0.." + std::to_string(n - 1));
}

// Step 2: no triangle repeats a vertex or has zero area (below 1e-12 times
// the mean): the cotangent Laplacian divides by triangle areas.
void check_degenerate_triangles(const Points& V, const Tris& F) {
  const Eigen::Index nf = F.rows();
  std::vector<double> area(static_cast<std::size_t>(nf));
  double total = 0;
  for (Eigen::Index f = 0; f < nf; ++f) {
    const Eigen::Vector3d p0 = V.row(F(f, 0)), p1 = V.row(F(f, 1)), p2 = V.row(F(f, 2));
    area[f] = 0.5 * (p1 - p0).cross(p2 - p0).norm();
    total += area[f];
  }
  const double tiny = 1e-12 * total / static_cast<double>(nf);
  std::vector<std::string> bad;
  std::size_t count = 0;
  for (Eigen::Index f = 0; f < nf; ++f) {
    bool repeated = F(f, 0) == F(f, 1) || F(f, 1) == F(f, 2) || F(f, 0) == F(f, 2);
    if (repeated || !(area[f] > tiny)) {
      if (bad.size() < 5) bad.push_back(std::to_string(f));
      ++count;
    }
  }
  if (count)
    throw Error(std::to_string(count) + " degenerate (zero-area) triangle(s): " + list(bad, count));
}

// Coincident vertices (identical coordinates): copy[i] = the first used
// vertex (in index order) at the position of vertex i, -1 when that is i
// itself or there is none. #V.
std::vector<int> coincident_copies(const Points& V, const std::vector<char>& used) {
  const int n = static_cast<int>(V.rows());
  std::vector<int> copy(static_cast<std::size_t>(n), -1);
  std::vector<int> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  auto less = [&](int a, int b) {
    for (int k = 0; k < 3; ++k)
      if (V(a, k) != V(b, k)) return V(a, k) < V(b, k);
    return a < b;
  };
  std::sort(order.begin(), order.end(), less);
  auto same = [&](int a, int b) {
    return V(a, 0) == V(b, 0) && V(a, 1) == V(b, 1) && V(a, 2) == V(b, 2);
  };
  for (int i = 0; i < n;) {
    int j = i + 1;
    while (j < n && same(order[i], order[j])) ++j;
    int first = -1;
    for (int k = i; k < j && first < 0; ++k)
      if (used[order[k]]) first = order[k];
    if (j - i > 1 && first >= 0)
      for (int k = i; k < j; ++k)
        if (order[k] != first) copy[order[k]] = first;
    i = j;
  }
  return copy;
}

// Step 3: no duplicate vertices among those the triangles use: triangles
// that use separate copies of one point (STL-like triangle soups, meshes
// written per face) are not connected to each other, so the surface would
// look open.
void check_duplicate_vertices(const Points& V, const std::vector<char>& used,
                              const std::vector<int>& copy) {
  const int n = static_cast<int>(V.rows());
  std::vector<std::string> bad;
  std::size_t count = 0;
  int first = -1;
  for (int i = 0; i < n; ++i)
    if (used[i] && copy[i] >= 0) {
      if (first < 0) first = i;
      if (bad.size() < 5) bad.push_back(std::to_string(copy[i]) + "=" + std::to_string(i));
      ++count;
    }
  if (count)
    throw Error("duplicate vertices: " + std::to_string(count) +
                " vertex(es) coincide with others (identical coordinates), e.g. vertices " +
                std::to_string(copy[first]) + " and " + std::to_string(first) + " at " +
                point(V, first) + " (pairs " + list(bad, count) +
                "): triangles use separate copies of one point, so they are not connected; "
                "merge coincident vertices");
}

// Step 4: every vertex is used. Not dropped: per-vertex data (spangy's
// --vertex-out and --curvature) follow the input's vertex numbering, and a
// vertex without triangles has no area, so the mass matrix would be
// singular.
void check_unreferenced_vertices(const Points& V, const std::vector<char>& used,
                                 const std::vector<int>& copy) {
  const int n = static_cast<int>(V.rows());
  std::vector<std::string> bad;
  std::size_t count = 0;
  for (int i = 0; i < n; ++i)
    if (!used[i]) {
      if (bad.size() < 5)
        bad.push_back(std::to_string(i) + (copy[i] >= 0
                                               ? " (a copy of vertex " + std::to_string(copy[i]) +
                                                     " at " + point(V, i) + ")"
                                               : ""));
      ++count;
    }
  if (count)
    throw Error(std::to_string(count) + " vertex(es) used by no triangle: " + list(bad, count) +
                "; remove unreferenced vertices");
}

// Step 5: every edge in exactly two triangles (non-manifold edges reported
// first, then boundary edges with any nearly coincident boundary vertices).
void check_edges(const Points& V, const EdgeTopology& t) {
  std::vector<std::string> boundary, nonmanifold;
  std::vector<int> rim;  // vertices of boundary edges
  for (Eigen::Index e = 0; e < t.num_edges(); ++e) {
    const int m = t.incidence(e);
    if (m == 2) continue;
    const std::string name = std::to_string(t.edges(e, 0)) + "-" + std::to_string(t.edges(e, 1));
    if (m == 1) {
      if (boundary.size() < 5) boundary.push_back(name);
      rim.push_back(t.edges(e, 0));
      rim.push_back(t.edges(e, 1));
    } else if (nonmanifold.size() < 5) {
      nonmanifold.push_back(name + " (" + std::to_string(m) + " triangles)");
    }
  }
  const auto nnonmanifold = static_cast<std::size_t>(t.nonmanifold);
  const auto nboundary = static_cast<std::size_t>(t.boundary);
  if (nnonmanifold)
    throw Error("surface is not a 2-manifold: " + std::to_string(nnonmanifold) +
                " edge(s) shared by more than two triangles: " + list(nonmanifold, nnonmanifold));
  if (nboundary)
    throw Error("surface is not closed: " + std::to_string(nboundary) +
                " boundary edge(s) (used by one triangle): " + list(boundary, nboundary) +
                near_copies(V, rim));
}

// Step 6: one edge-connected component (components listed in the order of
// their lowest triangle).
void check_components(const EdgeTopology& t) {
  if (t.num_components() <= 1) return;
  std::vector<std::string> sizes;
  for (std::size_t i = 0; i < t.component_size.size() && i < 5; ++i)
    sizes.push_back(std::to_string(t.component_size[i]));
  throw Error("surface is not connected: " + std::to_string(t.num_components()) +
              " connected components (triangles per component: " +
              list(sizes, t.component_size.size()) + ")");
}

// Step 7: the triangles around each vertex form one fan (connected through
// edges incident to that vertex).
void check_vertex_fans(const Tris& F, const EdgeTopology& t) {
  const std::vector<int> fans = vertex_fans(F, t);
  std::vector<std::string> bad;
  std::size_t count = 0;
  for (std::size_t v = 0; v < fans.size(); ++v)
    if (fans[v] > 1) {
      if (bad.size() < 5) bad.push_back(std::to_string(v));
      ++count;
    }
  if (count)
    throw Error(
        "surface is not a 2-manifold: " + std::to_string(count) +
        " non-manifold vertex(es) (triangle fans touching at one vertex): " + list(bad, count));
}

}  // namespace

void surface_check(const Points& V, const Tris& F) {
  check_indices(V, F);
  check_degenerate_triangles(V, F);
  std::vector<char> used(static_cast<std::size_t>(V.rows()), 0);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) used[F(f, k)] = 1;
  const std::vector<int> copy = coincident_copies(V, used);
  check_duplicate_vertices(V, used, copy);
  check_unreferenced_vertices(V, used, copy);
  const EdgeTopology t = edge_topology(F);
  check_edges(V, t);
  check_components(t);
  check_vertex_fans(F, t);
}

}  // namespace foldkit
