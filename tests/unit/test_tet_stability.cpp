// tet_stability and dt_scale_bounds against closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "model/tet_stability.hpp"

using namespace foldkit;

namespace {
// Regular tet of edge 1, positively oriented.
Points regular() {
  Points X(4, 3);
  X << 0, 0, 0, 1, 0, 0, 0.5, std::sqrt(3.0) / 2, 0, 0.5, std::sqrt(3.0) / 6, std::sqrt(2.0 / 3);
  return X;
}
Tets one() {
  Tets T(1, 4);
  T << 0, 1, 2, 3;
  return T;
}
}  // namespace

TEST(TetStability, RegularTet) {
  const TetStability s = tet_stability(regular(), one());
  const double h = std::sqrt(2.0 / 3.0);  // altitude of the unit regular tet
  EXPECT_NEAR(s.min_altitude, h, 1e-14);
  EXPECT_EQ(s.worst_tet, 0);
  EXPECT_NEAR(s.min_edge, 1.0, 1e-14);
  EXPECT_NEAR(s.min_volume, 1.0 / (6.0 * std::sqrt(2.0)), 1e-14);
  EXPECT_EQ(s.nonpositive, 0);
  // One tet: Vn = V / 4, S = V / h^2, so the nodal length is h / 2.
  EXPECT_NEAR(s.min_nodal_length, h / 2, 1e-14);
}

TEST(TetStability, FlatAndInvertedTetsHaveZeroAltitude) {
  Points X = regular();
  X(3, 2) = 0;  // apex in the base plane
  TetStability s = tet_stability(X, one());
  EXPECT_EQ(s.min_altitude, 0.0);
  EXPECT_EQ(s.nonpositive, 1);
  EXPECT_EQ(s.min_nodal_length, 0.0);
  X(3, 2) = -0.1;  // inverted
  s = tet_stability(X, one());
  EXPECT_EQ(s.min_altitude, 0.0);
  EXPECT_LT(s.min_volume, 0.0);
}

TEST(TetStability, WorstOfTwoAndBadIndex) {
  Points X(5, 3);
  X.topRows(4) = regular();
  X.row(4) << 0.5, std::sqrt(3.0) / 6, -0.01;  // thin tet below the base
  Tets T(2, 4);
  T << 0, 1, 2, 3, 0, 2, 1, 4;
  const TetStability s = tet_stability(X, T);
  EXPECT_EQ(s.worst_tet, 1);
  EXPECT_NEAR(s.min_altitude, 0.01, 1e-12);  // the apex height: its largest face is the base
  T(1, 3) = 7;
  EXPECT_THROW(tet_stability(X, T), Error);
  EXPECT_THROW(tet_stability(X, Tets(0, 4)), Error);
}

// A deformed mesh: an inverted tet is counted and otherwise ignored, so the
// thin tet beside it decides; nodes used only by the inverted tet are skipped.
TEST(TetStability, DeformedMeshSkipsInvertedTets) {
  Points X(6, 3);
  X.topRows(4) = regular();
  X.row(4) << 0.5, std::sqrt(3.0) / 6, -0.01;  // thin tet 1 below the base (altitude 0.01)
  X.row(5) << 0.5, std::sqrt(3.0) / 6, -0.5;   // tet 2 (0, 1, 2, 5) is inverted
  Tets T(3, 4);
  T << 0, 1, 2, 3, 0, 2, 1, 4, 0, 1, 2, 5;
  const TetStability all = tet_stability(X, T);
  EXPECT_EQ(all.min_altitude, 0.0);
  EXPECT_EQ(all.worst_tet, 2);
  EXPECT_EQ(all.min_nodal_length, 0.0);
  const TetStability s = tet_stability(X, T, true);
  EXPECT_EQ(s.nonpositive, 1);
  EXPECT_EQ(s.worst_tet, 1);
  EXPECT_NEAR(s.min_altitude, 0.01, 1e-12);
  EXPECT_LT(s.min_volume, 0.0);
  // The same as the mesh without tet 2 (node 5 unused).
  const TetStability two = tet_stability(X, T.topRows(2));
  EXPECT_EQ(s.min_nodal_length, two.min_nodal_length);
  EXPECT_EQ(s.worst_node, two.worst_node);
  EXPECT_GT(s.min_nodal_length, 0.0);
}

TEST(TetStability, CflDtScale) {
  ModelParams p;  // K 5, mu_white 1.167 > mu_grey 1
  // dt = 0.05 s sqrt(rho / K) a equals h / sqrt((K + 4/3 mu) / rho) at
  // s = (h / a) / (0.05 sqrt((K + 4/3 mu) / K)).
  const double want = 0.3 / (0.05 * std::sqrt((5.0 + 4.0 / 3.0 * 1.167) / 5.0));
  EXPECT_NEAR(cfl_dt_scale(0.03, 0.1, p), want, 1e-12);
  TetStability s;
  s.min_altitude = 1e-5 * 0.1;
  s.min_nodal_length = 0.2 * 0.1;
  const DtScaleBounds b = dt_scale_bounds(s, 0.1, p);
  const double altitude =
      kUnstableOverAltitudeCfl * cfl_dt_scale(0.1 * std::pow(1e-5, 0.2), 0.1, p);
  const double nodal = cfl_dt_scale(0.02, 0.1, p);
  EXPECT_NEAR(b.refuse, std::max(altitude, 6.0 * nodal), 1e-12);
  EXPECT_NEAR(b.estimate, std::min(3.0 * nodal, 0.5 * altitude), 1e-12);
}
