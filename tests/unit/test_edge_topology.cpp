// Edge topology (mesh/edge_topology.hpp) and union-find on small triangle
// lists whose edges, incidences, orientations, components and vertex fans
// are counted by hand.
#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "core/error.hpp"
#include "mesh/edge_topology.hpp"
#include "mesh/union_find.hpp"

using namespace foldkit;

namespace {

Tris tris(const std::vector<std::array<int, 3>>& t) {
  Tris F(static_cast<Eigen::Index>(t.size()), 3);
  for (std::size_t i = 0; i < t.size(); ++i)
    for (int k = 0; k < 3; ++k) F(static_cast<Eigen::Index>(i), k) = t[i][k];
  return F;
}

// Outward tetrahedron on vertices o..o+3: every edge in two triangles that
// traverse it in opposite directions.
std::vector<std::array<int, 3>> tet(int o) {
  return {{o, o + 2, o + 1}, {o, o + 1, o + 3}, {o, o + 3, o + 2}, {o + 1, o + 2, o + 3}};
}

std::vector<std::array<int, 2>> edge_list(const EdgeTopology& t) {
  std::vector<std::array<int, 2>> e;
  for (Eigen::Index i = 0; i < t.num_edges(); ++i) e.push_back({t.edges(i, 0), t.edges(i, 1)});
  return e;
}

std::vector<int> faces_of(const EdgeTopology& t, Eigen::Index e) {
  return {t.face.begin() + t.offset[e], t.face.begin() + t.offset[e + 1]};
}

std::vector<int> agree_of(const EdgeTopology& t) {
  return {t.agree.begin(), t.agree.end()};
}

}  // namespace

TEST(UnionFind, RootIsSmallestMemberWhateverTheOrder) {
  UnionFind u(6);
  EXPECT_TRUE(u.unite(5, 3));
  EXPECT_TRUE(u.unite(3, 4));
  EXPECT_FALSE(u.unite(4, 5));
  EXPECT_TRUE(u.unite(2, 0));
  EXPECT_EQ(u.find(5), 3);
  EXPECT_EQ(u.find(4), 3);
  EXPECT_EQ(u.find(2), 0);
  EXPECT_EQ(u.find(1), 1);
  EXPECT_TRUE(u.unite(4, 1));
  EXPECT_EQ(u.find(5), 1);
  EXPECT_EQ(u.size(), 6);
}

TEST(EdgeTopology, TetrahedronSurface) {
  const Tris F = tris(tet(0));
  const EdgeTopology t = edge_topology(F);
  using E = std::vector<std::array<int, 2>>;
  EXPECT_EQ(edge_list(t), (E{{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}));
  EXPECT_EQ(t.offset, (std::vector<int>{0, 2, 4, 6, 8, 10, 12}));
  // Triangles 0 (0,2,1), 1 (0,1,3), 2 (0,3,2), 3 (1,2,3).
  EXPECT_EQ(faces_of(t, 0), (std::vector<int>{0, 1}));  // 0-1
  EXPECT_EQ(faces_of(t, 1), (std::vector<int>{0, 2}));  // 0-2
  EXPECT_EQ(faces_of(t, 2), (std::vector<int>{1, 2}));  // 0-3
  EXPECT_EQ(faces_of(t, 3), (std::vector<int>{0, 3}));  // 1-2
  EXPECT_EQ(faces_of(t, 4), (std::vector<int>{1, 3}));  // 1-3
  EXPECT_EQ(faces_of(t, 5), (std::vector<int>{2, 3}));  // 2-3
  // Edge 0-1: triangle 0 runs 1 -> 0 (k = 2), triangle 1 runs 0 -> 1 (k = 0).
  EXPECT_EQ(t.forward[0], 0);
  EXPECT_EQ(t.local[0], 2);
  EXPECT_EQ(t.forward[1], 1);
  EXPECT_EQ(t.local[1], 0);
  EXPECT_EQ(agree_of(t), (std::vector<int>{1, 1, 1, 1, 1, 1}));
  EXPECT_EQ(t.boundary, 0);
  EXPECT_EQ(t.manifold, 6);
  EXPECT_EQ(t.nonmanifold, 0);
  EXPECT_EQ(t.misoriented, 0);
  EXPECT_EQ(t.num_components(), 1);
  EXPECT_EQ(t.component, (std::vector<int>{0, 0, 0, 0}));
  EXPECT_EQ(t.component_size, (std::vector<long long>{4}));
  EXPECT_EQ(t.num_vertices, 4);
  EXPECT_EQ(t.used_vertices, 4);
  EXPECT_EQ(vertex_fans(F, t), (std::vector<int>{1, 1, 1, 1}));
}

TEST(EdgeTopology, SingleTriangleHasThreeBoundaryEdges) {
  const Tris F = tris({{2, 0, 1}});
  const EdgeTopology t = edge_topology(F);
  using E = std::vector<std::array<int, 2>>;
  EXPECT_EQ(edge_list(t), (E{{0, 1}, {0, 2}, {1, 2}}));
  EXPECT_EQ(t.offset, (std::vector<int>{0, 1, 2, 3}));
  // 2 -> 0 is k = 0, 0 -> 1 is k = 1, 1 -> 2 is k = 2.
  EXPECT_EQ((std::vector<int>(t.local.begin(), t.local.end())), (std::vector<int>{1, 0, 2}));
  EXPECT_EQ((std::vector<int>(t.forward.begin(), t.forward.end())), (std::vector<int>{1, 0, 1}));
  EXPECT_EQ(agree_of(t), (std::vector<int>{1, 1, 1}));
  EXPECT_EQ(t.boundary, 3);
  EXPECT_EQ(t.manifold, 0);
  EXPECT_EQ(t.nonmanifold, 0);
  EXPECT_EQ(t.num_components(), 1);
  EXPECT_EQ(vertex_fans(F, t), (std::vector<int>{1, 1, 1}));
}

TEST(EdgeTopology, TwoDisjointTetrahedraAreTwoComponentsNumberedByLowestTriangle) {
  // Interleaved: rows 0, 2, 4, 6 are the tet on 0..3, rows 1, 3, 5, 7 the
  // tet on 4..7.
  const auto a = tet(0), b = tet(4);
  const Tris F = tris({a[0], b[0], a[1], b[1], a[2], b[2], a[3], b[3]});
  const EdgeTopology t = edge_topology(F);
  EXPECT_EQ(t.num_edges(), 12);
  EXPECT_EQ(t.manifold, 12);
  EXPECT_EQ(t.boundary, 0);
  EXPECT_EQ(t.misoriented, 0);
  EXPECT_EQ(t.num_components(), 2);
  EXPECT_EQ(t.component, (std::vector<int>{0, 1, 0, 1, 0, 1, 0, 1}));
  EXPECT_EQ(t.component_size, (std::vector<long long>{4, 4}));
  // Edge 4-5 (row 6): second tet's triangles 0 and 1, i.e. rows 1 and 3.
  EXPECT_EQ(t.edges(6, 0), 4);
  EXPECT_EQ(t.edges(6, 1), 5);
  EXPECT_EQ(faces_of(t, 6), (std::vector<int>{1, 3}));
}

TEST(EdgeTopology, FlippedTriangleDisagreesOnItsThreeEdges) {
  auto t4 = tet(0);
  t4[3] = {1, 3, 2};  // reversed
  const Tris F = tris(t4);
  const EdgeTopology t = edge_topology(F);
  // Edges 0-1, 0-2, 0-3 untouched; 1-2, 1-3, 2-3 are those of the flipped one.
  EXPECT_EQ(agree_of(t), (std::vector<int>{1, 1, 1, 0, 0, 0}));
  EXPECT_EQ(t.manifold, 6);
  EXPECT_EQ(t.misoriented, 3);
  EXPECT_EQ(t.boundary, 0);
  EXPECT_EQ(t.num_components(), 1);
}

TEST(EdgeTopology, FinOfThreeTrianglesOnOneEdgeIsNonManifold) {
  const Tris F = tris({{0, 1, 2}, {1, 0, 3}, {0, 1, 4}});
  const EdgeTopology t = edge_topology(F);
  using E = std::vector<std::array<int, 2>>;
  EXPECT_EQ(edge_list(t), (E{{0, 1}, {0, 2}, {0, 3}, {0, 4}, {1, 2}, {1, 3}, {1, 4}}));
  EXPECT_EQ(t.incidence(0), 3);
  EXPECT_EQ(faces_of(t, 0), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(agree_of(t), (std::vector<int>{0, 1, 1, 1, 1, 1, 1}));
  EXPECT_EQ(t.nonmanifold, 1);
  EXPECT_EQ(t.boundary, 6);
  EXPECT_EQ(t.manifold, 0);
  EXPECT_EQ(t.misoriented, 0);  // counted on manifold edges only
  EXPECT_EQ(t.num_components(), 1);
  // All three triangles share edge 0-1, so one fan at 0 and at 1.
  EXPECT_EQ(vertex_fans(F, t), (std::vector<int>{1, 1, 1, 1, 1}));
}

TEST(EdgeTopology, BowtieVertexJoinsTwoFans) {
  // Two tetrahedra sharing vertex 0 only: edge-manifold, but vertex 0 has
  // two fans and the triangles form two edge-connected components.
  auto a = tet(0), b = tet(3);
  for (auto& tri : b)
    for (int& v : tri)
      if (v == 3) v = 0;
  a.insert(a.end(), b.begin(), b.end());
  const Tris F = tris(a);
  const EdgeTopology t = edge_topology(F);
  EXPECT_EQ(t.num_edges(), 12);
  EXPECT_EQ(t.manifold, 12);
  EXPECT_EQ(t.num_components(), 2);
  EXPECT_EQ(t.used_vertices, 7);
  EXPECT_EQ(vertex_fans(F, t), (std::vector<int>{2, 1, 1, 1, 1, 1, 1}));
}

TEST(EdgeTopology, OpenFanAndUnusedVertex) {
  // Two triangles around vertex 0 sharing edge 0-2; vertex 4 is unused.
  const Tris F = tris({{0, 1, 2}, {0, 2, 3}, {3, 5, 0}});
  const EdgeTopology t = edge_topology(F);
  // Edges 0-1, 0-2, 0-3, 0-5, 1-2, 2-3, 3-5; 0-2 and 0-3 are shared.
  EXPECT_EQ(t.num_edges(), 7);
  EXPECT_EQ(t.boundary, 5);
  EXPECT_EQ(t.manifold, 2);
  EXPECT_EQ(t.misoriented, 0);
  EXPECT_EQ(t.num_vertices, 6);
  EXPECT_EQ(t.used_vertices, 5);
  EXPECT_EQ(vertex_fans(F, t), (std::vector<int>{1, 1, 1, 1, 0, 1}));
}

TEST(EdgeTopology, TriangleRepeatingAVertexListsItTwiceOnItsEdge) {
  // (0, 0, 1): half-edges 0->0, 0->1, 1->0.
  const Tris F = tris({{0, 0, 1}});
  const EdgeTopology t = edge_topology(F);
  using E = std::vector<std::array<int, 2>>;
  EXPECT_EQ(edge_list(t), (E{{0, 0}, {0, 1}}));
  EXPECT_EQ(faces_of(t, 1), (std::vector<int>{0, 0}));
  EXPECT_EQ(t.boundary, 1);
  EXPECT_EQ(t.manifold, 1);
  EXPECT_EQ(t.misoriented, 0);  // 0->1 and 1->0
  EXPECT_EQ(t.num_components(), 1);
}

TEST(EdgeTopology, EmptyAndNegativeIndex) {
  const EdgeTopology t = edge_topology(Tris(0, 3));
  EXPECT_EQ(t.num_edges(), 0);
  EXPECT_EQ(t.offset, (std::vector<int>{0}));
  EXPECT_EQ(t.num_components(), 0);
  EXPECT_EQ(t.num_vertices, 0);
  EXPECT_THROW(edge_topology(tris({{0, 1, 2}, {0, -1, 2}})), Error);
}

TEST(EdgeTopology, WheelOfTwentyTrianglesSortsALargeBucket) {
  // Triangle j = (0, j+1, j%20 + 2 wrapped to 1..20), rows in reverse order
  // (row r holds triangle 19 - r): vertex 0's bucket has 40 half-edges, more
  // than the insertion-sort limit.
  std::vector<std::array<int, 3>> w;
  for (int j = 19; j >= 0; --j) w.push_back({0, j + 1, (j + 1) % 20 + 1});
  const Tris F = tris(w);
  const EdgeTopology t = edge_topology(F);
  EXPECT_EQ(t.num_edges(), 40);  // 20 spokes 0-v, 20 rim edges
  for (int v = 1; v <= 20; ++v) {
    EXPECT_EQ(t.edges(v - 1, 0), 0);
    EXPECT_EQ(t.edges(v - 1, 1), v);
  }
  // Spoke 0-1: triangles 0 (row 19) and 19 (row 0).
  EXPECT_EQ(faces_of(t, 0), (std::vector<int>{0, 19}));
  // Spoke 0-5: triangle 4 = (0,5,6) in row 15 runs 0 -> 5, triangle 3 =
  // (0,4,5) in row 16 runs 5 -> 0.
  EXPECT_EQ(faces_of(t, 4), (std::vector<int>{15, 16}));
  EXPECT_EQ(t.forward[t.offset[4]], 1);
  EXPECT_EQ(t.forward[t.offset[4] + 1], 0);
  EXPECT_EQ(t.edges(20, 0), 1);  // rim, after the spokes
  EXPECT_EQ(t.edges(20, 1), 2);
  EXPECT_EQ(t.boundary, 20);
  EXPECT_EQ(t.manifold, 20);
  EXPECT_EQ(t.misoriented, 0);
  EXPECT_EQ(t.num_components(), 1);
  EXPECT_EQ(vertex_fans(F, t), std::vector<int>(21, 1));
}
