// Unrestarted shift-invert Lanczos (docs/design.md section 5.5, "Own
// Lanczos"): the nev eigenpairs of L phi = lambda B phi nearest a shift
// sigma, from the operator OP = (L - sigma B)^-1 B, which is self-adjoint in
// the B inner product. Its eigenvalues theta = 1 / (lambda - sigma); the
// wanted ones are the nev largest |theta|.
//
// Why not ARPACK's dsaupd: it forms each new vector's coefficients against
// the whole basis (h = V^T B OP q_j, all of them, alpha and beta included),
// so the subtraction cancels most of the vector and its DGKS test asks for
// a second Gram-Schmidt pass nearly every step: four passes over the #V x
// ncv basis, memory bound, half of spangy's CPU on a 41k-vertex cortex; and
// its implicit restarts redo part of the basis. Here the three-term
// recurrence takes alpha and beta first, so what is left for the pass
// against the whole basis is only the rounding of the solves (about eps
// times the condition number of L - sigma B, amplified by up to
// |theta_max| / beta per step): one pass (reading the basis once, 8 columns
// at a time) keeps the basis orthonormal to rounding, and a second pass runs only when the first
// removed a large part of the vector. No restarts: the basis grows until the
// nev wanted Ritz values satisfy ARPACK's test (Ritz estimate beta_m |s_mi|
// <= tol max(eps^2/3, |theta_i|)), checked every max(8, m/16) steps; about
// 2.1 vectors per eigenpair on lh.gii against ARPACK's 2.6 applies.
// (Simon's partial re-orthogonalisation was tried first: its estimate of the
// loss of orthogonality assumes eps-sized rounding in OP and missed the
// solves' by four orders of magnitude.)
//
// Repeated eigenvalues: a single-vector Krylov space meets each distinct
// eigenvalue once in exact arithmetic, so a copy of a repeated one (exact
// on symmetric meshes: an icosphere keeps multiplets of up to 5) is found
// only if rounding brings it in, and the convergence test cannot see a
// missing one. The caller checks the count by inertia (eigen_solve's
// complete_run: factorisations just inside the range an unsliced run, or a
// slice that disagrees with a neighbour, found) and looks for what is
// missing with a run deflated by the pairs found (`deflate`). A breakdown (beta at the rounding
// level of |OP q_j|: an invariant subspace) continues from a fresh vector; checks never run right
// after one. Single-threaded; the same inputs give the same bytes (fixed operation order, 64-byte
// aligned basis columns).
#pragma once
#include <Eigen/Core>
#include <atomic>
#include <functional>

#include "spectral/sparse_matrix.hpp"

namespace foldkit {

struct LanczosCounters {
  int steps = 0;           // Lanczos steps (tridiagonal size m)
  int applies = 0;         // operator applies (steps, the start vector, fresh vectors)
  int second_passes = 0;   // second Gram-Schmidt passes (after a cancellation)
  int checks = 0;          // convergence checks (eigen-decompositions of T)
  int limit = 0;           // the step limit used (max_steps capped at #V)
  int converged = 0;       // wanted Ritz values converged at the end
  double solve_cpu = 0;    // CPU s in the solves with L - sigma B
  double lanczos_cpu = 0;  // CPU s in the recurrence, re-orthogonalisation, checks
  double ritz_cpu = 0;     // CPU s forming the Ritz vectors
};

struct ShiftInvertProblem {
  const SparseMatrixd* L = nullptr;  // #V x #V, symmetric positive semi-definite
  const SparseMatrixd* B = nullptr;  // #V x #V, symmetric positive definite
  double sigma = 0;                  // shift, 1/length^2
  // y = (L - sigma B)^-1 x, x and y #V doubles, not overlapping.
  std::function<void(const double* x, double* y)> solve;
};

// The nev eigenpairs nearest p.sigma. start: #V doubles (any vector not
// B-orthogonal to the wanted eigenvectors). max_steps: basis size limit
// (vectors; the basis holds #V x (max_steps + 1) doubles of address space,
// of which only the columns reached are touched).
// tol: ARPACK's relative tolerance (0 = machine precision).
// values: nev doubles, ascending lambda; vectors: #V x nev column-major,
// B-orthonormal. applies, when given, counts steps as they are made (for
// progress). Returns true when all nev converged within max_steps; false
// leaves values and vectors unspecified and counters.converged telling how
// many had.
// deflate: #V x k B-orthonormal vectors (eigenvectors found before, k + nev
// < #V) whose span the run stays out of: it then finds the nev eigenpairs
// nearest sigma in their B-orthogonal complement. Null: none.
bool lanczos_shift_invert(const ShiftInvertProblem& p, const double* start, int nev, int max_steps,
                          double tol, double* values, double* vectors, LanczosCounters& counters,
                          std::atomic<long>* applies = nullptr,
                          const Eigen::MatrixXd* deflate = nullptr);

}  // namespace foldkit
