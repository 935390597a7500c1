// check_stability: grow's refusal and warnings before the time loop.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "grow_test_mesh.hpp"
#include "model/stability_check.hpp"
#include "model/tet_stability.hpp"

using namespace foldkit;

namespace {
// A regular tet of edge 1 and, below its base, a second tet whose apex is
// `depth` under the base (altitude `depth`); spacing a = 1.
State two_tets(double depth) {
  State s;
  s.X.resize(5, 3);
  s.X << 0, 0, 0, 1, 0, 0, 0.5, std::sqrt(3.0) / 2, 0, 0.5, std::sqrt(3.0) / 6, std::sqrt(2.0 / 3),
      0.5, std::sqrt(3.0) / 6, -depth;
  s.tets.resize(2, 4);
  s.tets << 0, 1, 2, 3, 0, 2, 1, 4;
  s.x = s.X;
  s.mesh_spacing = 1;
  s.params.contact = false;
  s.params.thickness_initial = 1;  // resolved
  s.params_set = true;
  return s;
}
bool has(const std::vector<std::string>& w, const std::string& part) {
  for (const auto& s : w)
    if (s.find(part) != std::string::npos) return true;
  return false;
}
}  // namespace

TEST(StabilityCheck, ThinnestTetForcesTheRefusal) {
  State good = two_tets(0.5), thin = two_tets(1e-4);
  // A dt-scale between the two meshes' bounds: accepted on one, refused on
  // the other.
  const double b_good = dt_scale_bounds(tet_stability(good.X, good.tets), 1, good.params).refuse;
  const double b_thin = dt_scale_bounds(tet_stability(thin.X, thin.tets), 1, thin.params).refuse;
  ASSERT_GT(b_good, b_thin);
  good.params.dt_scale = thin.params.dt_scale = std::sqrt(b_good * b_thin);
  const StabilityReport g = check_stability(good, true, "good.vtu");
  EXPECT_TRUE(g.refusal.empty());
  const StabilityReport r = check_stability(thin, true, "thin.vtu");
  EXPECT_NEAR(r.min_altitude_over_a, 1e-4, 1e-12);
  EXPECT_EQ(r.bound, b_thin);
  EXPECT_EQ(r.refusal.rfind("thin.vtu: --dt-scale ", 0), 0u) << r.refusal;
  EXPECT_NE(r.refusal.find("beyond the stability bound of this mesh"), std::string::npos);
  EXPECT_NE(r.refusal.find("thinnest tet 1 (altitude 0.0001 a)"), std::string::npos) << r.refusal;
  EXPECT_TRUE(r.warnings.empty());
  EXPECT_NE(r.summary.find("thinnest tet 1"), std::string::npos);
}

TEST(StabilityCheck, NonPositiveVolumeIsAnError) {
  State s = two_tets(-0.1);  // the second tet is inverted
  EXPECT_THROW(check_stability(s, true, "bad.vtu"), Error);
}

TEST(StabilityCheck, ThinCortexWarnsOnTheFirstSegmentOnly) {
  State s = two_tets(0.5);
  s.params.thickness_initial = 0.3;  // 0.3 mesh spacings
  const StabilityReport r = check_stability(s, true, "s.vtu");
  ASSERT_EQ(r.warnings.size(), 1u);
  // 0.3 model units = 17.7 mm; a = 59 mm; 17.7 / 0.5 = 35.4 mm.
  EXPECT_EQ(r.warnings[0],
            "initial cortical thickness 17.7 mm is 0.30 mesh spacings (a = 59 mm): below 0.5 "
            "the cortex is not resolved and may not fold; use a finer mesh (mesh-prep "
            "--surface-spacing-mm 35 or less)");
  EXPECT_TRUE(check_stability(s, false, "s.vtu").warnings.empty());
  s.params.thickness_initial = 0.5;
  EXPECT_TRUE(check_stability(s, true, "s.vtu").warnings.empty());
}

TEST(StabilityCheck, ContactStiffnessBounds) {
  State s = foldkit::testing::grid_state(2, 1.0);
  s.params.thickness_initial = 1;
  s.params_set = true;
  s.params.contact = true;
  s.params.contact_stiffness = 10;  // the default: inside
  EXPECT_TRUE(check_stability(s, true, "s.vtu").warnings.empty());
  s.params.contact_stiffness = 400;  // kc dt_scale^2 = 400 > 300
  StabilityReport r = check_stability(s, true, "s.vtu");
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_EQ(r.warnings[0].rfind("--contact-stiffness 400 with --dt-scale 1: kc dt_scale^2 is "
                                "above 300",
                                0),
            0u)
      << r.warnings[0];
  s.params.contact_stiffness = 100;
  s.params.dt_scale = std::sqrt(3.0);  // kc dt_scale^2 = 300: not above
  EXPECT_FALSE(has(check_stability(s, true, "s.vtu").warnings, "kc dt_scale^2"));
  s.params.dt_scale = 1;
  s.params.contact_stiffness = 0.5;
  r = check_stability(s, true, "s.vtu");
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_EQ(r.warnings[0].rfind("--contact-stiffness 0.5 is below 1: too soft", 0), 0u);
  s.params.contact = false;  // no contact: no contact warnings
  EXPECT_TRUE(check_stability(s, true, "s.vtu").warnings.empty());
}

TEST(StabilityCheck, DtScaleAboveTheEstimateWarns) {
  State s = two_tets(0.5);
  const DtScaleBounds b = dt_scale_bounds(tet_stability(s.X, s.tets), 1, s.params);
  ASSERT_LT(b.estimate, b.refuse);
  s.params.dt_scale = 0.5 * (b.estimate + b.refuse);
  const StabilityReport r = check_stability(s, true, "s.vtu");
  EXPECT_TRUE(r.refusal.empty());
  EXPECT_TRUE(has(r.warnings, "above the stable dt-scale estimated for this mesh"));
  EXPECT_TRUE(check_stability(s, false, "s.vtu").warnings.empty());
}
