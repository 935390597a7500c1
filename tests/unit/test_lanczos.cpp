// The unrestarted shift-invert Lanczos (spectral/lanczos.hpp) against a
// dense generalised eigen-solver (Eigen's, an independent method) on small
// surfaces.
// GCC 12 false positive inside Eigen AVX-512 GEMM kernels.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "mesh/icosphere.hpp"
#include "spectral/lanczos.hpp"
#include "spectral/laplace_beltrami.hpp"
#include "spectral/sparse_ldlt.hpp"
#include "support/test_shapes.hpp"

using namespace foldkit;

namespace {

struct Problem {
  SparseMatrixd L, B;
  Eigen::VectorXd values;   // all eigenvalues, ascending (dense solver)
  Eigen::MatrixXd vectors;  // B-orthonormal
  explicit Problem(const Mesh& m) {
    laplace_beltrami(m.points, m.cells, L, B);
    const Eigen::MatrixXd Ld = L, Bd = B;
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(Ld, Bd);
    values = es.eigenvalues();
    vectors = es.eigenvectors();
  }
  // The nev eigenvalues nearest sigma, ascending.
  std::vector<double> nearest(double sigma, int nev) const {
    std::vector<int> idx(static_cast<std::size_t>(values.size()));
    std::iota(idx.begin(), idx.end(), 0);
    std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) {
      return std::abs(values[a] - sigma) < std::abs(values[b] - sigma);
    });
    std::vector<double> v;
    for (int k = 0; k < nev; ++k) v.push_back(values[idx[static_cast<std::size_t>(k)]]);
    std::sort(v.begin(), v.end());
    return v;
  }
};

// icosphere(2): 162 vertices, repeated eigenvalues.
Mesh icosphere_problem() {
  return icosphere(2);
}

struct Outcome {
  bool ok = false;
  Eigen::VectorXd values;
  Eigen::MatrixXd vectors;
  LanczosCounters c;
};

Outcome run(const Problem& pr, double sigma, int nev, const Eigen::VectorXd& start, int steps) {
  SparseMatrixd A = pr.L - sigma * pr.B;
  SparseLDLT f;
  EXPECT_TRUE(f.factor(A));
  ShiftInvertProblem p;
  p.L = &pr.L;
  p.B = &pr.B;
  p.sigma = sigma;
  p.solve = [&](const double* x, double* y) { f.solve(x, y); };
  Outcome r;
  r.values.resize(nev);
  r.vectors.resize(pr.L.rows(), nev);
  r.ok =
      lanczos_shift_invert(p, start.data(), nev, steps, 0, r.values.data(), r.vectors.data(), r.c);
  return r;
}

void expect_eigenpairs(const Problem& pr, const Outcome& r, double sigma, double rel = 1e-10,
                       double rel_values = 1e-10) {
  const int nev = static_cast<int>(r.values.size());
  const std::vector<double> want = pr.nearest(sigma, nev);
  const double scale = std::abs(want.back()) + std::abs(sigma);
  for (int k = 0; k < nev; ++k)
    EXPECT_NEAR(r.values[k], want[static_cast<std::size_t>(k)], rel_values * scale) << k;
  const Eigen::MatrixXd G = r.vectors.transpose() * (pr.B * r.vectors);
  EXPECT_LT((G - Eigen::MatrixXd::Identity(nev, nev)).cwiseAbs().maxCoeff(), rel);
  const Eigen::MatrixXd R = pr.L * r.vectors - pr.B * r.vectors * r.values.asDiagonal();
  EXPECT_LT(R.cwiseAbs().maxCoeff(), 10 * rel * scale);
}

}  // namespace

// A shift inside the spectrum (L - sigma B indefinite): the eigenvalues on
// both sides of it, as the spectrum slices ask.
TEST(Lanczos, EigenpairsNearAShiftInsideTheSpectrum) {
  const Problem pr(test_generic_surface(2));  // 162 vertices
  const double sigma = 0.5 * (pr.values[40] + pr.values[41]);
  Eigen::VectorXd start = Eigen::VectorXd::Ones(pr.L.rows());
  start[3] = 2;  // not B-orthogonal to any eigenvector in practice
  const Outcome r = run(pr, sigma, 20, start, 150);
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.c.converged, 20);
  EXPECT_LT(r.c.steps, 100);
  expect_eigenpairs(pr, r, sigma);
}

// A start vector in the span of two eigenvectors of a diagonal problem
// spans an invariant subspace exactly (beta = 0 after two steps): the run
// must go on from a fresh vector and still find all nev pairs nearest the
// shift.
TEST(Lanczos, BreakdownContinuesWithAFreshVector) {
  const int n = 60;
  SparseMatrixd L(n, n), B(n, n);
  for (int i = 0; i < n; ++i) {
    L.insert(i, i) = double(i + 1) * double(i + 1);
    B.insert(i, i) = 1;
  }
  const double sigma = 10.2;  // nearest: 9, 16, 4, 25, 1, 36
  ShiftInvertProblem p;
  p.L = &L;
  p.B = &B;
  p.sigma = sigma;
  p.solve = [&](const double* x, double* y) {
    for (int i = 0; i < n; ++i) y[i] = x[i] / (L.coeff(i, i) - sigma);
  };
  Eigen::VectorXd start = Eigen::VectorXd::Zero(n);
  start[2] = 1;  // eigenvalue 9
  start[5] = 1;  // eigenvalue 36
  const int nev = 6;
  Eigen::VectorXd values(nev);
  Eigen::MatrixXd vectors(n, nev);
  LanczosCounters c;
  ASSERT_TRUE(lanczos_shift_invert(p, start.data(), nev, 50, 0, values.data(), vectors.data(), c));
  const double want[nev] = {1, 4, 9, 16, 25, 36};
  for (int k = 0; k < nev; ++k) EXPECT_NEAR(values[k], want[k], 1e-12 * 36) << k;
  const Eigen::MatrixXd G = vectors.transpose() * vectors;
  EXPECT_LT((G - Eigen::MatrixXd::Identity(nev, nev)).cwiseAbs().maxCoeff(), 1e-12);
  for (int k = 0; k < nev; ++k)  // e_i for eigenvalue i^2
    EXPECT_NEAR(std::abs(vectors(static_cast<int>(std::lround(std::sqrt(want[k]))) - 1, k)), 1.0,
                1e-12)
        << k;
}

// A shift within 1e-12 (relative) of an eigenvalue: |theta_max| is about
// 1e12 times the others, which must not make ordinary steps look like
// breakdowns (a threshold relative to |theta_max| took beta = 0.004 for
// one and accepted a residual of 0.1). The solves' condition number (1e12)
// costs the vectors accuracy (residuals about 1e-9 of the scale, so 1e-8 is
// asked of them); the eigenvalues, Rayleigh quotients, keep 1e-10 (as
// sigma + 1/theta the far members of a multiplet split by 1e-7 in the
// sanitizer build).
TEST(Lanczos, ShiftNextToAnEigenvalue) {
  const Problem pr(icosphere_problem());
  const double sigma = pr.values[30] * (1 + 1e-12);
  Eigen::VectorXd start = Eigen::VectorXd::Ones(pr.L.rows());
  start[5] = 3;
  const Outcome r = run(pr, sigma, 20, start, 160);
  ASSERT_TRUE(r.ok);
  expect_eigenpairs(pr, r, sigma, 1e-8, 1e-10);
}

// Too few steps allowed: false, and the counters say how far it got.
TEST(Lanczos, StepLimitReportsFailure) {
  const Problem pr(test_generic_surface(2));
  const Eigen::VectorXd start = Eigen::VectorXd::Ones(pr.L.rows());
  const Outcome r = run(pr, 0.5 * (pr.values[40] + pr.values[41]), 20, start, 24);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.c.steps, 24);
  EXPECT_LT(r.c.converged, 20);
}
