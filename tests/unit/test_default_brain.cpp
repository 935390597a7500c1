// The analytic default brain (lib/meshing/default_brain.hpp, docs/design.md
// section 4.12): symmetry, volumes of known cases computed by hand, and the
// bounding ball. Volumes are midpoint-rule grid integrals of the implicit,
// independent of Mesh_3.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <numbers>

#include "meshing/default_brain.hpp"

using namespace foldkit;

namespace {
// Volume of {f < 0} inside the cube [-L, L]^3 by the midpoint rule, n^3 cells.
double grid_volume(const DefaultBrainShape& s, int n = 120, double L = 1.05) {
  const double h = 2 * L / n;
  double vol = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const Eigen::Vector3d p(-L + (i + 0.5) * h, -L + (j + 0.5) * h, -L + (k + 0.5) * h);
        if (default_brain_implicit(p, s) < 0) vol += h * h * h;
      }
  return vol;
}

// A shape that is one ellipsoid-like body of revolution about x: no offset,
// no taper, no blend, the same quadratic profile above and below z = 0.
DefaultBrainShape body_of_revolution(double b, double pole_exponent) {
  DefaultBrainShape s;
  s.ay = b;
  s.hemisphere_offset = 0;
  s.az_top = b;
  s.az_bottom = b;
  s.bottom_exponent = 2;
  s.taper = 0;
  s.blend = 0;
  s.pole_exponent = pole_exponent;
  return s;
}
}  // namespace

TEST(DefaultBrainShape, SymmetricAboutTheMidplane) {
  DefaultBrainShape blunt;
  blunt.pole_exponent = 3;
  for (const DefaultBrainShape& s : {DefaultBrainShape{}, blunt})
    for (double x : {-0.9, -0.3, 0.0, 0.45, 0.8})
      for (double y : {0.02, 0.1, 0.3, 0.6, 0.9})
        for (double z : {-0.4, 0.0, 0.3, 0.6})
          EXPECT_EQ(default_brain_implicit({x, y, z}, s), default_brain_implicit({x, -y, z}, s))
              << x << " " << y << " " << z;
}

TEST(DefaultBrainShape, EllipsoidVolume) {
  // pole exponent 2: the ellipsoid with semi-axes 1, b, b: 4/3 pi b^2.
  const double b = 0.5;
  const double v = grid_volume(body_of_revolution(b, 2.0));
  EXPECT_NEAR(v, 4.0 / 3.0 * std::numbers::pi * b * b, 0.01 * v);
}

TEST(DefaultBrainShape, BluntPolesVolume) {
  // |x|^p + (r / b)^2 <= 1: cross-sections pi b^2 (1 - |x|^p), so the volume
  // is 2 pi b^2 (1 - 1 / (p + 1)) = 2 pi b^2 p / (p + 1); p = 4: 8/5 pi b^2.
  const double b = 0.5;
  const double v = grid_volume(body_of_revolution(b, 4.0));
  EXPECT_NEAR(v, 8.0 / 5.0 * std::numbers::pi * b * b, 0.01 * v);
  // Blunter poles hold more: 8/5 against 4/3.
  EXPECT_GT(v, 1.1 * grid_volume(body_of_revolution(b, 2.0)));
}

TEST(DefaultBrainShape, HalfEllipsoidVolume) {
  // The half brain of a centred ellipsoid cut at y = 0 with no blend: half of
  // 4/3 pi b c.
  DefaultBrainShape s = body_of_revolution(0.5, 2.0);
  s.az_top = s.az_bottom = 0.4;
  s.half = true;
  const double v = grid_volume(s);
  EXPECT_NEAR(v, 2.0 / 3.0 * std::numbers::pi * 0.5 * 0.4, 0.015 * v);
}

TEST(DefaultBrainShape, BoundingBallContainsTheSurface) {
  DefaultBrainShape blunt, half;
  blunt.pole_exponent = 3;
  half.half = true;
  for (const DefaultBrainShape& s : {DefaultBrainShape{}, blunt, half}) {
    Eigen::Vector3d c;
    double r;
    default_brain_bounding_ball(s, c, r);
    // Along rays from an inside point, the last sign change (surface) lies
    // strictly within the ball, and f > 0 on the ball's sphere.
    const Eigen::Vector3d o = s.half ? Eigen::Vector3d(0, 0.3, 0) : Eigen::Vector3d::Zero();
    ASSERT_LT(default_brain_implicit(o, s), 0);
    for (int i = 0; i < 400; ++i) {
      const double th = std::acos(1 - 2 * (i + 0.5) / 400), ph = i * 2.399963;
      const Eigen::Vector3d d(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph),
                              std::cos(th));
      EXPECT_GT(default_brain_implicit(c + r * d, s), 0);
      double last_inside = 0;
      for (int k = 1; k <= 2000; ++k) {
        const double t = 2.0 * r * k / 2000;
        if (default_brain_implicit(o + t * d, s) < 0) last_inside = t;
      }
      EXPECT_LT((o + last_inside * d - c).norm(), r) << "ray " << i;
    }
  }
}
