#include "mesh/surface_check.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <sstream>
#include <vector>

#include "core/error.hpp"

namespace foldkit {

namespace {

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(int n) : parent(static_cast<std::size_t>(n)) {
    std::iota(parent.begin(), parent.end(), 0);
  }
  int find(int a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
  void unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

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

}  // namespace

void surface_check(const Points& V, const Tris& F) {
  const int n = static_cast<int>(V.rows());
  const Eigen::Index nf = F.rows();
  if (nf == 0) throw Error("surface has no triangles");
  for (Eigen::Index f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k)
      if (F(f, k) < 0 || F(f, k) >= n)
        throw Error("triangle " + std::to_string(f) + " has vertex index " +
                    std::to_string(F(f, k)) + " out of range 0.." + std::to_string(n - 1));

  // Degenerate triangles.
  std::vector<double> area(static_cast<std::size_t>(nf));
  double total = 0;
  for (Eigen::Index f = 0; f < nf; ++f) {
    const Eigen::Vector3d p0 = V.row(F(f, 0)), p1 = V.row(F(f, 1)), p2 = V.row(F(f, 2));
    area[f] = 0.5 * (p1 - p0).cross(p2 - p0).norm();
    total += area[f];
  }
  {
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
      throw Error(std::to_string(count) +
                  " degenerate (zero-area) triangle(s): " + list(bad, count));
  }

  std::vector<char> used(static_cast<std::size_t>(n), 0);
  for (Eigen::Index f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) used[F(f, k)] = 1;

  // Coincident vertices (identical coordinates): copy[i] = the first used
  // vertex (in index order) at the position of vertex i, -1 when that is i
  // itself or there is none.
  std::vector<int> copy(static_cast<std::size_t>(n), -1);
  {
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
  }

  // Duplicate vertices among those the triangles use: triangles that use
  // separate copies of one point (STL-like triangle soups, meshes written per
  // face) are not connected to each other, so the surface would look open.
  {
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

  // Unused vertices. Not dropped: per-vertex data (spangy's --vertex-out and
  // --curvature) follow the input's vertex numbering, and a vertex without
  // triangles has no area, so the mass matrix would be singular.
  {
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

  // Edges: (min, max, triangle), sorted.
  std::vector<std::array<int, 3>> edges;
  edges.reserve(static_cast<std::size_t>(nf) * 3);
  for (Eigen::Index f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      int a = F(f, k), b = F(f, (k + 1) % 3);
      edges.push_back({std::min(a, b), std::max(a, b), static_cast<int>(f)});
    }
  std::sort(edges.begin(), edges.end());
  std::vector<std::string> boundary, nonmanifold;
  std::size_t nboundary = 0, nnonmanifold = 0;
  std::vector<int> rim;  // vertices of boundary edges
  UnionFind faces(static_cast<int>(nf));
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j][0] == edges[i][0] && edges[j][1] == edges[i][1]) ++j;
    const std::string name = std::to_string(edges[i][0]) + "-" + std::to_string(edges[i][1]);
    if (j - i == 1) {
      if (boundary.size() < 5) boundary.push_back(name);
      ++nboundary;
      rim.push_back(edges[i][0]);
      rim.push_back(edges[i][1]);
    } else if (j - i > 2) {
      if (nonmanifold.size() < 5)
        nonmanifold.push_back(name + " (" + std::to_string(j - i) + " triangles)");
      ++nnonmanifold;
    }
    for (std::size_t k = i + 1; k < j; ++k) faces.unite(edges[i][2], edges[k][2]);
    i = j;
  }
  if (nnonmanifold)
    throw Error("surface is not a 2-manifold: " + std::to_string(nnonmanifold) +
                " edge(s) shared by more than two triangles: " + list(nonmanifold, nnonmanifold));
  if (nboundary)
    throw Error("surface is not closed: " + std::to_string(nboundary) +
                " boundary edge(s) (used by one triangle): " + list(boundary, nboundary) +
                near_copies(V, rim));

  // Components (through shared edges).
  {
    std::vector<int> roots;
    for (Eigen::Index f = 0; f < nf; ++f)
      if (faces.find(static_cast<int>(f)) == f) roots.push_back(static_cast<int>(f));
    if (roots.size() > 1) {
      std::vector<std::size_t> size(roots.size(), 0);
      for (Eigen::Index f = 0; f < nf; ++f) {
        int r = faces.find(static_cast<int>(f));
        size[std::lower_bound(roots.begin(), roots.end(), r) - roots.begin()]++;
      }
      std::vector<std::string> sizes;
      for (std::size_t i = 0; i < size.size() && i < 5; ++i)
        sizes.push_back(std::to_string(size[i]));
      throw Error("surface is not connected: " + std::to_string(roots.size()) +
                  " connected components (triangles per component: " + list(sizes, size.size()) +
                  ")");
    }
  }

  // Non-manifold vertices: the triangles around a vertex must form one fan
  // (connected through edges incident to that vertex).
  {
    std::vector<std::vector<int>> around(static_cast<std::size_t>(n));
    for (Eigen::Index f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k) around[F(f, k)].push_back(static_cast<int>(f));
    std::vector<std::string> bad;
    std::size_t count = 0;
    for (int v = 0; v < n; ++v) {
      const auto& tris = around[v];
      const int m = static_cast<int>(tris.size());
      // Each triangle at v has two other vertices; link triangles sharing one.
      std::vector<std::array<int, 2>> other(static_cast<std::size_t>(m));
      for (int t = 0; t < m; ++t) {
        int c = 0;
        for (int k = 0; k < 3; ++k)
          if (F(tris[t], k) != v) other[t][c++] = F(tris[t], k);
      }
      UnionFind fan(m);
      for (int a = 0; a < m; ++a)
        for (int b = a + 1; b < m; ++b)
          for (int x : other[a])
            if (x == other[b][0] || x == other[b][1]) fan.unite(a, b);
      bool one = true;
      for (int a = 1; a < m; ++a)
        if (fan.find(a) != 0) one = false;
      if (!one) {
        if (bad.size() < 5) bad.push_back(std::to_string(v));
        ++count;
      }
    }
    if (count)
      throw Error(
          "surface is not a 2-manifold: " + std::to_string(count) +
          " non-manifold vertex(es) (triangle fans touching at one vertex): " + list(bad, count));
  }
}

}  // namespace foldkit
