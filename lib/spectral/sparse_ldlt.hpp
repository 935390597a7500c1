// LDL^T factorisation of a sparse symmetric, possibly indefinite matrix
// (no pivoting, AMD ordering) with its inertia, for shift-invert eigen-solves.
//
// Backend: CHOLMOD's simplicial LDL^T when built with -DFOLDKIT_CHOLMOD=1
// and linked with -lcholmod (its triangular solves run about twice as fast as
// Eigen's on surface Laplacians), otherwise Eigen's SimplicialLDLT.
#pragma once
#include <memory>
#include <string>

#include "spectral/sparse_matrix.hpp"

namespace foldkit {

class SparseLDLT {
 public:
  SparseLDLT();
  ~SparseLDLT();
  SparseLDLT(SparseLDLT&&) noexcept;
  SparseLDLT& operator=(SparseLDLT&&) noexcept;

  // Factors A (#n by #n, both triangles stored). Returns false when the
  // factorisation breaks down, a pivot is below 1e-13 times the largest (A is
  // singular or nearly so), or the largest pivot exceeds 1e5 times the largest
  // diagonal entry of A (pivot growth: inertia and solves untrustworthy).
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
