// node_step: one node's update of the explicit step (docs/design.md section
// 4.8), hand computation with values exact in binary.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "model/node_step.hpp"

using namespace foldkit;

namespace {
// Node 1 of two (node 0 is a decoy that must not be read or written):
// x = (10, 20, 30), v = (1, -2, 0.5), f = (3, 0, -1), Vn0 = 2, rho = 0.5
// (m = 1), gamma = 0.25 (damping force 0.5 v), h = 0.125:
//   x: f - 0.5 v = 2.5,   v' = 1 + 2.5 h     = 1.3125,  x' = 10.1640625
//   y: f - 0.5 v = 1,     v' = -2 + h        = -1.875,  x' = 19.765625
//   z: f - 0.5 v = -1.25, v' = 0.5 - 1.25 h  = 0.34375, x' = 30.04296875
const std::vector<double> kX = {9, 9, 9, 10, 20, 30};
const std::vector<double> kV = {9, 9, 9, 1, -2, 0.5};
const std::vector<double> kF = {9, 9, 9, 3, 0, -1};
constexpr double kVn0 = 2.0, kRho = 0.5, kGamma = 0.25, kH = 0.125;
}  // namespace

TEST(NodeStep, MovesByHand) {
  std::vector<double> xo(6, -1), vo(6, -1), ke = {7, 0.5};
  const double s = node_step<true>(1, kX.data(), kV.data(), kF.data(), kVn0, nullptr, kRho, kGamma,
                                   kH, xo.data(), vo.data(), ke.data());
  EXPECT_EQ(s, 1.72265625 + 3.515625 + 0.1181640625);
  EXPECT_EQ(vo, (std::vector<double>{-1, -1, -1, 1.3125, -1.875, 0.34375}));
  EXPECT_EQ(xo, (std::vector<double>{-1, -1, -1, 10.1640625, 19.765625, 30.04296875}));
  // 0.5 rho Vn0 = 0.5: 0.5 (1 * 1.3125 + -2 * -1.875 + 0.5 * 0.34375), added.
  EXPECT_EQ(ke[0], 7);
  EXPECT_EQ(ke[1], 0.5 + 0.65625 + 1.875 + 0.0859375);
}

// The mask holds y: v'_y = 0, x_y stays, and y adds nothing to |v'|^2.
TEST(NodeStep, MaskHoldsComponents) {
  const std::vector<double> mask = {0, 0, 0, 1, 0, 1};
  std::vector<double> xo(6, -1), vo(6, -1);
  const double s = node_step<true>(1, kX.data(), kV.data(), kF.data(), kVn0, mask.data(), kRho,
                                   kGamma, kH, xo.data(), vo.data(), nullptr);
  EXPECT_EQ(s, 1.72265625 + 0.1181640625);
  EXPECT_EQ(vo[4], 0.0);
  EXPECT_EQ(xo[4], 20.0);
}

// In place (the sub-steps' use): x_out = x, v_out = v.
TEST(NodeStep, InPlace) {
  std::vector<double> x = kX, v = kV, ke = {0, 0};
  node_step<true>(1, x.data(), v.data(), kF.data(), kVn0, nullptr, kRho, kGamma, kH, x.data(),
                  v.data(), ke.data());
  EXPECT_EQ(v, (std::vector<double>{9, 9, 9, 1.3125, -1.875, 0.34375}));
  EXPECT_EQ(x, (std::vector<double>{9, 9, 9, 10.1640625, 19.765625, 30.04296875}));
  EXPECT_EQ(ke[1], 0.65625 + 1.875 + 0.0859375);
}

// The prediction (kMove false) returns the same |v'|^2 and writes nothing.
TEST(NodeStep, PredictionOnly) {
  EXPECT_EQ(node_step<false>(1, nullptr, kV.data(), kF.data(), kVn0, nullptr, kRho, kGamma, kH,
                             nullptr, nullptr, nullptr),
            1.72265625 + 3.515625 + 0.1181640625);
}

// NaN in a force stays visible in |v'|^2 (step_displacement turns it into
// an infinite displacement).
TEST(NodeStep, NaNPropagates) {
  const std::vector<double> v = {0, 0, 0}, f = {0, std::nan(""), 0};
  EXPECT_TRUE(std::isnan(node_step<false>(0, nullptr, v.data(), f.data(), 1.0, nullptr, 1.0, 0.0,
                                          1.0, nullptr, nullptr, nullptr)));
}
