// pinch_check: spangy's rule for pinched surfaces, on eigenvalues whose
// ratios are known by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "spectral/pinch_check.hpp"

using namespace foldkit;

namespace {
// lambda_1 for a given ratio lambda_1 A / (8 pi) on a surface of area A.
double lambda_for(double ratio, double area) {
  return ratio * 8 * M_PI / area;
}
}  // namespace

TEST(PinchCheck, RoundSpherePasses) {
  // Unit sphere: lambda_1 = lambda_2 = 2, A = 4 pi: ratio 1, gap 1.
  const PinchVerdict v = pinch_check(2.0, 2.0, 4 * M_PI);
  EXPECT_NEAR(v.ratio, 1.0, 1e-15);
  EXPECT_NEAR(v.gap, 1.0, 1e-15);
  EXPECT_FALSE(v.pinched);
  EXPECT_TRUE(v.message.empty());
  EXPECT_EQ(v.measures, "lambda_1 area / (8 pi) = 1, lambda_2 / lambda_1 = 1");
}

TEST(PinchCheck, BrainLikeAndElongatedPass) {
  const double A = 1000;
  // Brain surfaces: ratio 0.56, gap 2.2.
  EXPECT_FALSE(pinch_check(lambda_for(0.56, A), 2.2 * lambda_for(0.56, A), A).pinched);
  // Spheroid of aspect 8: ratio 0.17 but string modes, gap below 4.
  EXPECT_FALSE(pinch_check(lambda_for(0.17, A), 3.5 * lambda_for(0.17, A), A).pinched);
}

TEST(PinchCheck, NeckIsRefused) {
  // Two lobes joined by a neck of 0.2 lobe radii: ratio 0.17, gap 11.
  const double A = 500, l1 = lambda_for(0.17, A);
  const PinchVerdict v = pinch_check(l1, 11 * l1, A);
  EXPECT_TRUE(v.pinched);
  EXPECT_NEAR(v.ratio, 0.17, 1e-14);
  EXPECT_NEAR(v.gap, 11, 1e-12);
  EXPECT_EQ(v.message.rfind("the surface is pinched (nearly disconnected", 0), 0u);
  EXPECT_NE(v.message.find("lambda_1 area / (8 pi) = 0.17 (1 for a sphere"), std::string::npos);
  EXPECT_NE(v.message.find("lambda_2 / lambda_1 = 11 (at most 2.2"), std::string::npos);
  // The same ratio with the first mode not isolated (gap 5, not above) passes.
  EXPECT_FALSE(pinch_check(l1, 5 * l1, A).pinched);
  // Ratio 0.25 is not below kPinchRatio.
  EXPECT_FALSE(pinch_check(lambda_for(0.25, A), 11 * lambda_for(0.25, A), A).pinched);
}

TEST(PinchCheck, NeedleIsRefusedWhateverTheGap) {
  // A chain of lobes or a needle: ratio 0.04 below kPinchRatioAlone, gap 1.5.
  const double A = 200, l1 = lambda_for(0.04, A);
  EXPECT_TRUE(pinch_check(l1, 1.5 * l1, A).pinched);
  EXPECT_FALSE(pinch_check(lambda_for(0.06, A), 1.5 * lambda_for(0.06, A), A).pinched);
}
