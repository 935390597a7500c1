// GCC 12 reports false -Wmaybe-uninitialized inside Eigen's AVX-512 kernels;
// the pragma must precede every Eigen include to take effect.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include "spectral/supernodal_solve.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cstddef>

namespace foldkit {

namespace {
using Block = Eigen::Map<const Eigen::MatrixXd, Eigen::Aligned64, Eigen::OuterStride<>>;
using Vec = Eigen::Map<Eigen::VectorXd, Eigen::Aligned64>;
// Narrower supernodes go column by column (as a simplicial solve does):
// the dense kernels' set-up costs more than they save on them.
constexpr int kDenseWidth = 8;
}  // namespace

SupernodalSolve::SupernodalSolve(int n, const int* p, const int* i, const int* nz, const double* x)
    : n_(n), d_(static_cast<std::size_t>(n)) {
  first_.push_back(0);
  rows_at_.push_back(0);
  block_at_.push_back(0);
  std::size_t widest = 0, most_off = 0;
  for (int j = 0; j < n;) {
    // Column c joins column c - 1's supernode when its rows are c - 1's
    // without c - 1 itself. Testing the counts suffices: when c is c - 1's
    // parent in the elimination tree (its first row below the diagonal),
    // c - 1's rows below c are a subset of c's (Liu, "The role of
    // elimination trees in sparse factorization", 1990), so equal counts
    // mean equal rows.
    int w = 1;
    for (; j + w < n; ++w) {
      const int c = j + w, prev = c - 1;
      if (nz[c] != nz[prev] - 1 || nz[prev] < 2 || i[p[prev] + 1] != c) break;
    }
    const int r = nz[j];
    rows_.insert(rows_.end(), i + p[j], i + p[j] + r);
    const std::size_t base = values_.size();
    const std::size_t size = static_cast<std::size_t>(r) * static_cast<std::size_t>(w);
    values_.resize(base + (size + 7) / 8 * 8, 0.0);
    for (int k = 0; k < w; ++k) {
      const int c = j + k;
      d_[static_cast<std::size_t>(c)] = x[p[c]];
      double* col =
          values_.data() + base + static_cast<std::size_t>(k) * static_cast<std::size_t>(r);
      col[k] = 1.0;
      for (int q = 1; q < nz[c]; ++q) col[k + q] = x[p[c] + q];
    }
    j += w;
    first_.push_back(j);
    rows_at_.push_back(static_cast<std::int64_t>(rows_.size()));
    block_at_.push_back(static_cast<std::int64_t>(values_.size()));
    widest = std::max(widest, static_cast<std::size_t>(w));
    most_off = std::max(most_off, static_cast<std::size_t>(r - w));
  }
  diag_work_.resize(widest);
  off_work_.resize(std::max<std::size_t>(most_off, 1));
}

void SupernodalSolve::solve(const double* b, double* x) const {
  if (x != b) std::copy(b, b + n_, x);
  const int ns = supernodes();
  // Forward: L y = b, block by block.
  for (int s = 0; s < ns; ++s) {
    const int c0 = first_[s], w = first_[s + 1] - c0;
    const int r = static_cast<int>(rows_at_[s + 1] - rows_at_[s]), off = r - w;
    const int* R = rows_.data() + rows_at_[s];
    const double* v = values_.data() + block_at_[s];
    if (w < kDenseWidth) {
      for (int k = 0; k < w; ++k) {
        const double* col = v + static_cast<std::ptrdiff_t>(k) * r;
        const double y = x[R[k]];
        for (int q = k + 1; q < r; ++q) x[R[q]] -= col[q] * y;
      }
      continue;
    }
    const Block blk(v, r, w, Eigen::OuterStride<>(r));
    Vec yd(diag_work_.data(), w);
    yd = Eigen::Map<const Eigen::VectorXd>(x + c0, w);
    blk.topRows(w).triangularView<Eigen::UnitLower>().solveInPlace(yd);
    Eigen::Map<Eigen::VectorXd>(x + c0, w) = yd;
    if (off > 0) {
      Vec t(off_work_.data(), off);
      t.noalias() = blk.bottomRows(off) * yd;
      for (int q = 0; q < off; ++q) x[R[w + q]] -= t[q];
    }
  }
  for (int k = 0; k < n_; ++k) x[k] /= d_[static_cast<std::size_t>(k)];
  // Backward: L^T x = y, the blocks in reverse.
  for (int s = ns; s-- > 0;) {
    const int c0 = first_[s], w = first_[s + 1] - c0;
    const int r = static_cast<int>(rows_at_[s + 1] - rows_at_[s]), off = r - w;
    const int* R = rows_.data() + rows_at_[s];
    const double* v = values_.data() + block_at_[s];
    if (w < kDenseWidth) {
      for (int k = w; k-- > 0;) {
        const double* col = v + static_cast<std::ptrdiff_t>(k) * r;
        double acc = x[R[k]];
        for (int q = k + 1; q < r; ++q) acc -= col[q] * x[R[q]];
        x[R[k]] = acc;
      }
      continue;
    }
    const Block blk(v, r, w, Eigen::OuterStride<>(r));
    Vec yd(diag_work_.data(), w);
    yd = Eigen::Map<const Eigen::VectorXd>(x + c0, w);
    if (off > 0) {
      Vec t(off_work_.data(), off);
      for (int q = 0; q < off; ++q) t[q] = x[R[w + q]];
      yd.noalias() -= blk.bottomRows(off).transpose() * t;
    }
    blk.topRows(w).triangularView<Eigen::UnitLower>().transpose().solveInPlace(yd);
    Eigen::Map<Eigen::VectorXd>(x + c0, w) = yd;
  }
}

}  // namespace foldkit
