// The N smallest eigenpairs of the generalised symmetric problem
// L phi = lambda B phi (L positive semi-definite, B positive definite), by
// shift-invert Lanczos (our own unrestarted one, spectral/lanczos.hpp, or
// ARPACK's dsaupd in mode 3) with a sparse LDL^T factorisation of L - sigma B.
//
// Large N is split into spectrum slices: one Lanczos run per shift sigma_k,
// each asking only for the eigenpairs near its shift (small Krylov basis).
// Sylvester's law of inertia (negative pivots of the LDL^T of L - sigma_k B =
// number of eigenvalues below sigma_k) gives the global index of every
// eigenvalue a run finds, so no eigenpair is missed or duplicated: runs
// overlap, and adjacent runs must agree on the eigenvalues they share.
//
// ARPACK keeps its state in Fortran SAVE variables (not reentrant), so runs
// proceed in parallel in forked worker processes. Each run depends only on
// its shift and a fixed starting vector: results are identical for any
// number of workers.
#pragma once
#include <Eigen/Core>
#include <functional>
#include <string>

#include "spectral/sparse_matrix.hpp"

namespace foldkit {

// The Lanczos method of every run: our own unrestarted one
// (spectral/lanczos.hpp: one Gram-Schmidt pass per step and no restarts,
// about half of ARPACK's CPU on large meshes), or ARPACK's dsaupd (implicit
// restarts, two Gram-Schmidt passes per step; kept as the independent
// reference the tests compare with).
enum class LanczosMethod { unrestarted, arpack };

struct EigenSolveOptions {
  LanczosMethod method = LanczosMethod::unrestarted;
  // ARPACK implicit restarts allowed per Lanczos run (iparam(3)).
  int max_iterations = 3000;
  // Unrestarted method: Lanczos vectors allowed per run of nev eigenpairs before
  // it counts as not converged; 0 = 6 nev + 100 (capped at #V). Unused
  // columns of the basis are never touched, so they cost no memory.
  int max_steps = 0;
  // ARPACK relative accuracy of Ritz values; 0 = machine precision.
  // (Looser values save a restart now and then but let Lanczos stop before
  // it has found every copy of a repeated eigenvalue.)
  double tolerance = 0.0;
  // Eigenpairs per Lanczos run when slicing; 0 = automatic.
  int slice_eigenpairs = 0;
  // false: a single shift-invert run for all N pairs (as slam does; slow for
  // large N, kept as the reference the slicing is tested against).
  bool slicing = true;
  // Lanczos runs at once (worker processes). Does not change the results.
  int workers = 1;
  // Called from the calling thread now and then: work done of total, status.
  std::function<void(double done, double total, const std::string& status)> progress;
};

struct EigenSolveStats {
  double factorisation_s = 0;  // wall time of all LDL^T factorisations
  double lanczos_s = 0;        // wall time of the Lanczos runs
  int slices = 0;              // Lanczos runs
  long operator_applies = 0;   // solves with L - sigma B, all runs
  int restarts = 0;            // ARPACK restarts, all runs (0 with the unrestarted method)
  long second_passes = 0;      // unrestarted method: second Gram-Schmidt passes, all runs
  // CPU seconds summed over runs: solves with L - sigma B, ARPACK itself
  // (re-orthogonalisation, restarts), Ritz vector assembly.
  double solve_cpu_s = 0, arpack_cpu_s = 0, ritz_cpu_s = 0;
};

struct EigenPairs {
  Eigen::VectorXd values;   // N eigenvalues, ascending (1/length^2)
  Eigen::MatrixXd vectors;  // #V by N, column i B-orthonormal eigenvector of values(i)
  EigenSolveStats stats;
};

// Lanczos runs eigen_solve plans for N eigenpairs of a #V = n surface: one
// without slicing (or N <= 1.5 m), otherwise ceil(N / m) rounded up to an
// even count, m = slice_eigenpairs, or 40 below 8000 vertices and 100 above
// when it is 0. Even, because the runs take about the same time and two
// workers (spangy's default --threads on two cores) then finish together:
// 15 runs would leave one worker idle for the last (lh.gii, N = 1500). The
// count depends on n and N only, so results never depend on the workers.
int planned_slices(int n, int N, int slice_eigenpairs, bool slicing = true);

// Inputs: L, B  #V by #V symmetric (see laplace_beltrami.hpp); N < #V.
// Throws Error on a failed factorisation or when ARPACK does not converge
// (naming the shift, ARPACK's info code and the iterations taken).
EigenPairs eigen_solve(const SparseMatrixd& L, const SparseMatrixd& B, int N,
                       const EigenSolveOptions& options = {});

}  // namespace foldkit
