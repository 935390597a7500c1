// Quadratic fits (GSL) against exact data and against the textbook normal
// equations; volume_fit's checks of its input; CSV parsing; surface samples.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "measure/polyfit.hpp"
#include "measure/volume_fit.hpp"
#include "model/growth_schedule.hpp"
#include "support/test_shapes.hpp"

using namespace foldkit;

namespace {
VolumeSample sample(double ga, double v, double b, const std::string& src = "test") {
  VolumeSample s;
  s.ga = ga;
  s.volume_ml = v;
  s.bll_mm = b;
  s.bll_claimed_mm = std::numeric_limits<double>::quiet_NaN();
  s.source = src + "@" + std::to_string(ga);
  return s;
}
std::vector<VolumeSample> study_samples(double scale = 1.0) {
  std::vector<VolumeSample> v;
  for (double ga : {22.0, 24.0, 26.5, 29.0, 32.0, 34.0})
    v.push_back(sample(ga, scale * volume_reference_ml(ga), bll_wang_mm(ga)));
  return v;
}
}  // namespace

TEST(Polyfit, ExactQuadraticIsRecovered) {
  std::vector<double> x, y;
  for (double g = 22; g <= 40; g += 1.5)
    x.push_back(g), y.push_back((0.59 * g - 12.77) * g + 53.46);
  PolyFit f = polyfit(x, y, 2);
  ASSERT_EQ(f.coefficients.size(), 3u);
  EXPECT_NEAR(f.coefficients[0], 0.59, 1e-9);
  EXPECT_NEAR(f.coefficients[1], -12.77, 1e-8);
  EXPECT_NEAR(f.coefficients[2], 53.46, 1e-7);
  EXPECT_NEAR(f.r2, 1.0, 1e-12);
  EXPECT_EQ(f.dof, static_cast<long long>(x.size()) - 3);
  for (double s : f.stderr_) EXPECT_LT(s, 1e-6);
}

TEST(Polyfit, NoisyDataGiveTheTextbookStandardErrors) {
  // Deterministic "noise"; reference: beta = (X^T X)^-1 X^T y and
  // cov = s^2 (X^T X)^-1, s^2 = |r|^2 / (n - p), in long double via Eigen.
  std::vector<double> x, y;
  for (int i = 0; i < 15; ++i) {
    const double g = 22 + 1.2 * i;
    x.push_back(g);
    y.push_back(0.5 * g * g - 10 * g + 40 + 7.0 * std::sin(3.7 * i + 1.0));
  }
  const PolyFit f = polyfit(x, y, 2);
  using M = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
  using V = Eigen::Matrix<long double, Eigen::Dynamic, 1>;
  const int n = static_cast<int>(x.size());
  M X(n, 3);
  V Y(n);
  for (int i = 0; i < n; ++i) {
    X(i, 0) = 1, X(i, 1) = x[i], X(i, 2) = static_cast<long double>(x[i]) * x[i];
    Y(i) = y[i];
  }
  const M XtX = X.transpose() * X;
  const M inv = XtX.inverse();
  const V beta = inv * (X.transpose() * Y);
  const V r = Y - X * beta;
  const long double s2 = r.squaredNorm() / (n - 3);
  const long double ybar = Y.mean();
  const long double r2 = 1 - r.squaredNorm() / (Y.array() - ybar).square().sum();
  ASSERT_EQ(f.stderr_.size(), 3u);
  for (int j = 0; j < 3; ++j) {
    const double want_c = static_cast<double>(beta(2 - j));
    const double want_s = static_cast<double>(std::sqrt(s2 * inv(2 - j, 2 - j)));
    EXPECT_NEAR(f.coefficients[j], want_c, 1e-7 * std::fabs(want_c) + 1e-9) << j;
    EXPECT_NEAR(f.stderr_[j], want_s, 1e-6 * want_s) << j;
  }
  EXPECT_NEAR(f.r2, static_cast<double>(r2), 1e-10);
  EXPECT_LT(f.r2, 1.0);
}

TEST(Polyfit, ThreePointsInterpolateWithoutStandardErrors) {
  PolyFit f = polyfit({22, 30, 34}, {1, 5, 2}, 2);
  EXPECT_EQ(f.dof, 0);
  EXPECT_TRUE(f.stderr_.empty());
  EXPECT_NEAR(f(30), 5, 1e-9);
}

TEST(Polyfit, BadInputsThrow) {
  EXPECT_THROW(polyfit({1, 2}, {1, 2, 3}, 1), Error);
  EXPECT_THROW(polyfit({1, 1, 2, 2}, {1, 2, 3, 4}, 2), Error);  // 2 distinct x
  EXPECT_THROW(polyfit({1, 2, std::nan("")}, {1, 2, 3}, 2), Error);
  EXPECT_THROW(polyfit({1, 2, 3}, {1, INFINITY, 3}, 2), Error);
}

TEST(VolumeFit, StudyCurveHasZeroDeviation) {
  VolumeFitResult r = volume_fit("wang", study_samples(), BllModel::Wang);
  EXPECT_NEAR(r.volume.fit.coefficients[0], 0.59, 1e-9);
  EXPECT_NEAR(r.volume.fit.r2, 1.0, 1e-12);
  ASSERT_EQ(r.volume.deviation.size(), 1u);
  EXPECT_EQ(r.volume.deviation[0].reference, "study");
  EXPECT_LT(r.volume.deviation[0].max_rel, 1e-10);
  EXPECT_NEAR(r.bll.fit.coefficients[0], -0.067, 1e-9);
  EXPECT_LT(r.bll.deviation[0].max_rel, 1e-10);  // wang
  EXPECT_GT(r.bll.deviation[1].max_rel, 0.1);    // tallinen is far from wang
  EXPECT_LT(r.bll_claim_max_rel, 1e-12);
  EXPECT_EQ(r.ga_min, 22.0);
  EXPECT_EQ(r.ga_max, 34.0);
}

TEST(VolumeFit, ScaledDataDeviateByTheScale) {
  VolumeFitResult r = volume_fit("x", study_samples(1.1));
  EXPECT_NEAR(r.volume.deviation[0].max_rel, 0.1, 1e-9);
  EXPECT_NEAR(r.volume.deviation[0].rms_rel, 0.1, 1e-9);
  EXPECT_NEAR(r.volume.deviation[0].data_max_rel, 0.1, 1e-12);
  EXPECT_FALSE(r.bll_model.has_value());
  EXPECT_TRUE(std::isnan(r.bll_claim_max_rel));
}

TEST(VolumeFit, InputErrors) {
  // Fewer than 3 distinct GAs.
  EXPECT_THROW(volume_fit("a", {sample(22, 58, 59), sample(30, 200, 90)}), Error);
  // Repeated GA with different values.
  auto v = study_samples();
  v.push_back(sample(29.0, 1.01 * volume_reference_ml(29.0), bll_wang_mm(29.0)));
  try {
    volume_fit("a", v);
    FAIL() << "accepted a GA repeated with different values";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("appears twice"), std::string::npos) << e.what();
  }
  // An exact repeat is counted once, with a note.
  v = study_samples();
  v.push_back(v[2]);
  VolumeFitResult r = volume_fit("a", v);
  EXPECT_EQ(r.samples.size(), 6u);
  EXPECT_EQ(r.notes.size(), 1u);
  // Non-finite and non-positive values.
  v = study_samples();
  v[1].volume_ml = std::nan("");
  EXPECT_THROW(volume_fit("a", v), Error);
  v = study_samples();
  v[1].bll_mm = -1;
  EXPECT_THROW(volume_fit("a", v), Error);
  // GA outside the schedule.
  v = study_samples();
  v[0].ga = 12;
  EXPECT_THROW(volume_fit("a", v), Error);
  // Samples claiming different BLL models.
  v = study_samples();
  v[0].bll_model = 0;
  v[1].bll_model = 1;
  EXPECT_THROW(volume_fit("a", v), Error);
  v[1].bll_model = 0;
  EXPECT_THROW(volume_fit("tallinen", v, BllModel::Tallinen), Error);
}

TEST(VolumeFit, CsvParsing) {
  auto s = volume_samples_from_csv(
      "# comment\nbll_mm, GA ,volume_ml,extra\n59,22,58.1,x\n\n"
      "77,26,103,y\n",
      "t.csv");
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[1].ga, 26);
  EXPECT_EQ(s[1].volume_ml, 103);
  EXPECT_EQ(s[1].bll_mm, 77);
  EXPECT_EQ(s[1].source, "t.csv:5");
  EXPECT_THROW(volume_samples_from_csv("GA,volume_ml\n22,58\n", "t"), Error);
  EXPECT_THROW(volume_samples_from_csv("GA,volume_ml,bll_mm\n22,abc,59\n", "t"), Error);
  EXPECT_THROW(volume_samples_from_csv("GA,volume_ml,bll_mm\n22,58x,59\n", "t"), Error);
  EXPECT_THROW(volume_samples_from_csv("GA,volume_ml,bll_mm\n22,nan,59\n", "t"), Error);
  EXPECT_THROW(volume_samples_from_csv("GA,volume_ml,bll_mm\n22,inf,59\n", "t"), Error);
  EXPECT_THROW(volume_samples_from_csv("GA,volume_ml,bll_mm\n22,58\n", "t"), Error);
  EXPECT_THROW(volume_samples_from_csv("", "t"), Error);
  try {
    volume_samples_from_csv("GA,volume_ml,bll_mm\n22,58,59\n23,zz,60\n", "t.csv");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("t.csv:3"), std::string::npos) << e.what();
  }
}

TEST(VolumeFit, SampleFromSurface) {
  const double R = 25.0;  // mm
  Mesh m = test_scaled(test_uv_sphere(60, 120), R, R, R);
  EXPECT_THROW(volume_sample_from_surface(m, "s.vtu"), Error);  // no GA
  m.set_field("GA", 25.0);
  m.set_field("long_axis_x", 0);
  m.set_field("long_axis_y", 0);
  m.set_field("long_axis_z", 1);
  VolumeSample s = volume_sample_from_surface(m, "s.vtu");
  const double pi = std::acos(-1.0);
  EXPECT_NEAR(s.volume_ml, 4 * pi * R * R * R / 3 / 1000, 2e-3 * s.volume_ml);
  EXPECT_NEAR(s.bll_mm, 2 * R, 1e-12);  // poles on z
  EXPECT_TRUE(std::isnan(s.bll_claimed_mm));
  EXPECT_EQ(s.bll_model, -1);
  // Without a long axis: the longest principal axis (an ellipsoid's a).
  Mesh e = test_scaled(test_uv_sphere(40, 80), 2 * R, R, R);
  e.set_field("GA", 25.0);
  EXPECT_NEAR(volume_sample_from_surface(e, "e").bll_mm, 4 * R, 1e-9);
  // Open surface.
  Mesh open = m;
  open.cells = m.cells.topRows(m.num_cells() - 2);
  EXPECT_THROW(volume_sample_from_surface(open, "open"), Error);
  // Inward surface: negative volume.
  Mesh in = m;
  in.cells.col(1).swap(in.cells.col(2));
  EXPECT_THROW(volume_sample_from_surface(in, "in"), Error);
}
