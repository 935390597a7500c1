// LDL^T factorisation of a sparse symmetric, possibly indefinite matrix
// (no pivoting, fill-reducing ordering) with its inertia, for shift-invert
// eigen-solves.
//
// Backend: CHOLMOD's simplicial LDL^T when built with -DFOLDKIT_CHOLMOD=1
// and linked with -lcholmod, solved by supernodes (spectral/
// supernodal_solve.hpp: 1.5x faster than CHOLMOD's own simplicial solves on
// lh.gii, which ran about twice as fast as Eigen's), otherwise Eigen's
// SimplicialLDLT (AMD).
//
// Ordering (CHOLMOD): METIS nested dissection where CHOLMOD has it, AMD
// otherwise. On the 41k-vertex lh.gii cortex METIS leaves 30% fewer factor
// entries than AMD (1.79M against 2.56M): solves take 4.3 ms instead of 6.5,
// numeric factorisations 0.15 s instead of 0.6 (results/bench/SPANGY.md).
// The ordering costs more (0.2 s against 0.03), so it is computed once per
// pattern (SparseLDLTAnalysis) and shared by every shift sigma: L - sigma B
// has the same pattern for all of them.
#pragma once
#include <cstdint>
#include <memory>
#include <string>

#include "spectral/sparse_matrix.hpp"

namespace foldkit {

// Symbolic analysis of one sparsity pattern: fill-reducing ordering,
// elimination tree, column counts. Immutable once built; one analysis may
// serve factorisations in several threads at once.
class SparseLDLTAnalysis {
 public:
  // The pattern of A (#n by #n, both triangles stored); values are ignored.
  // Throws Error when the analysis fails.
  explicit SparseLDLTAnalysis(const SparseMatrixd& A);
  ~SparseLDLTAnalysis();
  SparseLDLTAnalysis(const SparseLDLTAnalysis&) = delete;
  SparseLDLTAnalysis& operator=(const SparseLDLTAnalysis&) = delete;

  // Entries of the factor L, diagonal included (the memory a factor holds).
  std::int64_t factor_nonzeros() const;
  // "metis", "amd" (CHOLMOD) or "eigen-amd".
  const char* ordering() const;

  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

class SparseLDLT {
 public:
  SparseLDLT();
  ~SparseLDLT();
  SparseLDLT(SparseLDLT&&) noexcept;
  SparseLDLT& operator=(SparseLDLT&&) noexcept;

  // Factors A (#n by #n, both triangles stored), with `analysis` of A's
  // pattern (throws Error when A's pattern is not the analysed one), or with
  // an analysis of its own. Returns false when the factorisation breaks down,
  // a pivot is below 1e-13 times the largest (A is singular or nearly so), or
  // the largest pivot exceeds 1e5 times the largest diagonal entry of A
  // (pivot growth: inertia and solves untrustworthy).
  bool factor(const SparseMatrixd& A, const SparseLDLTAnalysis& analysis);
  bool factor(const SparseMatrixd& A);
  // Number of negative pivots = number of negative eigenvalues of A
  // (Sylvester's law of inertia).
  int negative_pivots() const;
  // Why the last factor() returned false (empty after a success), e.g.
  // "smallest |pivot| 3e-15 of the largest 1.2" or the CHOLMOD status.
  const std::string& failure() const;
  // x = A^-1 b; b and x hold n values and must not overlap. Not reentrant:
  // one caller at a time per object.
  void solve(const double* b, double* x) const;

  // "cholmod" or "eigen".
  static const char* backend();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace foldkit
