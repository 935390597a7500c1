#include "mesh/edge_topology.hpp"

#include <algorithm>
#include <string>

#include "core/error.hpp"
#include "mesh/union_find.hpp"

namespace foldkit {

namespace {

// Stable counting sort of the half-edge ids `in` by key[h] in 0..n-1.
void counting_sort(const std::vector<int>& in, const std::vector<int>& key, int n,
                   std::vector<int>& out) {
  std::vector<int> start(static_cast<std::size_t>(n) + 1, 0);
  for (int h : in) ++start[key[h] + 1];
  for (int v = 0; v < n; ++v) start[v + 1] += start[v];
  out.resize(in.size());
  for (int h : in) out[start[key[h]]++] = h;
}

}  // namespace

EdgeTopology edge_topology(const Tris& F) {
  EdgeTopology t;
  const int nf = static_cast<int>(F.rows());
  const int nh = 3 * nf;

  // Half-edge h = 3 f + k runs F(f,k) -> F(f,(k+1)%3); lo/hi its ends.
  std::vector<int> lo(static_cast<std::size_t>(nh)), hi(static_cast<std::size_t>(nh));
  int nv = 0;
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, k), b = F(f, (k + 1) % 3);
      if (a < 0)
        throw Error("triangle " + std::to_string(f) + " has negative vertex index " +
                    std::to_string(a));
      lo[3 * f + k] = std::min(a, b);
      hi[3 * f + k] = std::max(a, b);
      nv = std::max(nv, a + 1);
    }
  t.num_vertices = nv;
  {
    std::vector<char> used(static_cast<std::size_t>(nv), 0);
    for (int h = 0; h < nh; ++h) used[lo[h]] = used[hi[h]] = 1;
    for (char u : used) t.used_vertices += u;
  }

  // Sort half-edges by (lo, hi, h): LSD radix, by hi then stably by lo.
  std::vector<int> order(static_cast<std::size_t>(nh)), by_hi;
  for (int h = 0; h < nh; ++h) order[h] = h;
  counting_sort(order, hi, nv, by_hi);
  counting_sort(by_hi, lo, nv, order);

  // Group equal keys into edges.
  std::vector<int> ends;
  ends.reserve(static_cast<std::size_t>(nh));  // 2 per edge; #E <= nh / 2 on most meshes
  t.offset.reserve(static_cast<std::size_t>(nh) / 2 + 2);
  t.face.resize(static_cast<std::size_t>(nh));
  t.local.resize(static_cast<std::size_t>(nh));
  t.forward.resize(static_cast<std::size_t>(nh));
  for (int s = 0; s < nh; ++s) {
    const int h = order[s];
    if (s == 0 || lo[h] != lo[order[s - 1]] || hi[h] != hi[order[s - 1]]) {
      t.offset.push_back(s);
      ends.push_back(lo[h]);
      ends.push_back(hi[h]);
    }
    t.face[s] = h / 3;
    t.local[s] = static_cast<char>(h % 3);
    t.forward[s] = F(h / 3, h % 3) < F(h / 3, (h % 3 + 1) % 3);
  }
  t.offset.push_back(nh);
  const Eigen::Index ne = static_cast<Eigen::Index>(t.offset.size()) - 1;
  t.edges = Eigen::Map<const Edges>(ends.data(), ne, 2);

  // Incidence classes, orientation, components.
  t.agree.assign(static_cast<std::size_t>(ne), 0);
  UnionFind faces(nf);
  for (Eigen::Index e = 0; e < ne; ++e) {
    const int b = t.offset[e], m = t.incidence(e);
    if (m == 1) {
      ++t.boundary;
      t.agree[e] = 1;
    } else if (m == 2) {
      ++t.manifold;
      t.agree[e] = t.forward[b] != t.forward[b + 1];
      t.misoriented += !t.agree[e];
    } else {
      ++t.nonmanifold;
    }
    for (int s = b + 1; s < b + m; ++s) faces.unite(t.face[b], t.face[s]);
  }
  // Roots are the lowest triangle of their set (UnionFind), so a root is
  // met before the rest of its component.
  t.component.resize(static_cast<std::size_t>(nf));
  for (int f = 0; f < nf; ++f) {
    const int r = faces.find(f);
    if (r == f) {
      t.component[f] = static_cast<int>(t.component_size.size());
      t.component_size.push_back(0);
    } else {
      t.component[f] = t.component[r];
    }
    ++t.component_size[t.component[f]];
  }
  return t;
}

std::vector<int> vertex_fans(const Tris& F, const EdgeTopology& topo) {
  // Corner 3 f + k is vertex F(f,k) of triangle f. Two triangles on edge
  // {a, b} are in one fan at a and in one fan at b: unite their corners at
  // both ends. Every set then holds corners of a single vertex.
  const int nf = static_cast<int>(F.rows());
  UnionFind corners(3 * nf);
  auto corner = [&](int s, int v) {
    const int f = topo.face[s], k = topo.local[s];
    return F(f, k) == v ? 3 * f + k : 3 * f + (k + 1) % 3;
  };
  for (Eigen::Index e = 0; e < topo.num_edges(); ++e) {
    const int b = topo.offset[e], end = topo.offset[e + 1];
    const int a = topo.edges(e, 0), c = topo.edges(e, 1);
    for (int s = b + 1; s < end; ++s) {
      corners.unite(corner(b, a), corner(s, a));
      corners.unite(corner(b, c), corner(s, c));
    }
  }
  std::vector<int> fans(static_cast<std::size_t>(topo.num_vertices), 0);
  for (int i = 0; i < 3 * nf; ++i)
    if (corners.find(i) == i) ++fans[F(i / 3, i % 3)];
  return fans;
}

}  // namespace foldkit
