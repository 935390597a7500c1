// Triangular solves with a simplicial LDL^T factor, by supernodes (docs/
// design.md section 5.5, "Blocked solves").
//
// CHOLMOD factors the shifted matrices L - sigma B in simplicial form (its
// supernodal factorisation is LL^T only, and the shifts are indefinite),
// and its simplicial solves walk the factor column by column with an index
// per entry: about 14 GB/s on lh.gii, 40% of spangy's CPU after the own
// Lanczos. A nested-dissection factor is mostly dense separator blocks,
// though (lh.gii: 73% of the 1.79M entries lie in runs of 8 or more
// consecutive columns with nested patterns). This class finds those runs
// (fundamental supernodes: column c + 1's rows are column c's without c),
// copies each into a dense column-major block with one row-index list, and
// solves with dense triangular solves and matrix-vector products per block
// plus one gather or scatter of its off-diagonal rows. Same arithmetic as a
// column-by-column solve up to the order of the sums; deterministic.
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace foldkit {

class SupernodalSolve {
 public:
  SupernodalSolve() = default;
  // The factor in CHOLMOD's simplicial LDL^T layout, already permuted:
  // column j holds nz[j] entries from position p[j] of i (row indices,
  // ascending, the first being j) and x (the first being D_jj, the others
  // L's below the unit diagonal). n columns.
  SupernodalSolve(int n, const int* p, const int* i, const int* nz, const double* x);

  // x = (L D L^T)^-1 b in the factor's (permuted) order; b and x hold n
  // doubles and may be the same array.
  void solve(const double* b, double* x) const;

  int columns() const { return n_; }
  int supernodes() const { return static_cast<int>(first_.size()) - 1; }
  // Doubles held in the dense blocks (the factor's entries, D excluded, plus
  // the zeros above each block's diagonal).
  std::int64_t block_entries() const { return static_cast<std::int64_t>(values_.size()); }

 private:
  int n_ = 0;
  std::vector<int> first_;             // supernode s: columns first_[s] .. first_[s + 1] - 1
  std::vector<std::int64_t> rows_at_;  // start of supernode s's rows in rows_ (size + 1)
  std::vector<int> rows_;              // row indices, the block's own columns first
  // Start of supernode s's block in values_, a multiple of 8 doubles: with
  // the 64-byte aligned storage every vectorised sum then runs in an order
  // fixed by the factor alone, whatever the caller's buffers are.
  std::vector<std::int64_t> block_at_;
  using Aligned = std::vector<double, Eigen::aligned_allocator<double>>;
  Aligned values_;         // blocks, column-major, rows x width, unit diagonal
  std::vector<double> d_;  // D, n
  // Scratch of the widest block: its columns' values, its off-diagonal rows.
  mutable Aligned diag_work_, off_work_;
};

}  // namespace foldkit
