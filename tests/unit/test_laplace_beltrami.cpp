// GCC 12 false positive inside Eigen AVX-512 GEMM kernels.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
// Laplace-Beltrami assembly and the eigen-solver against the reference
// values of $FOLDKIT_SHARED/reference/spectra.md (slam, independent code).
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "mesh/icosphere.hpp"
#include "mesh/surface_measures.hpp"
#include "spectral/eigen_solve.hpp"
#include "spectral/laplace_beltrami.hpp"

using namespace foldkit;

namespace {

Mesh box_mesh() {
  Mesh m;
  m.points.resize(8, 3);
  const double ext[3] = {1, 2, 0.5};
  for (int i = 0; i < 8; ++i) {
    const int c[3] = {(i >> 2) & 1, (i >> 1) & 1, i & 1};
    for (int k = 0; k < 3; ++k) m.points(i, k) = (c[k] - 0.5) * ext[k];
  }
  const int t[12][3] = {{1, 3, 0}, {4, 1, 0}, {0, 3, 2}, {2, 4, 0}, {1, 7, 3}, {5, 1, 4},
                        {5, 7, 1}, {3, 7, 2}, {6, 4, 2}, {2, 7, 6}, {6, 5, 4}, {7, 5, 6}};
  m.cells.resize(12, 3);
  for (int f = 0; f < 12; ++f)
    for (int k = 0; k < 3; ++k) m.cells(f, k) = t[f][k];
  return m;
}

EigenPairs solve(const Mesh& m, int N, EigenSolveOptions o = {}) {
  SparseMatrixd L, B;
  laplace_beltrami(m.points, m.cells, L, B);
  return eigen_solve(L, B, N, o);
}

double max_orthonormality_error(const Mesh& m, const Eigen::MatrixXd& Phi) {
  SparseMatrixd L, B;
  laplace_beltrami(m.points, m.cells, L, B);
  Eigen::MatrixXd G = Phi.transpose() * (B * Phi);
  G -= Eigen::MatrixXd::Identity(G.rows(), G.cols());
  return G.cwiseAbs().maxCoeff();
}

}  // namespace

TEST(LaplaceBeltrami, MatricesOfBox) {
  Mesh m = box_mesh();
  SparseMatrixd L, B;
  laplace_beltrami(m.points, m.cells, L, B);
  // Area 7 = 1^T B 1; constants in the kernel of L; both symmetric.
  EXPECT_NEAR(B.sum(), 7.0, 1e-14);
  Eigen::VectorXd one = Eigen::VectorXd::Ones(8);
  EXPECT_LT((L * one).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LT((Eigen::MatrixXd(L) - Eigen::MatrixXd(L).transpose()).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_NEAR(total_area(m.points, m.cells), 7.0, 1e-14);
}

TEST(LaplaceBeltrami, BoxEigenvalues) {
  const double ref[5] = {0, 1.99766647468559, 5.37024944254656, 7.38658922693569, 17.0853208854239};
  EigenPairs e = solve(box_mesh(), 5);
  EXPECT_LT(std::abs(e.values[0]), 1e-12);
  for (int i = 1; i < 5; ++i) EXPECT_NEAR(e.values[i], ref[i], 1e-8 * ref[i]) << i;
  EXPECT_NEAR(std::abs(e.vectors(0, 0)), 1 / std::sqrt(7.0), 1e-10);
  EXPECT_LT(max_orthonormality_error(box_mesh(), e.vectors), 1e-10);
}

struct IcoRow {
  int subdivisions;
  double area, l1, l2, l3a, l3b, l4a, l4b, l25;
};

class Icosphere : public ::testing::TestWithParam<IcoRow> {};

TEST_P(Icosphere, EigenvaluesAndMultiplicities) {
  const IcoRow r = GetParam();
  Mesh m = icosphere(r.subdivisions);
  EXPECT_NEAR(total_area(m.points, m.cells), r.area, 1e-6);
  EigenPairs e = solve(m, 26);
  const Eigen::VectorXd& v = e.values;
  auto near = [](double a, double b) { return std::abs(a - b) <= 1e-6 * b; };
  EXPECT_LT(std::abs(v[0]), 1e-10);
  // l = 1 (x3), l = 2 (x5), l = 3 (x3 then x4), l = 4 (x5 then x4), then lambda_25.
  const double expect[26] = {0,     r.l1,  r.l1,  r.l1,  r.l2,  r.l2,  r.l2,  r.l2,  r.l2,
                             r.l3a, r.l3a, r.l3a, r.l3b, r.l3b, r.l3b, r.l3b, r.l4a, r.l4a,
                             r.l4a, r.l4a, r.l4a, r.l4b, r.l4b, r.l4b, r.l4b, r.l25};
  // The table's l = 4 split lists the 5-fold value first; sort to compare.
  std::vector<double> want(expect, expect + 26);
  std::sort(want.begin(), want.end());
  for (int i = 1; i < 26; ++i)
    EXPECT_TRUE(near(v[i], want[i])) << "index " << i << ": " << v[i] << " vs " << want[i];
  EXPECT_LT(max_orthonormality_error(m, e.vectors), 1e-10);
}

INSTANTIATE_TEST_SUITE_P(Reference, Icosphere,
                         ::testing::Values(IcoRow{2, 12.3298486, 2.046255, 6.281870, 12.99552,
                                                  13.00757, 22.63741, 22.70777, 35.41631},
                                           IcoRow{3, 12.5064927, 2.011545, 6.069850, 12.24491,
                                                  12.24678, 20.64270, 20.65457, 31.33292},
                                           IcoRow{4, 12.5513539, 2.002885, 6.017428, 12.06101,
                                                  12.06136, 20.15958, 20.16211, 30.33061}));

TEST(LaplaceBeltrami, ConvergesTowardSphericalHarmonics) {
  // Error of l(l+1) for l = 1, 2 shrinks with each subdivision.
  double prev1 = 1e9, prev2 = 1e9;
  for (int s = 2; s <= 4; ++s) {
    EigenPairs e = solve(icosphere(s), 9);
    double e1 = std::abs(e.values[1] - 2), e2 = std::abs(e.values[8] - 6);
    EXPECT_LT(e1, prev1);
    EXPECT_LT(e2, prev2);
    prev1 = e1;
    prev2 = e2;
  }
  EXPECT_LT(prev1, 0.01);
}

TEST(LaplaceBeltrami, NRangeChecked) {
  EXPECT_THROW(solve(box_mesh(), 8), Error);
  EXPECT_THROW(solve(box_mesh(), 0), Error);
}
