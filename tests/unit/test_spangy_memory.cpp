// spangy's memory model (lib/spangy_memory): factor sizes from a symbolic
// analysis against counts known in closed form, and the structure of the
// estimate. The estimate against a measured peak RSS is checked in
// tests/cli/spangy_failures.sh.
#include <gtest/gtest.h>

#include <vector>

#include "spectral/eigen_solve.hpp"
#include "spectral/spangy_memory.hpp"

using namespace foldkit;

namespace {

SparseMatrixd from_pattern(int n, const std::vector<std::pair<int, int>>& edges) {
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i) t.emplace_back(i, i, 4.0);
  for (auto [a, b] : edges) {
    t.emplace_back(a, b, -1.0);
    t.emplace_back(b, a, -1.0);
  }
  SparseMatrixd A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

}  // namespace

TEST(LdltFactorNonzeros, ClosedForms) {
  const int n = 50;
  // Path: eliminating any vertex of a path leaves a path, so each column of
  // L has at most two entries below the diagonal and the last none, the one
  // before it at most one: between 2n - 1 (no fill, the order along the path)
  // and 3n - 3 (the nested dissection METIS picks fills some).
  std::vector<std::pair<int, int>> path;
  for (int i = 0; i + 1 < n; ++i) path.emplace_back(i, i + 1);
  EXPECT_GE(ldlt_factor_nonzeros(from_pattern(n, path)), 2 * n - 1);
  EXPECT_LE(ldlt_factor_nonzeros(from_pattern(n, path)), 3 * n - 3);
  // No off-diagonal entries: the diagonal alone.
  EXPECT_EQ(ldlt_factor_nonzeros(from_pattern(n, {})), n);
  // Star: the hub eliminated last (minimum degree) gives no fill: 2n - 1;
  // eliminated first it would fill the whole matrix.
  std::vector<std::pair<int, int>> star;
  for (int i = 1; i < n; ++i) star.emplace_back(0, i);
  EXPECT_EQ(ldlt_factor_nonzeros(from_pattern(n, star)), 2 * n - 1);
  // Dense: n (n + 1) / 2 whatever the order.
  std::vector<std::pair<int, int>> all;
  for (int i = 0; i < 12; ++i)
    for (int j = i + 1; j < 12; ++j) all.emplace_back(i, j);
  EXPECT_EQ(ldlt_factor_nonzeros(from_pattern(12, all)), 12 * 13 / 2);
  // Two dense blocks of 7 and 5: no elimination order fills between them.
  std::vector<std::pair<int, int>> blocks;
  for (int i = 0; i < 7; ++i)
    for (int j = i + 1; j < 7; ++j) blocks.emplace_back(i, j);
  for (int i = 7; i < 12; ++i)
    for (int j = i + 1; j < 12; ++j) blocks.emplace_back(i, j);
  EXPECT_EQ(ldlt_factor_nonzeros(from_pattern(12, blocks)), 7 * 8 / 2 + 5 * 6 / 2);
}

// The slice plan the estimate shares with eigen_solve: ceil(N / m) made
// even, m = 100 above 8000 vertices, 40 below; one run for N <= 1.5 m.
TEST(SpangyMemory, PlannedSlices) {
  EXPECT_EQ(planned_slices(40962, 1500, 0), 16);
  EXPECT_EQ(planned_slices(40962, 1400, 0), 14);
  EXPECT_EQ(planned_slices(40962, 150, 0), 1);
  EXPECT_EQ(planned_slices(40962, 151, 0), 2);
  EXPECT_EQ(planned_slices(5000, 100, 0), 4);  // 3 runs of 40, made even
  EXPECT_EQ(planned_slices(5000, 1500, 30), 50);
  EXPECT_EQ(planned_slices(40962, 1500, 0, false), 1);
}

TEST(SpangyMemory, Structure) {
  SpangyMemoryInput in;
  in.vertices = 40962;
  in.matrix_nonzeros = 7 * 40962;
  in.factor_nonzeros = 58 * 40962;
  in.eigenpairs = 1500;
  in.workers = 1;
  const SpangyMemory one = spangy_memory(in);
  EXPECT_DOUBLE_EQ(one.eigenvectors, 8.0 * 1500 * 40962);
  EXPECT_EQ(one.slices, 16);  // 100 eigenpairs a slice above 8000 vertices, 15 made even
  // The results block holds every eigenvector at least once.
  EXPECT_GE(one.results, one.eigenvectors);
  EXPECT_LE(one.results, 1.5 * one.eigenvectors);
  EXPECT_GE(one.total, one.matrices + one.factors + 2 * one.results);
  // More workers: more Lanczos bases at once, never more than slices.
  in.workers = 4;
  const SpangyMemory four = spangy_memory(in);
  EXPECT_DOUBLE_EQ(four.lanczos, 4 * one.lanczos);
  in.workers = 100;
  EXPECT_DOUBLE_EQ(spangy_memory(in).lanczos, 16 * one.lanczos);
  // ARPACK's basis is 2 nev + 1 vectors, the unrestarted method's up to
  // about 3 nev (modelled 3 nev + 20).
  in.workers = 1;
  in.arpack = true;
  const SpangyMemory arpack = spangy_memory(in);
  EXPECT_LT(arpack.lanczos, one.lanczos);
  EXPECT_GT(arpack.lanczos, 0.6 * one.lanczos);
  in.arpack = false;
  // Eigenpairs from a file: the matrices and the eigenvectors only.
  in.solve = false;
  const SpangyMemory file = spangy_memory(in);
  EXPECT_DOUBLE_EQ(file.total, file.matrices + file.eigenvectors);
  EXPECT_EQ(file.factors, 0);
  // One slice (N <= 1.5 x 100): one factor, one run of N pairs.
  in.solve = true;
  in.eigenpairs = 100;
  const SpangyMemory small = spangy_memory(in);
  EXPECT_EQ(small.slices, 1);
  EXPECT_DOUBLE_EQ(small.results, 8.0 * 100 * 40963);
  // Physical memory is known on Linux.
  EXPECT_GT(physical_memory_bytes(), 1e8);
}
