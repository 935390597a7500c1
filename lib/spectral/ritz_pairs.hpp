// The wanted Ritz pairs of a shift-invert Lanczos run, for both methods
// (ARPACK's dsaupd in eigen_solve, our unrestarted one in spectral/lanczos;
// docs/design.md section 5.5): the nev eigenvalues theta of the projected
// tridiagonal T largest in |theta| (nearest the shift), their Ritz vectors
// z = V s plus ARPACK's purification step for shift-invert (z += r s_m /
// theta, one step of inverse iteration), and as eigenvalue the Rayleigh
// quotient z^T L z / z^T B z, not sigma + 1/theta: T carries rounding of
// about eps |theta_max| (the solves' condition number), which moves
// sigma + 1/theta by eps |theta_max| / theta^2 (1e-7 relative for the far
// pairs of a shift 1e-12 from an eigenvalue, seen in CI's -O1 build); the
// quotient's error is the square of the vector's and sees L and B only.
#pragma once
#include <Eigen/Core>

#include "spectral/sparse_matrix.hpp"

namespace foldkit {

// theta: m eigenvalues of T, S: m x m its eigenvectors (columns); V: #V x m
// Lanczos basis (any column stride); r: #V doubles, the residual direction
// (null when the last block ended in an invariant subspace), r_scale its
// factor (beta_m for a unit q_m+1, 1 for ARPACK's resid); L, B: #V x #V.
// values: nev doubles, ascending; vectors: #V x nev column-major, in the
// same order. nev <= m.
void ritz_pairs(const Eigen::VectorXd& theta, const Eigen::MatrixXd& S,
                const Eigen::Ref<const Eigen::MatrixXd, 0, Eigen::OuterStride<>>& V,
                const double* r, double r_scale, const SparseMatrixd& L, const SparseMatrixd& B,
                int nev, double* values, double* vectors);

}  // namespace foldkit
