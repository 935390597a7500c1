// extract_surface: zoom to the BLL model, analytic area/volume of a box
// state, exact midplane cut and cap.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "core/error.hpp"
#include "mesh/surface_measures.hpp"
#include "model/extract_surface.hpp"
#include "model/growth_schedule.hpp"
#include "support/test_shapes.hpp"

using namespace foldkit;

namespace {
// A state whose tet mesh is the box [-1,1] x [-0.6,0.6] x [-0.5,0.5] (7 x 5 x
// 4 cubes; the plane x = 0.3 is off the grid), long axis x.
State box_state(double ga) {
  Mesh b = test_tet_box(7, 5, 4, {-1, -0.6, -0.5}, {1, 0.6, 0.5});
  State s;
  s.x = b.points;
  s.X = b.points;
  s.v = Points::Zero(b.num_points(), 3);
  s.y = Eigen::VectorXd::Zero(b.num_points());
  s.tets = b.cells;
  s.tet_normal = Points::Zero(b.num_cells(), 3);
  s.tet_normal.col(0).setOnes();
  s.growth_mask = Eigen::VectorXd::Ones(b.num_cells());
  s.ga = ga;
  s.t = t_of_ga(ga);
  s.mesh_spacing = 0.25;
  s.long_axis = Eigen::Vector3d::UnitX();
  return s;
}
}  // namespace

TEST(ExtractSurface, ZoomMakesTheBllEqualTheModel) {
  for (double ga : {22.0, 27.3, 34.0, 40.0})
    for (BllModel model : {BllModel::Wang, BllModel::Tallinen}) {
      State s = box_state(ga);
      // A rigid rotation and a stretch: the long axis goes with it.
      const Eigen::Matrix3d R =
          Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
      for (Eigen::Index i = 0; i < s.x.rows(); ++i)
        s.x.row(i) = (1.37 * R * s.x.row(i).transpose()).transpose();
      s.long_axis = R * Eigen::Vector3d::UnitX();
      ExtractOptions o;
      o.bll_model = model;
      Mesh m = extract_surface(s, o);
      const double want = bll_mm(model, ga);
      EXPECT_NEAR(extent_along(m.points, m.cells, s.long_axis), want, 1e-9 * want);
      EXPECT_EQ(m.field("bll_mm"), want);
      EXPECT_EQ(m.field("bll_model"), model == BllModel::Wang ? 0.0 : 1.0);
      EXPECT_NEAR(m.field("zoom"), want / (2 * 1.37), 1e-12 * want);
    }
}

TEST(ExtractSurface, BllModelChoice) {
  State s = box_state(30);
  EXPECT_EQ(effective_bll_model(s, {}), BllModel::Wang);
  s.params_set = true;
  s.params.bll_model = BllModel::Tallinen;
  EXPECT_EQ(effective_bll_model(s, {}), BllModel::Tallinen);
  EXPECT_NEAR(extract_surface(s).field("bll_mm"), bll_tallinen_mm(30), 1e-12);
  ExtractOptions o;
  o.bll_model = BllModel::Wang;  // explicit choice overrides the state's
  EXPECT_NEAR(extract_surface(s, o).field("bll_mm"), bll_wang_mm(30), 1e-12);
}

TEST(ExtractSurface, BoxAreaAndVolumeAreAnalytic) {
  State s = box_state(26);
  Mesh m = extract_surface(s);
  const double z = bll_wang_mm(26) / 2.0;
  EXPECT_EQ(boundary_edge_count(m.cells).boundary, 0);
  EXPECT_NEAR(m.field("area_mm2"), z * z * 2 * (2 * 1.2 + 2 * 1 + 1.2 * 1), 1e-9 * z * z);
  EXPECT_NEAR(m.field("volume_ml"), z * z * z * 2.4 / 1000, 1e-12 * z * z * z);
  EXPECT_EQ(m.field("cap_area_mm2"), 0.0);
  // Compacted: only the surface vertices (the grid has interior ones).
  EXPECT_EQ(m.num_points(), 8 * 6 * 5 - 6 * 4 * 3);
  EXPECT_EQ(m.point_data.at("state_vertex").tuples(), static_cast<std::size_t>(m.num_points()));
}

TEST(ExtractSurface, HemisphereCutIsExactAndClosed) {
  State s = box_state(26);
  s.hemispheres = 2;
  s.midplane_axis = 0;
  s.midplane_offset = 0.3;
  const double z = bll_wang_mm(26) / 2.0;
  double vol_sum = 0;
  for (auto [h, len] : {std::pair{Hemisphere::Right, 0.7}, std::pair{Hemisphere::Left, 1.3}}) {
    ExtractOptions o;
    o.hemisphere = h;
    Mesh m = extract_surface(s, o);
    const EdgeCounts e = boundary_edge_count(m.cells);
    EXPECT_EQ(e.boundary, 0) << to_string(h);
    EXPECT_EQ(e.nonmanifold, 0) << to_string(h);
    EXPECT_NEAR(m.field("area_mm2"), z * z * 2 * (len * 1.2 + len * 1 + 1.2 * 1), 1e-9 * z * z);
    EXPECT_NEAR(m.field("cap_area_mm2"), z * z * 1.2, 1e-9 * z * z);
    EXPECT_NEAR(m.field("volume_ml"), z * z * z * len * 1.2 / 1000, 1e-9 * z * z * z);
    EXPECT_NEAR(enclosed_volume(m.points, m.cells) / 1000, m.field("volume_ml"), 1e-12);
    // Every vertex on the kept side (or on the plane).
    for (Eigen::Index i = 0; i < m.num_points(); ++i) {
      const double x = m.points(i, 0) / m.field("zoom") - 0.3;
      EXPECT_TRUE(h == Hemisphere::Right ? x >= -1e-12 : x <= 1e-12);
    }
    vol_sum += m.field("volume_ml");
  }
  EXPECT_NEAR(vol_sum, extract_surface(s).field("volume_ml"), 1e-9);
}

TEST(ExtractSurface, LeftFollowsTheFrame) {
  // Midplane axis y: the foldkit frame, left = +y; axis x: RAS, left = -x.
  State s = box_state(26);
  s.hemispheres = 2;
  s.midplane_axis = 1;
  s.midplane_offset = 0.1;
  ExtractOptions o;
  o.hemisphere = Hemisphere::Left;
  Mesh m = extract_surface(s, o);
  EXPECT_GT(m.points.col(1).minCoeff(), 0.1 * m.field("zoom") - 1e-9);
  const double z = m.field("zoom");
  EXPECT_NEAR(m.field("volume_ml"), z * z * z * 2 * 0.5 * 1 / 1000, 1e-9 * z * z * z);
  s.midplane_axis = 0;
  m = extract_surface(s, o);
  EXPECT_LT(m.points.col(0).maxCoeff(), 0.1 * z + 1e-9);
  EXPECT_NEAR(m.field("volume_ml"), z * z * z * 1.1 * 1.2 * 1 / 1000, 1e-9 * z * z * z);
}

TEST(ExtractSurface, Errors) {
  State s = box_state(26);
  ExtractOptions o;
  o.hemisphere = Hemisphere::Left;
  EXPECT_THROW(extract_surface(s, o), Error);  // half brain
  s.hemispheres = 2;
  s.midplane_offset = 5.0;  // nothing on the right of x = 5
  o.hemisphere = Hemisphere::Right;
  EXPECT_THROW(extract_surface(s, o), Error);
  EXPECT_THROW(parse_hemisphere("middle"), Error);
  State flat = box_state(26);
  flat.x.col(0).setZero();  // zero extent along the long axis
  EXPECT_THROW(extract_surface(flat), Error);
}
