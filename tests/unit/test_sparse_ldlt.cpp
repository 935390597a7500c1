// spectral/sparse_ldlt: one symbolic analysis shared by factorisations of
// matrices with the same pattern (L - sigma B for every shift), against
// solutions and inertias known by construction.
// GCC 12 false positive inside Eigen AVX-512 kernels.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/error.hpp"
#include "spectral/sparse_ldlt.hpp"

using namespace foldkit;

namespace {

// 1D Laplacian of a ring of n nodes: 2 on the diagonal, -1 to each neighbour.
// Eigenvalues 2 - 2 cos(2 pi k / n), k = 0..n-1 (0, then pairs).
SparseMatrixd ring(int n) {
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i) {
    t.emplace_back(i, i, 2.0);
    t.emplace_back(i, (i + 1) % n, -1.0);
    t.emplace_back((i + 1) % n, i, -1.0);
  }
  SparseMatrixd A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

SparseMatrixd identity(int n) {
  SparseMatrixd I(n, n);
  I.setIdentity();
  return I;
}

}  // namespace

TEST(SparseLDLT, SharedAnalysisSolvesEveryShift) {
  const int n = 64;
  const SparseMatrixd L = ring(n), I = identity(n);
  const SparseLDLTAnalysis analysis(L + I);
  EXPECT_GE(analysis.factor_nonzeros(), 2 * n);  // at least the diagonal and the ring
  Eigen::VectorXd x(n);
  for (int i = 0; i < n; ++i) x[i] = 1.0 + 0.25 * i - 0.01 * i * i;
  // Shifts between eigenvalues: sigma = 1.05 lies between 2 - 2 cos(2 pi k / 64)
  // for k = 10 (0.903) and k = 11 (1.098): 1 + 2 * 10 = 21 eigenvalues below;
  // 2.9 between k = 20 (2.882) and 21 (2.981): 41 below; -0.5: none below
  // (positive definite). (Integer shifts would meet exact zero pivots along
  // the ring: 1 - 1/1 = 0.)
  for (auto [sigma, below] : {std::pair{1.05, 21}, std::pair{-0.5, 0}, std::pair{2.9, 41}}) {
    const SparseMatrixd A = L - sigma * I;
    SparseLDLT f;
    ASSERT_TRUE(f.factor(A, analysis)) << sigma << ": " << f.failure();
    EXPECT_EQ(f.negative_pivots(), below) << sigma;
    const Eigen::VectorXd b = A * x;
    Eigen::VectorXd y(n);
    f.solve(b.data(), y.data());
    EXPECT_LT((y - x).cwiseAbs().maxCoeff(), 1e-10) << sigma;
  }
}

TEST(SparseLDLT, OwnAnalysisMatchesSharedOne) {
  const int n = 40;
  const SparseMatrixd A = ring(n) - 1.3 * identity(n);
  SparseLDLT own, shared;
  const SparseLDLTAnalysis analysis(A);
  ASSERT_TRUE(own.factor(A));
  ASSERT_TRUE(shared.factor(A, analysis));
  EXPECT_EQ(own.negative_pivots(), shared.negative_pivots());
  Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1, 2), y1(n), y2(n);
  own.solve(b.data(), y1.data());
  shared.solve(b.data(), y2.data());
  EXPECT_EQ(y1, y2);  // same ordering, same arithmetic
}

TEST(SparseLDLT, SingularShiftIsRefused) {
  // sigma = 0 is an eigenvalue of the ring Laplacian (constants).
  const SparseMatrixd L = ring(32);
  SparseLDLT f;
  EXPECT_FALSE(f.factor(L));
  EXPECT_FALSE(f.failure().empty());
}

TEST(SparseLDLT, OtherPatternIsAnError) {
  const SparseMatrixd L = ring(16);
  const SparseLDLTAnalysis analysis(identity(16));
  SparseLDLT f;
  try {
    f.factor(L, analysis);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("analysed sparsity pattern"), std::string::npos)
        << e.what();
  }
}

TEST(SparseLDLT, OrderingIsMetisWithCholmod) {
  const SparseLDLTAnalysis analysis(ring(8));
  if (std::string(SparseLDLT::backend()) == "cholmod")
    EXPECT_STREQ(analysis.ordering(), "metis");
  else
    EXPECT_STREQ(analysis.ordering(), "eigen-amd");
}
