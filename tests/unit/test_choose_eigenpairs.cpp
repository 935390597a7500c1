// The rule that chooses N from the surface (spectral/choose_eigenpairs.hpp,
// docs/design.md section 5.8) against the sphere's analytic spectrum
// (l(l+1)/R^2, multiplicity 2l+1), the inertia count against a solved
// spectrum, and scale invariance by hand.
// GCC 12 false positive inside Eigen AVX-512 GEMM kernels.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <gtest/gtest.h>

#include <cmath>

#include "mesh/icosphere.hpp"
#include "spectral/choose_eigenpairs.hpp"
#include "spectral/eigen_solve.hpp"
#include "spectral/laplace_beltrami.hpp"
#include "spectral/spangy_report.hpp"
#include "spectral/spectrum_bands.hpp"

using namespace foldkit;

namespace {

// Eigenvalues of the radius-R sphere below sigma: (L + 1)^2 for the largest
// L with L(L+1)/R^2 < sigma.
int sphere_count_below(double sigma, double R) {
  int l = 0;
  while ((l + 1) * (l + 2) / (R * R) < sigma) ++l;
  return l * (l + 1) / (R * R) < sigma ? (l + 1) * (l + 1) : 0;
}

// The sphere's first n eigenvalues, ascending.
Eigen::VectorXd sphere_spectrum(int n, double R) {
  Eigen::VectorXd v(n);
  int i = 0;
  for (int l = 0; i < n; ++l)
    for (int m = 0; m < 2 * l + 1 && i < n; ++m) v[i++] = l * (l + 1) / (R * R);
  return v;
}

}  // namespace

TEST(ChooseEigenpairs, ParsesCountOrBand6) {
  EXPECT_EQ(parse_eigenpairs("1500"), 1500);
  EXPECT_EQ(parse_eigenpairs("1"), 1);
  EXPECT_EQ(parse_eigenpairs("band6"), 0);
  for (const char* bad : {"", "0", "-3", "1.5", "abc", "band7", "Band6", "1e3", "9999999999"})
    EXPECT_FALSE(parse_eigenpairs(bad).has_value()) << bad;
}

TEST(ChooseEigenpairs, SphereCountHelperIsRight) {
  // l = 0, 1, 2 at 0, 2, 6: below 2 only l = 0; below 2.5 l <= 1 (4); below 7 l <= 2 (9).
  EXPECT_EQ(sphere_count_below(2.0, 1.0), 1);
  EXPECT_EQ(sphere_count_below(2.5, 1.0), 4);
  EXPECT_EQ(sphere_count_below(7.0, 1.0), 9);
}

// Sphere, R = 3: lambda_1 = 2/R^2, band 6 from 1024 lambda_1 = 2048/R^2.
// 44*45 = 1980 < 2048 <= 45*46 = 2070: the 45^2 = 2025 eigenvalues of l <= 44
// lie below band 6, so N = 2026 is the first N with seven bands.
// End 2048 lambda_1 = 4096/R^2: 63*64 = 4032 < 4096 <= 64*65 = 4160, so 64^2 =
// 4096 below and N = 4097. Weyl: A sigma / (4 pi) = 4 pi R^2 4096/R^2 / (4 pi)
// = 4096, plus one.
TEST(ChooseEigenpairs, SphereBand6) {
  const double R = 3, l1 = 2 / (R * R), A = 4 * M_PI * R * R;
  auto count = [&](double s) { return sphere_count_below(s, R); };
  const EigenpairChoice start = choose_eigenpairs(count, l1, A, 1024);
  EXPECT_EQ(start.below_end, 2025);
  EXPECT_EQ(start.eigenpairs, 2026);
  EXPECT_EQ(spectral_bands(sphere_spectrum(2026, R)).size(), 7u);
  EXPECT_EQ(spectral_bands(sphere_spectrum(2025, R)).size(), 6u);

  const EigenpairChoice c = choose_eigenpairs(count, l1, A);
  EXPECT_EQ(c.rule, "band6");
  EXPECT_DOUBLE_EQ(c.end_ratio, 2048);
  EXPECT_DOUBLE_EQ(c.end_lambda, 4096 / (R * R));
  EXPECT_EQ(c.below_end, 4096);
  EXPECT_EQ(c.eigenpairs, 4097);
  EXPECT_NEAR(c.weyl_estimate, 4097, 1e-9);
  const Eigen::VectorXd s = sphere_spectrum(c.eigenpairs, R);
  EXPECT_GE(s[c.eigenpairs - 1] / l1, 2048);
  EXPECT_LT(s[c.eigenpairs - 2] / l1, 2048);
  // The study's N = 1500 on this sphere: lambda_1499 / lambda_1 = 38*39/2 = 741, six bands.
  EXPECT_EQ(spectral_bands(sphere_spectrum(kStudyEigenpairs, R)).size(), 6u);

  const nlohmann::ordered_json j = eigenpair_choice_json(c);
  EXPECT_EQ(j["rule"], "band6");
  EXPECT_EQ(j["eigenpairs"], 4097);
  EXPECT_EQ(j["below_end"], 4096);
}

TEST(ChooseEigenpairs, WeylCountOfSphere) {
  // 4 pi R^2 sigma / (4 pi) = R^2 sigma.
  EXPECT_DOUBLE_EQ(weyl_count(4 * M_PI * 4.0, 10.0), 40.0);
}

// The inertia count against a solved P1 spectrum, and the choice it makes.
TEST(ChooseEigenpairs, InertiaCountMatchesSolvedSpectrum) {
  const Mesh m = icosphere(3, 2.0);  // 642 vertices
  SparseMatrixd L, B;
  laplace_beltrami(m.points, m.cells, L, B);
  const EigenPairs e = eigen_solve(L, B, 120);
  const double A = 4 * M_PI * 4.0, scale = 4 * M_PI / A;
  for (int k : {0, 3, 8, 15, 24, 60, 100}) {
    const double sigma = 0.5 * (e.values[k] + e.values[k + 1]);
    if (e.values[k + 1] - e.values[k] < 1e-6 * e.values[k + 1]) continue;  // inside a cluster
    EXPECT_EQ(eigenvalues_below(L, B, sigma, scale), k + 1) << "sigma " << sigma;
  }
  // End 30 lambda_1: N is the first index whose eigenvalue reaches it.
  auto count = [&](double s) { return eigenvalues_below(L, B, s, scale); };
  const EigenpairChoice c = choose_eigenpairs(count, e.values[1], A, 30);
  ASSERT_LT(c.eigenpairs, 120);
  EXPECT_GE(e.values[c.eigenpairs - 1], 30 * e.values[1]);
  EXPECT_LT(e.values[c.eigenpairs - 2], 30 * e.values[1]);
  // P1 eigenvalues lie above the sphere's, so fewer are below the end than
  // on the sphere (l(l+1) < 60: l <= 7, 64) and than Weyl's 4 x 30 x 2/4 + 1 = 61.
  EXPECT_LE(c.below_end, 64);
}

// Scaling a surface by s multiplies its area by s^2 and divides every
// eigenvalue (lambda_1 too) by s^2: the ratio rule picks the same N, and
// the Weyl estimate A * end_ratio * lambda_1 / (4 pi) is unchanged.
TEST(ChooseEigenpairs, ScaleInvariant) {
  const Mesh m1 = icosphere(2, 1.0), m5 = icosphere(2, 5.0);  // 162 vertices
  int n[2];
  double w[2];
  const Mesh* ms[2] = {&m1, &m5};
  for (int i = 0; i < 2; ++i) {
    SparseMatrixd L, B;
    laplace_beltrami(ms[i]->points, ms[i]->cells, L, B);
    const EigenPairs e = eigen_solve(L, B, 3);
    const double A = 4 * M_PI * (i ? 25.0 : 1.0);
    const EigenpairChoice c = choose_eigenpairs(
        [&](double s) { return eigenvalues_below(L, B, s, 4 * M_PI / A); }, e.values[1], A, 12);
    n[i] = c.eigenpairs;
    w[i] = c.weyl_estimate;
  }
  EXPECT_EQ(n[0], n[1]);
  EXPECT_NEAR(w[0], w[1], 1e-6 * w[0]);
  // By hand: lambda_1 ~ 2/R^2 on the mesh, A ~ 4 pi R^2 (inscribed, a little
  // less): Weyl ~ 12 x 2 + 1 = 25.
  EXPECT_NEAR(w[0], 25, 2.5);
}

// spangy_report puts the record right after "eigenpairs", and only when set.
TEST(ChooseEigenpairs, ReportRecordsTheRule) {
  SpangyReportInput in;
  in.eigenvalues.resize(3);
  in.eigenvalues << 0, 1, 4;
  in.bands = {{0, 0}, {1, 2}};
  in.power = {1.0, 2.0};
  in.parcels = {{1, 1}};
  nlohmann::ordered_json j = spangy_report(in);
  EXPECT_FALSE(j.contains("eigenpairs_rule"));
  EigenpairChoice c;
  c.lambda_1 = 1;
  c.end_lambda = 2048;
  c.below_end = 2;
  c.eigenpairs = 3;
  in.eigenpairs_rule = eigenpair_choice_json(c);
  j = spangy_report(in);
  auto it = j.begin();
  while (it.key() != "eigenpairs") ++it;
  ++it;
  EXPECT_EQ(it.key(), "eigenpairs_rule");
  EXPECT_EQ(j["eigenpairs_rule"].dump(),
            "{\"rule\":\"band6\",\"end_ratio\":2048.0,\"lambda_1\":1.0,\"end_lambda\":2048.0,"
            "\"weyl_estimate\":0.0,\"below_end\":2,\"eigenpairs\":3}");
}
