// Observed order, Richardson extrapolation and GCI on ladders whose exact
// behaviour is known: phi(h) = phi0 + C h^p sampled at chosen sizes.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "measure/richardson.hpp"

namespace foldkit {
namespace {

LadderPoint at(double h, double phi0, double c, double p) {
  return {h, phi0 + c * std::pow(h, p)};
}

TEST(Richardson, UniformRatioRecoversOrderLimitAndGci) {
  // phi = 3 + 0.5 h^2 at h = 0.1, 0.2, 0.4: p = 2, phi0 = 3.
  const RichardsonTriple t =
      richardson_triple(at(0.1, 3, 0.5, 2), at(0.2, 3, 0.5, 2), at(0.4, 3, 0.5, 2));
  EXPECT_EQ(t.status, "converging");
  EXPECT_DOUBLE_EQ(t.r21, 2.0);
  EXPECT_DOUBLE_EQ(t.r32, 2.0);
  EXPECT_NEAR(t.order, 2.0, 1e-12);
  EXPECT_NEAR(t.extrapolated, 3.0, 1e-12);
  // phi1 = 3.005, phi2 = 3.02: e_a = 0.015 / 3.005, GCI = 1.25 e_a / (2^2 - 1).
  EXPECT_NEAR(t.rel_change, 0.015 / 3.005, 1e-14);
  EXPECT_NEAR(t.gci_fine, 1.25 * (0.015 / 3.005) / 3.0, 1e-14);
  EXPECT_NEAR(t.rel_error_extrapolated, 0.005 / 3.0, 1e-12);
  // The band contains the limit: |phi1 - phi0| / phi1 <= GCI.
  EXPECT_LE(std::abs(t.fine.value - 3.0) / t.fine.value, t.gci_fine);
}

TEST(Richardson, UnequalRatiosNeedTheFixedPoint) {
  // The Hi 2.48 mm ladder's sizes with a made-up law: phi = 1100 - 1.3e5 h^1.55.
  const double p = 1.55, c = -1.3e5;
  const RichardsonTriple t =
      richardson_triple(at(0.022, 1100, c, p), at(0.027, 1100, c, p), at(0.032, 1100, c, p));
  EXPECT_EQ(t.status, "converging");
  EXPECT_NEAR(t.order, p, 1e-9);
  EXPECT_NEAR(t.extrapolated, 1100, 1e-7);
  EXPECT_GT(t.iterations, 1);
  // Without the q(p) term (equal-ratio formula) the order would be off by
  // more than 0.1: the term matters for these ratios (1.23 and 1.19).
  const double naive =
      std::log((t.coarse.value - t.mid.value) / (t.mid.value - t.fine.value)) / std::log(t.r21);
  EXPECT_GT(std::abs(naive - p), 0.1);
}

TEST(Richardson, AlternatingChangesAreOscillating) {
  // Changes -0.05 then +0.2 (fine to coarse) at ratio 2: |e32 / e21| = 4, p = 2.
  const RichardsonTriple t = richardson_triple({0.1, 2.01}, {0.2, 1.96}, {0.4, 2.16});
  EXPECT_EQ(t.status, "oscillating");
  EXPECT_NEAR(t.order, 2.0, 1e-12);
  EXPECT_NEAR(t.extrapolated, (4 * 2.01 - 1.96) / 3, 1e-12);
}

TEST(Richardson, GrowingChangesAreDivergingWithoutExtrapolation) {
  // phi3 = 1, phi2 = 1.5, phi1 = 2.5: the change doubles under refinement.
  const RichardsonTriple t = richardson_triple({0.1, 2.5}, {0.2, 1.5}, {0.4, 1.0});
  EXPECT_EQ(t.status, "diverging");
  EXPECT_TRUE(std::isnan(t.order));
  EXPECT_TRUE(std::isnan(t.extrapolated));
  EXPECT_TRUE(std::isnan(t.gci_fine));
  EXPECT_NEAR(t.rel_change, 1.0 / 2.5, 1e-15);
  // Unequal ratios too (the fixed point meets r^p - 1 < 0).
  EXPECT_EQ(richardson_triple({0.022, 790}, {0.027, 700}, {0.032, 680}).status, "diverging");
}

TEST(Richardson, ExactAndUndeterminedLadders) {
  const RichardsonTriple e = richardson_triple({0.1, 7}, {0.2, 7}, {0.4, 7});
  EXPECT_EQ(e.status, "exact");
  EXPECT_EQ(e.extrapolated, 7);
  EXPECT_EQ(e.gci_fine, 0);
  const RichardsonTriple u = richardson_triple({0.1, 7}, {0.2, 7}, {0.4, 8});
  EXPECT_EQ(u.status, "undetermined");
  EXPECT_TRUE(std::isnan(u.order));
  EXPECT_EQ(u.rel_change, 0);
}

TEST(Richardson, BadLaddersAreRefused) {
  EXPECT_THROW(richardson_triple({0.2, 1}, {0.1, 2}, {0.4, 3}), Error);  // not increasing
  EXPECT_THROW(richardson_triple({0.0, 1}, {0.1, 2}, {0.4, 3}), Error);  // zero size
  EXPECT_THROW(richardson_triple({0.1, NAN}, {0.2, 2}, {0.4, 3}), Error);
  EXPECT_THROW(richardson_ladder({{0.1, 1}, {0.2, 2}}), Error);            // two points
  EXPECT_THROW(richardson_ladder({{0.1, 1}, {0.2, 2}, {0.2, 3}}), Error);  // equal sizes
  try {
    richardson_ladder({{0.1, 1}, {0.2, 2}});
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("at least 3 meshes, got 2"), std::string::npos);
  }
}

TEST(Richardson, LadderGivesEveryConsecutiveTripleFinestLast) {
  // Unsorted input; four sizes of phi = 1 + h: p = 1 in both triples.
  const std::vector<RichardsonTriple> t =
      richardson_ladder({{0.05, 1.05}, {0.4, 1.4}, {0.1, 1.1}, {0.2, 1.2}});
  ASSERT_EQ(t.size(), 2u);
  EXPECT_DOUBLE_EQ(t[0].fine.h, 0.1);
  EXPECT_DOUBLE_EQ(t[0].coarse.h, 0.4);
  EXPECT_DOUBLE_EQ(t[1].fine.h, 0.05);
  EXPECT_DOUBLE_EQ(t[1].coarse.h, 0.2);
  for (const RichardsonTriple& x : t) {
    EXPECT_NEAR(x.order, 1.0, 1e-9);
    EXPECT_NEAR(x.extrapolated, 1.0, 1e-9);
  }
}

}  // namespace
}  // namespace foldkit
