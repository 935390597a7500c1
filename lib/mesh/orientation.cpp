// Orientation repair applied on read.
//
// Tets: a negative tet gets its vertices 2 and 3 swapped; zero-volume tets
// are left as they are (mesh checks elsewhere decide whether they are fatal).
//
// Surfaces: never throws. Faces are walked breadth-first across manifold
// edges (edges shared by exactly two faces), component by component, in
// increasing face order, and flipped to agree with the seed face. Edges shared
// by more than two faces are not crossed, and a component that turns out
// non-orientable keeps the first orientation the walk gave each face: gi,
// spangy and other tools report such defects with their own messages. Then a
// closed, consistently oriented component is flipped as a whole if its
// enclosed volume is negative (so normals point outward); any other component
// keeps the orientation held by the majority of its faces in the input.
#include "mesh/orientation.hpp"

#include <algorithm>
#include <array>

#include <Eigen/Geometry>

#include "mesh/boundary.hpp"

namespace foldkit {

namespace {

std::size_t repair_tets(Mesh& m) {
  std::size_t flipped = 0;
  for (Eigen::Index t = 0; t < m.cells.rows(); ++t) {
    Eigen::Vector3d p[4];
    for (int k = 0; k < 4; ++k) p[k] = m.points.row(m.cells(t, k)).transpose();
    if (tet_volume(p[0], p[1], p[2], p[3]) < 0) {
      std::swap(m.cells(t, 2), m.cells(t, 3));
      ++flipped;
    }
  }
  return flipped;
}

struct HalfEdge {
  int a, b;  // sorted endpoints
  int face;
  bool forward;  // the face runs a -> b
  bool operator<(const HalfEdge& o) const {
    return a != o.a ? a < o.a : (b != o.b ? b < o.b : face < o.face);
  }
};

std::size_t repair_surface(Mesh& m) {
  const Eigen::Index nf = m.cells.rows();
  std::vector<HalfEdge> he;
  he.reserve(static_cast<std::size_t>(nf) * 3);
  for (Eigen::Index f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      int u = m.cells(f, k), v = m.cells(f, (k + 1) % 3);
      if (u == v) continue;  // degenerate face: no edge
      he.push_back({std::min(u, v), std::max(u, v), static_cast<int>(f), u < v});
    }
  std::sort(he.begin(), he.end());
  // Neighbours across manifold edges; `same` says whether both faces run the
  // edge in the same direction (then they disagree in orientation).
  struct Link {
    int other;
    bool same;
  };
  std::vector<std::vector<Link>> adj(static_cast<std::size_t>(nf));
  std::vector<char> face_on_open_edge(static_cast<std::size_t>(nf), 0);
  for (std::size_t i = 0; i < he.size();) {
    std::size_t j = i;
    while (j < he.size() && he[j].a == he[i].a && he[j].b == he[i].b) ++j;
    if (j - i == 2 && he[i].face != he[i + 1].face) {
      bool same = he[i].forward == he[i + 1].forward;
      adj[he[i].face].push_back({he[i + 1].face, same});
      adj[he[i + 1].face].push_back({he[i].face, same});
    } else {
      for (std::size_t q = i; q < j; ++q) face_on_open_edge[he[q].face] = 1;
    }
    i = j;
  }

  std::vector<int> comp(static_cast<std::size_t>(nf), -1);
  std::vector<char> flip(static_cast<std::size_t>(nf), 0);
  std::vector<int> queue;
  std::size_t flipped = 0;
  for (Eigen::Index seed = 0; seed < nf; ++seed) {
    if (comp[seed] >= 0) continue;
    const int id = static_cast<int>(seed);
    queue.assign(1, id);
    comp[seed] = id;
    bool consistent = true, closed = true;
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const int f = queue[q];
      if (face_on_open_edge[f]) closed = false;
      for (const Link& l : adj[f]) {
        const char want = static_cast<char>(flip[f] ^ (l.same ? 1 : 0));
        if (comp[l.other] < 0) {
          comp[l.other] = id;
          flip[l.other] = want;
          queue.push_back(l.other);
        } else if (flip[l.other] != want) {
          consistent = false;
        }
      }
    }
    bool invert = false;  // flip the whole component relative to the walk
    if (closed && consistent) {
      // Enclosed volume by the divergence theorem about a local origin.
      Eigen::Vector3d o = m.points.row(m.cells(queue[0], 0)).transpose();
      double vol = 0;
      for (int f : queue) {
        Eigen::Vector3d a = m.points.row(m.cells(f, 0)).transpose() - o;
        Eigen::Vector3d b = m.points.row(m.cells(f, 1)).transpose() - o;
        Eigen::Vector3d c = m.points.row(m.cells(f, 2)).transpose() - o;
        if (flip[f]) std::swap(b, c);
        vol += a.dot(b.cross(c));
      }
      invert = vol < 0;
    } else {
      std::size_t n_flip = 0;
      for (int f : queue) n_flip += flip[f] ? 1 : 0;
      invert = 2 * n_flip > queue.size();
    }
    for (int f : queue) {
      if ((flip[f] != 0) != invert) {
        std::swap(m.cells(f, 1), m.cells(f, 2));
        ++flipped;
      }
    }
  }
  return flipped;
}

}  // namespace

std::size_t repair_orientation(Mesh& m) {
  if (m.cells.rows() == 0) return 0;
  if (m.is_tet()) return repair_tets(m);
  if (m.is_surface()) return repair_surface(m);
  return 0;
}

}  // namespace foldkit
