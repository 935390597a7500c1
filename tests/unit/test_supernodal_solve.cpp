// spectral/supernodal_solve: solves by supernodes with a factor taken from
// Eigen's SimplicialLDLT (an independent factorisation), against Eigen's own
// solves; and SparseLDLT's (CHOLMOD factor, supernodal solves) against x
// known by construction on a surface-sized indefinite matrix.
// GCC 12 false positive inside Eigen AVX-512 kernels.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <gtest/gtest.h>

#include <Eigen/SparseCholesky>
#include <vector>

#include "mesh/icosphere.hpp"
#include "spectral/laplace_beltrami.hpp"
#include "spectral/sparse_ldlt.hpp"
#include "spectral/supernodal_solve.hpp"

using namespace foldkit;

namespace {

using NaturalLDLT = Eigen::SimplicialLDLT<SparseMatrixd, Eigen::Lower, Eigen::NaturalOrdering<int>>;

// Two halves, each a block tridiagonal chain of nb dense 3 x 3 blocks whose
// every node is also coupled to `border` nodes after it, then `top` nodes
// coupled to both borders (nested dissection by hand). In natural order the
// factor has supernodes of 3 columns (the chains, the column-by-column
// path), one of `border` columns per half with the top's rows below it (the
// dense kernels, triangular and off-diagonal: the top follows the second
// half, not the first border) and the top's own. Pseudo-random values and a
// diagonal that leaves A indefinite.
SparseMatrixd nested_dissection(int nb, int border, int top) {
  const int half = 3 * nb + border, n = 2 * half + top;
  std::vector<Eigen::Triplet<double>> t;
  unsigned s = 12345;
  auto rnd = [&s]() {
    s = s * 1103515245u + 12345u;
    return double((s >> 8) & 0xffff) / 65535.0 - 0.5;
  };
  auto couple = [&](int i, int j) {
    const double v = rnd();
    t.emplace_back(i, j, v);
    t.emplace_back(j, i, v);
  };
  for (int h = 0; h < 2; ++h) {
    const int o = h * half, sep = o + 3 * nb;
    for (int b = 0; b < nb; ++b)
      for (int i = o + 3 * b; i < o + 3 * b + 3; ++i) {
        for (int j = i + 1; j < o + 3 * b + 6 && j < sep; ++j) couple(i, j);
        for (int j = sep; j < sep + border; ++j) couple(i, j);
      }
    for (int i = sep; i < sep + border; ++i) {
      for (int j = i + 1; j < sep + border; ++j) couple(i, j);
      for (int j = 2 * half; j < n; ++j) couple(i, j);
    }
  }
  for (int i = 2 * half; i < n; ++i)
    for (int j = i + 1; j < n; ++j) couple(i, j);
  for (int i = 0; i < n; ++i) t.emplace_back(i, i, (i % 5 == 2 ? -3.0 : 3.0) + rnd());
  SparseMatrixd A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

// Eigen's factor in CHOLMOD's simplicial layout: per column D first, then
// L's entries below the diagonal.
struct Layout {
  std::vector<int> p, i, nz;
  std::vector<double> x;
};
Layout layout(const NaturalLDLT& f, int n) {
  const SparseMatrixd L = f.matrixL();
  const Eigen::VectorXd D = f.vectorD();
  Layout out;
  for (int j = 0; j < n; ++j) {
    out.p.push_back(static_cast<int>(out.i.size()));
    out.i.push_back(j);
    out.x.push_back(D[j]);
    for (SparseMatrixd::InnerIterator it(L, j); it; ++it)
      if (it.row() > j) out.i.push_back(static_cast<int>(it.row())), out.x.push_back(it.value());
    out.nz.push_back(static_cast<int>(out.i.size()) - out.p.back());
  }
  return out;
}

}  // namespace

TEST(SupernodalSolve, MatchesEigensSolveOnAnIndefiniteFactor) {
  const int nb = 100, border = 40, top = 12, n = 2 * (3 * nb + border) + top;
  const SparseMatrixd A = nested_dissection(nb, border, top);
  NaturalLDLT f(A);
  ASSERT_EQ(f.info(), Eigen::Success);
  ASSERT_LT(f.vectorD().minCoeff(), 0.0);
  const Layout l = layout(f, n);
  const SupernodalSolve s(n, l.p.data(), l.i.data(), l.nz.data(), l.x.data());
  // Supernodes of 3 columns for the chains (the column-by-column path),
  // the last blocks of a chain joining its border (the dense path): fewer
  // than n / 3 in all (one per column if none were found).
  EXPECT_LT(s.supernodes(), n / 3);
  Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1, 3), x(n);
  for (int r = 0; r < n; r += 7) b[r] += 2;
  s.solve(b.data(), x.data());
  const Eigen::VectorXd want = f.solve(b);
  EXPECT_LT((x - want).cwiseAbs().maxCoeff(), 1e-11 * want.cwiseAbs().maxCoeff());
  EXPECT_LT((A * x - b).cwiseAbs().maxCoeff(), 1e-11 * b.cwiseAbs().maxCoeff());
  // In place, as SparseLDLT calls it.
  Eigen::VectorXd y = b;
  s.solve(y.data(), y.data());
  EXPECT_EQ(y, x);
}

// A surface Laplacian shifted into its spectrum, factored by CHOLMOD with
// METIS (supernodes of every width, 1 to hundreds of columns) and solved by
// supernodes inside SparseLDLT.
TEST(SupernodalSolve, SurfaceShiftSolvesToRounding) {
  Mesh m = icosphere(5);  // 10,242 vertices
  SparseMatrixd L, B;
  laplace_beltrami(m.points, m.cells, L, B);
  // Unit sphere: eigenvalues near l (l + 1), (l + 1)^2 of them up to l; 35
  // lies between l = 5 and 6, so 36 are below it.
  const SparseMatrixd A = L - 35.0 * B;
  SparseLDLT f;
  ASSERT_TRUE(f.factor(A)) << f.failure();
  EXPECT_EQ(f.negative_pivots(), 36);
  const int n = static_cast<int>(A.rows());
  Eigen::VectorXd x(n);
  for (int i = 0; i < n; ++i) x[i] = std::sin(0.37 * i) + 0.5 * m.points(i, 2);
  const Eigen::VectorXd b = A * x;
  Eigen::VectorXd y(n);
  f.solve(b.data(), y.data());
  // x is known; the condition number of A is about 1e5 here.
  EXPECT_LT((y - x).cwiseAbs().maxCoeff(), 1e-8 * x.cwiseAbs().maxCoeff());
  EXPECT_LT((A * y - b).cwiseAbs().maxCoeff(), 1e-12 * b.cwiseAbs().maxCoeff());
}
