// Estimate of the peak memory of a spangy run (issue 7), so that a run that
// cannot fit is refused before the eigen-solve instead of being killed by the
// kernel half an hour into it.
//
// Model of lib/spectral/eigen_solve.cpp (keep in step with it; tests/cli/
// spangy_failures.sh compares the estimate with the measured peak RSS):
//   - K spectrum slices (eigen_solve's slice size m: 40 eigenpairs below 8000
//     vertices, 100 above, or --slice-eigenpairs; one slice when N <= 1.5 m),
//     each with its own LDL^T factor of L - sigma B, all held at once;
//   - each Lanczos run holds a basis of ncv = 2 nev + 1 vectors of #V doubles
//     (plus ncv^2 tridiagonal work), runs go `workers` at a time in forked
//     processes, each with its own basis (ARPACK's ncv; the unrestarted
//     method touches the vectors it reaches: 2.1 nev on lh.gii, up to 3 nev
//     on small meshes, so its runs are modelled with 3 nev + 20);
//   - the results of all runs (about 1.25 N eigenvectors with the overlaps)
//     sit in one block, are copied out of it (twice that for a moment), then
//     into the #V by N eigenvector matrix;
//   - the mesh, curvature and the matrices L and B.
// All quantities in bytes. The estimate counts memory of all processes
// (pages shared by a worker and the parent once), i.e. what the machine must
// have, not the largest single process.
#pragma once
#include <cstdint>

#include "spectral/sparse_matrix.hpp"

namespace foldkit {

struct SpangyMemoryInput {
  std::int64_t vertices = 0;         // #V
  std::int64_t matrix_nonzeros = 0;  // stored entries of L (B has the same pattern), both triangles
  std::int64_t factor_nonzeros = 0;  // entries of one LDL^T factor incl. its diagonal (see below)
  int eigenpairs = 0;                // N
  int slice_eigenpairs = 0;          // eigen_solve's slice_eigenpairs (0 = automatic)
  int workers = 1;                   // Lanczos runs at once (spangy --threads)
  bool solve = true;                 // false: eigenpairs read from a file (no factors, no Lanczos)
  bool arpack = false;               // spangy --lanczos arpack (else the unrestarted method)
};

struct SpangyMemory {
  double eigenvectors = 0;  // #V x N doubles of the result, bytes
  double results = 0;       // run results block (all slices, with overlaps), bytes
  double factors = 0;       // all LDL^T factors held at once, bytes
  double lanczos = 0;       // Lanczos bases of the runs in progress at once, bytes
  double matrices = 0;      // L, B, mesh, curvature, program, bytes
  double total = 0;         // estimated peak of the run, bytes
  int slices = 0;           // Lanczos runs (0 when solve is false)
};

SpangyMemory spangy_memory(const SpangyMemoryInput& in);

// Entries (diagonal included) of the LDL^T factor of a symmetric matrix with
// the sparsity pattern of A (#n by #n, both triangles stored), with the
// ordering spectral/sparse_ldlt uses (CHOLMOD METIS, simplicial): a symbolic
// analysis only (0.2 s on a 41k-vertex cortex).
std::int64_t ldlt_factor_nonzeros(const SparseMatrixd& A);

// Physical memory of the machine (sysconf), bytes; 0 when unknown.
double physical_memory_bytes();

}  // namespace foldkit
