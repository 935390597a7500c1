// The thin-film onset curve fit against the theory's own curve:
// eps(lambda) = (2 pi h / lambda)^2 / 12 + r lambda / (4 pi h), whose minimum
// is eps_c = (3 r)^(2/3) / 4 at lambda_c = 2 pi h (3 r)^(-1/3).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "model/onset_curve.hpp"
#include "model/thin_film.hpp"

namespace foldkit {
namespace {

constexpr double kPi = 3.14159265358979323846;

double theory(double lambda, double h, double r) {
  const double kh = 2 * kPi * h / lambda;
  return kh * kh / 12 + r / (2 * kh);
}

TEST(OnsetCurve, RecoversTheThinFilmMinimumFromAnOffCentreScan) {
  const double h = 0.04, r = 0.1165;
  const double lc = 2 * kPi * h * std::cbrt(1 / (3 * r)), ec = std::pow(3 * r, 2.0 / 3) / 4;
  // Three wavelengths all above the minimum: a parabola would put it at the edge.
  std::vector<double> l = {1.05 * lc, 1.2 * lc, 1.4 * lc}, e;
  for (double x : l) e.push_back(theory(x, h, r));
  const OnsetCurveFit f = fit_onset_curve(l, e);
  EXPECT_NEAR(f.wavelength / lc, 1.0, 1e-12);
  EXPECT_NEAR(f.onset / ec, 1.0, 1e-12);
  EXPECT_NEAR(f.rms_residual, 0.0, 1e-15);
  EXPECT_FALSE(f.minimum_inside);
  // a = (2 pi h)^2 / 12, b = r / (4 pi h).
  EXPECT_NEAR(f.a, std::pow(2 * kPi * h, 2) / 12, 1e-15);
  EXPECT_NEAR(f.b, r / (4 * kPi * h), 1e-12);
}

TEST(OnsetCurve, NoisyPointsStillLocateTheMinimum) {
  const double h = 0.04, r = 0.1165;
  const double lc = 2 * kPi * h * std::cbrt(1 / (3 * r)), ec = std::pow(3 * r, 2.0 / 3) / 4;
  // +-0.5% on the strains (the root search's tolerance), the scan of slab-onset.
  std::vector<double> l = {0.85 * lc, lc, 1.2 * lc}, e;
  const double noise[] = {+0.005, -0.005, +0.005};
  for (int i = 0; i < 3; ++i) e.push_back(theory(l[i], h, r) * (1 + noise[i]));
  const OnsetCurveFit f = fit_onset_curve(l, e);
  EXPECT_TRUE(f.minimum_inside);
  EXPECT_NEAR(f.wavelength / lc, 1.0, 0.05);
  EXPECT_NEAR(f.onset / ec, 1.0, 0.01);
  EXPECT_GT(f.rms_residual, 0.0);
}

TEST(OnsetCurve, RefusesCurvesWithoutAMinimum) {
  // eps = 0.01 / lambda^2 - lambda (b < 0) and lambda - 0.01 / lambda^2 (a < 0).
  std::vector<double> l = {0.1, 0.2, 0.3}, down, up;
  for (double x : l) {
    down.push_back(0.01 / (x * x) - x);
    up.push_back(x - 0.01 / (x * x));
  }
  EXPECT_THROW(fit_onset_curve(l, down), Error);
  EXPECT_THROW(fit_onset_curve(l, up), Error);
  EXPECT_THROW(fit_onset_curve({0.1}, {0.3}), Error);
  EXPECT_THROW(fit_onset_curve({0.1, -0.2}, {0.3, 0.2}), Error);
  EXPECT_THROW(fit_onset_curve({0.1, 0.1}, {0.3, 0.3}), Error);
}

TEST(ScanMinimum, VertexOfTheParabolaThroughTheLowestPoint) {
  // y = (x - 3)^2 + 1 sampled at 1, 2, 3.5, 5: the lowest point 3.5 is
  // interior and the parabola through it and its neighbours is the curve.
  const ScanMinimum m = scan_minimum({1, 2, 3.5, 5}, {5, 2, 1.25, 5});
  EXPECT_TRUE(m.interior);
  EXPECT_NEAR(m.wavelength, 3.0, 1e-12);
  EXPECT_NEAR(m.onset, 1.0, 1e-12);
  // The lowest point at an end: that point, not interior.
  const ScanMinimum e = scan_minimum({1, 2, 3}, {3, 2, 1});
  EXPECT_FALSE(e.interior);
  EXPECT_EQ(e.wavelength, 3.0);
  EXPECT_EQ(e.onset, 1.0);
  EXPECT_THROW(scan_minimum({1, 2}, {1}), Error);
}

TEST(ThinFilm, PlaneStrainModuliAndTheIncompressibleLimit) {
  // K = 5 mu: nu = 13 / 32, Ebar = 2 / (19 / 32) = 64 / 19.
  EXPECT_NEAR(plane_strain_modulus(1.0, 5.0), 64.0 / 19.0, 1e-14);
  const ThinFilmPrediction p = thin_film_prediction(30, 5.0, 0.04);
  EXPECT_NEAR(p.onset_incompressible, 0.25 * std::pow(0.1, 2.0 / 3.0), 1e-15);
  EXPECT_NEAR(p.wavelength_incompressible, 2 * std::numbers::pi * 0.04 * std::cbrt(10.0), 1e-15);
  // Nearly incompressible layers: the two predictions meet.
  const ThinFilmPrediction q = thin_film_prediction(30, 1e9, 0.04);
  EXPECT_NEAR(q.onset_plane_strain / q.onset_incompressible, 1.0, 1e-7);
  EXPECT_NEAR(q.wavelength_plane_strain / q.wavelength_incompressible, 1.0, 1e-7);
  // K shared: the stiff film's nu is lower (0.41 against 0.50 at K = 5), so
  // Ebar_f / Ebar_s < mu_f / mu_s and the onset is higher.
  EXPECT_GT(p.onset_plane_strain, p.onset_incompressible);
}

}  // namespace
}  // namespace foldkit
