// mesh_compare and json_compare: identical inputs agree, a perturbation
// beyond the tolerance is reported with its location, within it passes.
#include <gtest/gtest.h>

#include "compare/json_compare.hpp"
#include "compare/mesh_compare.hpp"

using namespace foldkit;
using json = nlohmann::ordered_json;

namespace {
Mesh small_mesh() {
  Mesh m;
  m.points.resize(4, 3);
  m.points << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  m.cells.resize(1, 4);
  m.cells << 0, 1, 2, 3;
  m.point_data["velocity"] = DataArray{3, std::vector<double>(12, 0.25)};
  m.cell_data["growth_mask"] = DataArray{1, {1.0}};
  m.set_field("GA", 29);
  return m;
}
bool mentions(const std::vector<std::string>& reports, const std::string& s) {
  for (const auto& r : reports)
    if (r.find(s) != std::string::npos) return true;
  return false;
}
}  // namespace

TEST(MeshCompare, IdenticalMeshesAgree) {
  Mesh a = small_mesh();
  EXPECT_TRUE(mesh_compare(a, a, {0, 0}).same());
}

TEST(MeshCompare, PerturbationBeyondToleranceIsNamed) {
  Mesh a = small_mesh(), b = small_mesh();
  b.point_data["velocity"](2, 1) = 0.25 * (1 + 1e-6);
  MeshComparison r = mesh_compare(a, b, {1e-9, 0});
  EXPECT_FALSE(r.same());
  EXPECT_EQ(r.differences, 1u);
  EXPECT_TRUE(mentions(r.reports, "point array 'velocity' [2][1]")) << r.reports[0];
  EXPECT_TRUE(mesh_compare(a, b, {1e-5, 0}).same());
  EXPECT_TRUE(mesh_compare(a, b, {0, 1e-6}).same());
}

TEST(MeshCompare, StructureFieldsAndCells) {
  Mesh a = small_mesh(), b = small_mesh();
  b.set_field("GA", 30);
  b.cells(0, 3) = 2;
  b.cell_data.erase("growth_mask");
  b.point_data["extra"] = DataArray{1, std::vector<double>(4, 0)};
  MeshComparison r = mesh_compare(a, b, {1e-6, 1e-6});
  EXPECT_EQ(r.differences, 4u);
  EXPECT_TRUE(mentions(r.reports, "field array 'GA'"));
  EXPECT_TRUE(mentions(r.reports, "cells: 1 of 1 differ"));
  EXPECT_TRUE(mentions(r.reports, "'growth_mask' is only in the first mesh"));
  EXPECT_TRUE(mentions(r.reports, "'extra' is only in the second mesh"));
  MeshComparison ig = mesh_compare(a, b, {1e-6, 1e-6}, 10, {"GA", "growth_mask", "extra"});
  EXPECT_EQ(ig.differences, 1u);  // the cell remains
  Mesh c = small_mesh();
  c.points.conservativeResize(3, 3);
  EXPECT_TRUE(mentions(mesh_compare(a, c, {0, 0}).reports, "points: 4 vs 3"));
}

TEST(JsonCompare, NumbersWithinToleranceAndPaths) {
  json a = json::parse(R"({"gi": 1.25, "bands": [{"k": 1, "power": 3.5}, {"k": 2, "power": 10.0}],
                           "name": "demo", "ok": true, "n": 12})");
  EXPECT_TRUE(json_compare(a, a, {0, 0}).same());
  json b = a;
  b["bands"][1]["power"] = 10.0 * (1 + 1e-7);
  EXPECT_TRUE(json_compare(a, b, {1e-6, 0}).same());
  JsonComparison r = json_compare(a, b, {1e-9, 0});
  ASSERT_EQ(r.differences, 1u);
  EXPECT_EQ(r.reports[0].rfind(".bands[1].power: ", 0), 0u) << r.reports[0];
  // Key order does not matter; integers compare with floats numerically.
  json c = json::parse(R"({"n": 12.0, "ok": true, "name": "demo", "gi": 1.25,
                           "bands": [{"power": 3.5, "k": 1}, {"k": 2, "power": 10.0}]})");
  EXPECT_TRUE(json_compare(a, c, {0, 0}).same());
}

TEST(JsonCompare, StructuralMismatches) {
  json a = json::parse(R"({"x": [1, 2, 3], "s": "a", "o": {"p": 1}, "t": 1})");
  json b = json::parse(R"({"x": [1, 2], "s": "b", "o": {"q": 1}, "t": "1"})");
  JsonComparison r = json_compare(a, b, {0.5, 0.5});
  EXPECT_TRUE(mentions(r.reports, ".x: array of 3 vs 2 elements"));
  EXPECT_TRUE(mentions(r.reports, ".s: \"a\" vs \"b\""));
  EXPECT_TRUE(mentions(r.reports, ".o.p: only in the first file"));
  EXPECT_TRUE(mentions(r.reports, ".o.q: only in the second file"));
  EXPECT_TRUE(mentions(r.reports, ".t: number 1 vs string"));
  EXPECT_EQ(r.differences, 5u);
  EXPECT_EQ(json_compare(a, b, {0, 0}, 10, {".x", "s", ".o", "t"}).differences, 0u);
  // Paths at the root of arrays and of odd member names stay jq-readable.
  JsonComparison root =
      json_compare(json::parse("[1, {\"a b\": 2}]"), json::parse("[1, {\"a b\": 3}]"), {0, 0});
  ASSERT_EQ(root.differences, 1u);
  EXPECT_EQ(root.reports[0].rfind(".[1][\"a b\"]: 2 vs 3", 0), 0u) << root.reports[0];
  EXPECT_TRUE(
      mentions(json_compare(json::parse("[1]"), json::parse("{}"), {0, 0}).reports, ".: array"));
}
