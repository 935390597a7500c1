#include "mesh/edge_topology.hpp"

#include <algorithm>
#include <string>
#include <tuple>
#include <utility>

#include "core/error.hpp"
#include "mesh/union_find.hpp"

namespace foldkit {

EdgeTopology edge_topology(const Tris& F) {
  EdgeTopology t;
  const int nf = static_cast<int>(F.rows());
  const int nh = 3 * nf;

  // Half-edge h = 3 f + k runs F(f,k) -> F(f,(k+1)%3). Every vertex is the
  // tail of a half-edge, so tails give the index range.
  int nv = 0;
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, k);
      if (a < 0)
        throw Error("triangle " + std::to_string(f) + " has negative vertex index " +
                    std::to_string(a));
      nv = std::max(nv, a + 1);
    }
  t.num_vertices = nv;

  // Counting sort by the lower end into buckets start[v] .. start[v+1]-1,
  // in half-edge order within a bucket. Each slot gets the upper end (hi,
  // a temporary) and the code 2 h + forward (in `face` until decoded), so
  // sorting and grouping stream through memory instead of looking half-edges
  // up in F, which costs a cache miss per access on a surface whose vertex
  // numbers are scattered. Memory is the cost on large surfaces (fresh
  // pages fault in), so no array beyond these is allocated.
  std::vector<int> start(static_cast<std::size_t>(nv) + 1, 0);
  {
    // One spare entry: without it GCC 12 -O3 warns (-Wfree-nonheap-object, a
    // false positive) when nv may be 0.
    std::vector<unsigned char> used(static_cast<std::size_t>(nv) + 1, 0);
    for (int f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k) {
        const int a = F(f, k), b = F(f, (k + 1) % 3);
        ++start[std::min(a, b) + 1];
        used[a] = 1;
      }
    t.used_vertices = std::count(used.begin(), used.end(), 1);
  }
  for (int v = 0; v < nv; ++v) start[v + 1] += start[v];
  std::vector<int> hi(static_cast<std::size_t>(nh));
  std::vector<int>& code = t.face;
  code.resize(static_cast<std::size_t>(nh));
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, k), b = F(f, (k + 1) % 3), h = 3 * f + k;
      const int s = start[std::min(a, b)]++;  // start[v] becomes the end of bucket v
      hi[s] = std::max(a, b);
      code[s] = 2 * h + (a < b);
    }
  for (int v = nv; v > 0; --v) start[v] = start[v - 1];
  start[0] = 0;

  // Then by (hi, code) within each bucket: a handful of slots (about twice
  // the vertex degree) at most vertices, so insertion sort; a sort of
  // pairs for the rare large bucket.
  std::vector<std::pair<int, int>> big;
  for (int v = 0; v < nv; ++v) {
    const int b = start[v], e = start[v + 1];
    if (e - b > 16) {
      big.clear();
      for (int s = b; s < e; ++s) big.emplace_back(hi[s], code[s]);
      std::sort(big.begin(), big.end());
      for (int s = b; s < e; ++s) std::tie(hi[s], code[s]) = big[s - b];
      continue;
    }
    for (int i = b + 1; i < e; ++i) {
      const int x = hi[i], c = code[i];
      int j = i;
      for (; j > b && (hi[j - 1] > x || (hi[j - 1] == x && code[j - 1] > c)); --j) {
        hi[j] = hi[j - 1];
        code[j] = code[j - 1];
      }
      hi[j] = x;
      code[j] = c;
    }
  }

  // Group equal keys into edges: count, then fill arrays of exact size.
  Eigen::Index ne = 0;
  for (int v = 0; v < nv; ++v)
    for (int s = start[v]; s < start[v + 1]; ++s) ne += s == start[v] || hi[s] != hi[s - 1];
  t.edges.resize(ne, 2);
  t.offset.resize(static_cast<std::size_t>(ne) + 1);
  t.local.resize(static_cast<std::size_t>(nh));
  t.forward.resize(static_cast<std::size_t>(nh));
  Eigen::Index e = 0;
  for (int v = 0; v < nv; ++v)
    for (int s = start[v]; s < start[v + 1]; ++s) {
      if (s == start[v] || hi[s] != hi[s - 1]) {
        t.offset[e] = s;
        t.edges(e, 0) = v;
        t.edges(e, 1) = hi[s];
        ++e;
      }
      const int h = code[s] >> 1;
      t.forward[s] = static_cast<char>(code[s] & 1);
      t.local[s] = static_cast<char>(h % 3);
      t.face[s] = h / 3;  // decodes `code` in place
    }
  t.offset[ne] = nh;
  hi = {};
  start = {};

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
  // Corners of slot s's triangle at the edge's lower and upper end: the
  // half-edge's tail is the lower end when it runs forward.
  auto corners_of = [&](int s) {
    const int f = topo.face[s], k = topo.local[s];
    const int tail = 3 * f + k, head = 3 * f + (k + 1) % 3;
    return topo.forward[s] ? std::pair{tail, head} : std::pair{head, tail};
  };
  for (Eigen::Index e = 0; e < topo.num_edges(); ++e) {
    const int b = topo.offset[e], end = topo.offset[e + 1];
    const auto [lo0, hi0] = corners_of(b);
    for (int s = b + 1; s < end; ++s) {
      const auto [lo, hi] = corners_of(s);
      corners.unite(lo0, lo);
      corners.unite(hi0, hi);
    }
  }
  std::vector<int> fans(static_cast<std::size_t>(topo.num_vertices), 0);
  for (int i = 0; i < 3 * nf; ++i)
    if (corners.find(i) == i) ++fans[F(i / 3, i % 3)];
  return fans;
}

}  // namespace foldkit
