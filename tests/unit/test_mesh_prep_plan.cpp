// mesh-prep's decisions in lib/meshing/mesh_prep: option resolution per
// source, unit conversions, compaction of tet meshes, the summary text and
// JSON. Expected values are worked out by hand.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "io/mesh_io.hpp"
#include "meshing/mesh_prep.hpp"

using namespace foldkit;

namespace {
std::string usage_message(const MeshPrepArgs& a) {
  try {
    plan_mesh_prep(a);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "(no UsageError)";
}
}  // namespace

TEST(MeshPrepPlan, DefaultBrainWholeAndHalf) {
  MeshPrepArgs a;
  MeshPrepPlan p = plan_mesh_prep(a);
  EXPECT_EQ(p.source, "default brain");
  EXPECT_EQ(p.prepare.hemispheres, 2);
  EXPECT_EQ(p.prepare.midplane_axis, 1);
  EXPECT_EQ(p.prepare.midplane_offset, 0.0);
  EXPECT_TRUE(p.prepare.midplane_in_input_units);
  EXPECT_DOUBLE_EQ(p.tet.surface_spacing, 0.05);
  EXPECT_DOUBLE_EQ(p.tet.interior_spacing, 0.15);
  EXPECT_FALSE(p.spacing_given);
  a.half = true;
  a.midplane_axis = "z";  // ignored for the default brain
  p = plan_mesh_prep(a);
  EXPECT_EQ(p.source, "default brain (half)");
  EXPECT_EQ(p.prepare.hemispheres, 1);
  EXPECT_EQ(p.prepare.midplane_axis, 1);
  a.hemispheres = 2;
  EXPECT_EQ(usage_message(a), "--half gives one hemisphere; --hemispheres 2 contradicts it");
}

TEST(MeshPrepPlan, InputMidplaneAndHemispheres) {
  MeshPrepArgs a;
  a.input = "brain.vtu";
  a.midplane_axis = "x";
  a.midplane_offset = 0.25;
  MeshPrepPlan p = plan_mesh_prep(a);
  EXPECT_EQ(p.source, "brain.vtu");
  EXPECT_EQ(p.prepare.hemispheres, 1);  // an INPUT defaults to one
  EXPECT_EQ(p.prepare.midplane_axis, 0);
  EXPECT_EQ(p.prepare.midplane_offset, 0.25);
  EXPECT_FALSE(p.prepare.midplane_in_input_units);
  a.hemispheres = 2;
  EXPECT_EQ(plan_mesh_prep(a).prepare.hemispheres, 2);
  a.half = true;
  EXPECT_EQ(usage_message(a), "--half applies to the default brain only");
  a.half = false;
  a.midplane_axis = "w";
  EXPECT_EQ(usage_message(a), "--midplane-axis must be x, y or z, not 'w'");
}

TEST(MeshPrepPlan, SpacingsAndMasks) {
  MeshPrepArgs a;
  a.surface_spacing_mm = 5.9;  // 5.9 mm / 59 mm per unit = 0.1 model units
  a.interior_spacing = 0.08;   // below the surface spacing: raised to it
  a.optimise = false;
  a.sliver_bound_deg = 7;
  a.distance = DistanceMethod::Node;
  a.growth_mask = "basal";
  MeshPrepPlan p = plan_mesh_prep(a);
  EXPECT_NEAR(p.tet.surface_spacing, 0.1, 1e-15);
  EXPECT_NEAR(p.tet.interior_spacing, 0.1, 1e-15);
  EXPECT_FALSE(p.tet.optimise);
  EXPECT_EQ(p.tet.sliver_bound_deg, 7);
  EXPECT_TRUE(p.spacing_given);
  EXPECT_EQ(p.prepare.distance, DistanceMethod::Node);
  EXPECT_EQ(p.prepare.growth_mask, GrowthMask::Basal);
  MeshPrepArgs b;
  b.surface_spacing_given = true;
  EXPECT_TRUE(plan_mesh_prep(b).spacing_given);
  EXPECT_EQ(plan_mesh_prep(b).prepare.growth_mask, GrowthMask::Uniform);
}

TEST(MeshPrepPlan, UnitsOfSurfaces) {
  TetrahedraliseOptions o;
  o.surface_spacing = 0.1, o.interior_spacing = 0.3, o.fine_depth = 0.05, o.grading = 0.5;
  const TetrahedraliseOptions s = scale_lengths(o, 20);
  EXPECT_DOUBLE_EQ(s.surface_spacing, 2);
  EXPECT_DOUBLE_EQ(s.interior_spacing, 6);
  EXPECT_DOUBLE_EQ(s.fine_depth, 1);
  EXPECT_DOUBLE_EQ(s.grading, 0.5);  // dimensionless: unchanged
  // Centroid (1, 0.5, 0.5) of the points below; largest offsets 1, 3.5, 0.5.
  Points V(4, 3);
  V << 0, -2, 0, 2, -2, 1, 0, 4, 1, 2, 2, 0;
  EXPECT_DOUBLE_EQ(largest_half_extent(V), 3.5);
}

TEST(MeshPrepPlan, CompactTetMeshDropsUnusedNodesInOrder) {
  Points P(6, 3);
  for (int i = 0; i < 6; ++i) P.row(i) << i, 10 * i, 100 * i;
  Cells C(2, 4);
  C << 0, 2, 3, 5, 5, 3, 2, 0;  // nodes 1 and 4 unused
  Points V;
  Tets T;
  EXPECT_EQ(compact_tet_mesh(P, C, V, T), 2u);
  ASSERT_EQ(V.rows(), 4);
  EXPECT_EQ(V(1, 0), 2);    // old node 2
  EXPECT_EQ(V(3, 2), 500);  // old node 5
  Tets want(2, 4);
  want << 0, 1, 2, 3, 3, 2, 1, 0;
  EXPECT_EQ(T, want);
  C << 0, 1, 2, 3, 2, 3, 4, 5;
  EXPECT_EQ(compact_tet_mesh(P, C, V, T), 0u);
  EXPECT_EQ(V, P);
}

TEST(MeshPrepPlan, TetMeshInputIsUsedAsIsWithWarnings) {
  const std::string dir = std::filesystem::temp_directory_path() /
                          ("foldkit_mesh_prep_plan_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  Mesh m;
  m.points.resize(5, 3);
  m.points << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 9, 9, 9;  // node 4 unused
  m.cells.resize(1, 4);
  m.cells << 0, 1, 2, 3;
  const std::string path = dir + "/tet.vtu";
  write_mesh(m, path);
  MeshPrepArgs a;
  a.input = path;
  a.surface_spacing_given = true;
  std::vector<std::string> infos, warns;
  const TetMesh t = mesh_prep_input(
      plan_mesh_prep(a), [&](const std::string& s) { infos.push_back(s); },
      [&](const std::string& s) { warns.push_back(s); });
  EXPECT_EQ(t.V.rows(), 4);
  EXPECT_EQ(t.T.rows(), 1);
  EXPECT_TRUE(infos.empty());
  ASSERT_EQ(warns.size(), 2u);
  EXPECT_EQ(warns[0],
            "INPUT is a tet mesh, used as is: spacing options are ignored (--remesh meshes its "
            "boundary afresh at them)");
  EXPECT_EQ(warns[1], path + ": dropping 1 nodes used by no tetrahedron");
  std::filesystem::remove_all(dir);
}

TEST(MeshPrepPlan, SummaryAndReport) {
  PrepareReport r;
  r.nodes = 10, r.tets = 20, r.surface_triangles = 16, r.surface_nodes = 10, r.surface_euler = 2;
  r.mesh_spacing = 0.05;  // 2.95 mm at 59 mm per unit
  r.bll_model = 2, r.zoom22_mm = 29.5, r.volume_model = 4, r.volume_ml_at_bll59 = 57.5;
  MeshQuality q;
  q.min_dihedral_deg = 12.345, q.median_dihedral_deg = 70, q.max_dihedral_deg = 150;
  q.median_radius_edge = 0.7, q.max_radius_edge = 1.25, q.tets_below_10deg = 3;
  State s;
  s.cog = {1, 2, 3}, s.maxd = 2, s.hemispheres = 2;
  const auto lines = mesh_prep_summary(r, q, s, "out.vtu", 1.234);
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0],
            "10 nodes, 20 tets, 16 surface triangles (10 surface nodes, Euler characteristic 2)");
  EXPECT_EQ(lines[1],
            "a = 0.05000 model units (2.950 mm at 59 mm per unit); BLL 2.0000 model units = 59.0 "
            "mm at zoom 29.500 mm per unit; volume 57.50 ml at BLL 59 mm");
  EXPECT_EQ(lines[2],
            "quality: dihedral angle min 12.35, median 70.00, max 150.00 deg; radius-edge ratio "
            "median 0.700, max 1.250; 3 tets below 10 deg");
  EXPECT_EQ(lines[3], "hemispheres 2; wrote out.vtu in 1.23 s");
  const std::string text = mesh_prep_report_json("default brain", r, q, s, 1.5);
  ASSERT_EQ(text.back(), '\n');
  const auto j = nlohmann::ordered_json::parse(text);
  EXPECT_EQ(j.begin().key(), "source");
  EXPECT_EQ(j["source"], "default brain");
  EXPECT_EQ(j["tets"], 20);
  EXPECT_DOUBLE_EQ(j["mesh_spacing_mm"].get<double>(), 2.95);
  EXPECT_DOUBLE_EQ(j["bll_mm"].get<double>(), 59);               // 2 x 29.5
  EXPECT_DOUBLE_EQ(j["volume_input_units3"].get<double>(), 32);  // 4 x 2^3
  EXPECT_EQ(j["cog_input"], nlohmann::ordered_json({1.0, 2.0, 3.0}));
  EXPECT_EQ(j["long_axis"], nlohmann::ordered_json({1.0, 0.0, 0.0}));
  EXPECT_EQ(j["tets_below_10deg"], 3);
  EXPECT_EQ(j["seconds"], 1.5);
  EXPECT_EQ(j.size(), 25u);
}
