// surface-check's report (lib/measure/surface_check_report) on surfaces
// whose counts are known by hand.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "measure/surface_check_report.hpp"

using namespace foldkit;

namespace {
// Two closed tets; the apex of B (0.2 0.2 0.1) pokes through A's face z = 0
// (triangle 0), so B's three side faces (5, 6, 7) cross it.
void two_tets(Points& V, Tris& F) {
  V.resize(8, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0.1, 0.1, -1, 0.4, 0.1, -1, 0.1, 0.4, -1, 0.2, 0.2, 0.1;
  F.resize(8, 3);
  F << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3, 4, 6, 5, 4, 5, 7, 4, 7, 6, 5, 6, 7;
}
}  // namespace

TEST(SurfaceCheckReport, IntersectingTetsAreCountedAndListed) {
  Points V;
  Tris F;
  two_tets(V, F);
  const SurfaceCheckReport r = surface_check_report(V, F, "two.off", 2);
  EXPECT_TRUE(r.manifold);
  ASSERT_TRUE(r.self_intersecting_pairs.has_value());
  EXPECT_EQ(*r.self_intersecting_pairs, 3u);
  ASSERT_EQ(r.pairs.size(), 2u);  // the first --list 2 of them
  EXPECT_EQ(r.pairs[0], (std::array<int, 2>{0, 5}));
  EXPECT_EQ(r.pairs[1], (std::array<int, 2>{0, 6}));
  EXPECT_TRUE(r.warnings.empty());
  const auto j = nlohmann::ordered_json::parse(surface_check_json("two.off", r));
  EXPECT_EQ(j.begin().key(), "input");
  EXPECT_EQ(j["input"], "two.off");
  EXPECT_EQ(j["vertices"], 8);
  EXPECT_EQ(j["edges"], 12);
  EXPECT_EQ(j["components"], 2);
  EXPECT_EQ(j["euler_characteristic"], 4);  // 8 - 12 + 8
  EXPECT_EQ(j["closed"], true);
  EXPECT_EQ(j["min_area_triangle"], 4);  // B's base, legs 0.3: area 0.045
  EXPECT_NEAR(j["min_triangle_area"].get<double>(), 0.045, 1e-12);
  EXPECT_EQ(j["self_intersecting_pairs"], 3);
  EXPECT_EQ(j["pairs"], nlohmann::ordered_json::parse("[[0,5],[0,6]]"));
}

TEST(SurfaceCheckReport, NonManifoldSurfacesAreNotCounted) {
  Points V;
  Tris F;
  two_tets(V, F);
  // A fin on edge (0, 1) of A: that edge is in three triangles.
  V.conservativeResize(9, 3);
  V.row(8) << 0.5, -1, 0;
  F.conservativeResize(9, 3);
  F.row(8) << 0, 1, 8;
  const SurfaceCheckReport r = surface_check_report(V, F, "fin.off", 10);
  EXPECT_FALSE(r.manifold);
  EXPECT_FALSE(r.self_intersecting_pairs.has_value());
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_EQ(r.warnings[0],
            "fin.off: not an oriented edge-manifold surface; self-intersections not counted");
  const auto j = nlohmann::ordered_json::parse(surface_check_json("fin.off", r));
  EXPECT_EQ(j["nonmanifold_edges"], 1);
  EXPECT_EQ(j["boundary_edges"], 2);  // the fin's two free edges
  EXPECT_TRUE(j["self_intersecting_pairs"].is_null());
  EXPECT_EQ(j["pairs"], nlohmann::ordered_json::array());
  EXPECT_EQ(j.size(), 16u);
}
