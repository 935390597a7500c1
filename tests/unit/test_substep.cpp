// substep: the splitting decisions of grow's adaptive sub-steps from
// hand-made inputs (docs/design.md section 4.8).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "model/substep.hpp"

using namespace foldkit;

// Two nodes, hand computation: node 0 v = (1, 0, 0), f = (2, 0, 0), Vn0 = 0.5,
// rho = 2 (m = 1), gamma = 0.4: f - gamma Vn0 v = 1.8, v' = 1 + 1.8 h.
// Node 1 at rest, f = (0, 3, 4), m = 1: v' = 5 h.
TEST(Substep, StepDisplacementByHand) {
  const std::vector<double> v = {1, 0, 0, 0, 0, 0}, f = {2, 0, 0, 0, 3, 4};
  const std::vector<double> vn0 = {0.5, 0.5};
  // h = 0.1: node 0 moves 1.18 * 0.1, node 1 moves 0.5 * 0.1.
  EXPECT_NEAR(step_displacement(v.data(), f.data(), vn0, nullptr, 2.0, 0.4, 0.1), 0.118, 1e-15);
  // h = 1: node 0 2.8, node 1 5 (the larger).
  EXPECT_NEAR(step_displacement(v.data(), f.data(), vn0, nullptr, 2.0, 0.4, 1.0), 5.0, 1e-15);
  // The mask zeroes node 1's y and z: node 0 decides again.
  const std::vector<double> mask = {1, 1, 1, 1, 0, 0};
  EXPECT_NEAR(step_displacement(v.data(), f.data(), vn0, mask.data(), 2.0, 0.4, 1.0), 2.8, 1e-15);
  // NaN anywhere is infinitely far.
  std::vector<double> bad = v;
  bad[4] = std::nan("");
  EXPECT_EQ(step_displacement(bad.data(), f.data(), vn0, nullptr, 2.0, 0.4, 0.1), INFINITY);
}

// A motion at constant velocity: a sub-step of level k moves d0 / 2^k.
TEST(Substep, LevelFromDisplacement) {
  const SubstepRule rule{0.5, 0.25, 6};
  int calls = 0;
  auto halving = [&](double d0) {
    return [&calls, d0](int k) {
      ++calls;
      return std::ldexp(d0, -k);
    };
  };
  // Within the trigger: stays (only the current level is evaluated).
  EXPECT_EQ(substep_level(0, halving(0.5), rule), 0);
  EXPECT_EQ(calls, 1);
  // Just above the trigger: level 1 moves 0.2505 > 0.25, so level 2.
  EXPECT_EQ(substep_level(0, halving(0.501), rule), 2);
  // 0.5 -> level 1 moves exactly the target: 1.
  EXPECT_EQ(substep_level(
                0, [](int k) { return k == 0 ? 0.6 : std::ldexp(0.5, -k); }, rule),
            1);
  // 3.9: 1.95, 0.975, 0.4875, 0.24375 -> level 4.
  EXPECT_EQ(substep_level(0, halving(3.9), rule), 4);
  // Never shallower: at level 3 with a small displacement it stays at 3.
  EXPECT_EQ(substep_level(3, halving(0.1), rule), 3);
  // Within the trigger but above the target at level 3: no reason to deepen.
  EXPECT_EQ(substep_level(
                3, [](int) { return 0.3; }, rule),
            3);
  // Beyond reach: the cap (64 is 1 at level 6, above the target).
  EXPECT_EQ(substep_level(0, halving(64.0), rule), 6);
  EXPECT_EQ(substep_level(
                0, [](int) { return INFINITY; }, rule),
            6);
  // NaN never satisfies a threshold: the cap.
  EXPECT_EQ(substep_level(
                0, [](int) { return std::nan(""); }, rule),
            6);
  // At the cap nothing is evaluated and the cap is kept.
  calls = 0;
  EXPECT_EQ(substep_level(6, halving(1e9), rule), 6);
  EXPECT_EQ(calls, 0);
  // A cap of 2.
  EXPECT_EQ(substep_level(0, halving(64.0), SubstepRule{0.5, 0.25, 2}), 2);
}

TEST(Substep, LevelFromDeformedMesh) {
  EXPECT_EQ(deformed_level(4.0, 4.0, 6), 0);   // unchanged
  EXPECT_EQ(deformed_level(4.0, 5.0, 6), 0);   // thicker than the reference
  EXPECT_EQ(deformed_level(4.0, 3.99, 6), 1);  // any loss of margin: one level
  EXPECT_EQ(deformed_level(4.0, 2.0, 6), 1);   // exactly half: dt / 2 keeps the margin
  EXPECT_EQ(deformed_level(4.0, 1.9, 6), 2);
  EXPECT_EQ(deformed_level(4.0, 0.5, 6), 3);
  EXPECT_EQ(deformed_level(4.0, 1e-9, 6), 6);  // capped
  EXPECT_EQ(deformed_level(4.0, 0.0, 6), 6);
  EXPECT_EQ(deformed_level(4.0, std::nan(""), 6), 6);
  EXPECT_EQ(deformed_level(4.0, 0.5, 2), 2);
}
