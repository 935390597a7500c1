#include "spectral/spangy_memory.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/error.hpp"
#include "spectral/eigen_solve.hpp"
#include "spectral/sparse_ldlt.hpp"

namespace foldkit {

namespace {

// Doubles of one Lanczos run's work space with a basis of ncv vectors: the
// basis, residual, three work vectors, a solve buffer (n (ncv + 6)), the
// tridiagonal work and its eigenvectors (2 ncv^2).
double lanczos_bytes(double n, double ncv) {
  return 8.0 * (n * (ncv + 6) + 2 * ncv * ncv);
}

}  // namespace

SpangyMemory spangy_memory(const SpangyMemoryInput& in) {
  const double n = static_cast<double>(in.vertices);
  const double N = in.eigenpairs;
  const double nnz = static_cast<double>(in.matrix_nonzeros);
  SpangyMemory m;
  // L and B (value, row index; column pointers), the mesh, curvature and the
  // file reader's buffers (about 400 bytes a vertex measured on icospheres
  // and lh.gii), and the program itself with its libraries (8 MiB).
  m.matrices = 2 * (12 * nnz + 4 * (n + 1)) + 400 * n + 8.0 * (1 << 20);
  m.eigenvectors = 8 * N * n;
  if (!in.solve) {
    m.total = m.matrices + m.eigenvectors;
    return m;
  }
  // Slicing as eigen_solve plans it (eigen_solve.hpp planned_slices; nev
  // per run as eigen_solve.cpp sets it).
  const int slices =
      planned_slices(static_cast<int>(in.vertices), in.eigenpairs, in.slice_eigenpairs);
  double nev, ncv;
  if (slices > 1) {
    m.slices = slices;
    // Each run asks for its share plus overlaps (6 on each side), padded by
    // Weyl's-law misfit: 1.2 to 1.46 times the share measured on icospheres
    // and lh.gii.
    nev = std::ceil(1.25 * N / m.slices) + 10;
    nev = std::min(nev, n - 2);
    ncv = std::min(n, in.arpack ? 2 * nev + 1 : 3 * nev + 20);
  } else {
    m.slices = 1;
    nev = N;
    ncv = std::min(n, in.arpack ? std::max(2 * N + 1, N + 20) : 3 * N + 20);
  }
  m.results = 8.0 * m.slices * nev * (n + 1);
  // CHOLMOD simplicial factor: values and row indices (12 bytes an entry),
  // the copy of the lower triangle it is made from (6 bytes an entry of the
  // full matrix), per-column arrays and workspace (about 62 bytes a column);
  // 14.0 to 14.5 bytes an entry in all, measured on icospheres.
  const double factor = 12.0 * static_cast<double>(in.factor_nonzeros) + 6 * nnz + 62 * n;
  m.factors = m.slices * factor;
  // Forked workers each hold a basis; in one process runs go one at a time.
  const int at_once = in.workers > 1 && m.slices > 1 ? std::min(in.workers, m.slices) : 1;
  m.lanczos = at_once * lanczos_bytes(n, ncv);
  // Peak: while the runs work (results block filling, bases alive), or
  // while the results are copied out of the block (twice the block; the
  // eigenvector matrix fills after the block is gone, from the copies).
  m.total = m.matrices + m.factors + std::max(m.results + m.lanczos, 2 * m.results);
  return m;
}

std::int64_t ldlt_factor_nonzeros(const SparseMatrixd& A) {
  return SparseLDLTAnalysis(A).factor_nonzeros();
}

double physical_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), size = ::sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || size <= 0) return 0;
  return static_cast<double>(pages) * static_cast<double>(size);
}

}  // namespace foldkit
