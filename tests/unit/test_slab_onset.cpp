// Slab onset measurement (lib/model/slab_onset): the root finder on closed
// forms, and the sign of a seeded mode's growth rate far below and far above
// the thin-film onset (mu_f / mu_s = 10: eps_c = 0.124 with plane-strain moduli).
#include <gtest/gtest.h>

#include <cmath>

#include "model/slab_onset.hpp"
#include "model/slab_scene.hpp"
#include "support/slab_fixture.hpp"

using namespace foldkit;

TEST(SlabOnset, IncreasingRootBracketsAndConverges) {
  int n = 0;
  const double r =
      increasing_root([](double x) { return x * x * x - 0.125; }, 0.1, 0.3, 1e-10, 60, &n);
  EXPECT_NEAR(r, 0.5, 1e-9);  // bracket extended upward from [0.1, 0.3]
  EXPECT_LE(n, 60);
  const double l = increasing_root([](double x) { return 2 * x - 0.2; }, 0.3, 0.5, 1e-12, 20, &n);
  EXPECT_NEAR(l, 0.1, 1e-12);  // extended downward; linear: exact
}

TEST(SlabOnset, ModeDecaysBelowAndGrowsAboveOnset) {
  SlabSceneParams sp = test_sharp_film_slab(4, 5, 0.356 / 2 / 4, 1, 0.04);
  sp.growth_normal_axis = 1;
  const State s = slab_scene(sp);
  ModelParams p;
  p.mu_grey = 1;
  p.mu_white = 0.1;
  p.thickening = 0;
  p.thickness_initial = 40;
  ModeGrowthParams m;
  m.duration = 0.1;
  m.subtract_base = false;
  m.strain = 0.02;
  const ModeGrowth lo = mode_growth(s, p, m);
  m.strain = 0.3;
  const ModeGrowth hi = mode_growth(s, p, m);
  EXPECT_LT(lo.rate, 0);
  EXPECT_GT(hi.rate, 0);
  EXPECT_GT(hi.thickening, lo.thickening);  // the film thickens with growth
  EXPECT_EQ(lo.inverted, 0);
}
