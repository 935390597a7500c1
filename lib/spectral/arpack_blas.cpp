// Vectorised replacements for the two Level-2 BLAS routines that dominate
// ARPACK's time (dgemv_ in the Lanczos re-orthogonalisation, dger_ in the
// implicit restarts and Ritz vector assembly). Debian's reference BLAS runs
// them as scalar loops, several times slower than Eigen's kernels.
//
// Defined in the executable, these symbols take precedence over libblas for
// libarpack and liblapack (ordinary ELF symbol interposition). Results stay
// deterministic: the kernels are single-threaded, and eigen_solve.cpp gives
// every ARPACK work array the same 64-byte alignment in every process, so the
// vectorised summation order never changes between runs.
// GCC 12 reports false -Wmaybe-uninitialized inside Eigen's AVX-512 kernels;
// the pragma must precede every Eigen include to take effect.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include <Eigen/Core>
#include <cstddef>

#include "spectral/arpack_blas.hpp"

namespace {

using Stride = Eigen::OuterStride<>;
using ConstMat = Eigen::Map<const Eigen::MatrixXd, Eigen::Unaligned, Stride>;
using Mat = Eigen::Map<Eigen::MatrixXd, Eigen::Unaligned, Stride>;
using VecStride = Eigen::InnerStride<>;
using ConstVec = Eigen::Map<const Eigen::VectorXd, Eigen::Unaligned, VecStride>;
using Vec = Eigen::Map<Eigen::VectorXd, Eigen::Unaligned, VecStride>;

// BLAS vectors with a negative increment run backwards from the far end.
const double* first_element(const double* p, int len, int inc) {
  return inc >= 0 ? p : p + static_cast<std::ptrdiff_t>(len - 1) * (-inc);
}
double* first_element(double* p, int len, int inc) {
  return inc >= 0 ? p : p + static_cast<std::ptrdiff_t>(len - 1) * (-inc);
}

}  // namespace

extern "C" {

void dgemv_(const char* trans, const int* m, const int* n, const double* alpha, const double* a,
            const int* lda, const double* x, const int* incx, const double* beta, double* y,
            const int* incy, std::size_t /*trans_len*/) {
  const bool t = !(*trans == 'N' || *trans == 'n');
  const int M = *m, N = *n;
  if (M == 0 || N == 0 || (*alpha == 0.0 && *beta == 1.0)) return;
  const int lx = t ? M : N, ly = t ? N : M;
  ConstVec X(first_element(x, lx, *incx), lx, VecStride(*incx));
  Vec Y(first_element(y, ly, *incy), ly, VecStride(*incy));
  if (*beta == 0.0)
    Y.setZero();
  else if (*beta != 1.0)
    Y *= *beta;
  if (*alpha == 0.0) return;
  ConstMat A(a, M, N, Stride(*lda));
  if (*incx == 1 && *incy == 1) {
    Eigen::Map<const Eigen::VectorXd> Xc(x, lx);
    Eigen::Map<Eigen::VectorXd> Yc(y, ly);
    if (t)
      Yc.noalias() += *alpha * (A.transpose() * Xc);
    else
      Yc.noalias() += *alpha * (A * Xc);
  } else {
    Eigen::VectorXd xc = X;
    Eigen::VectorXd r = t ? Eigen::VectorXd(A.transpose() * xc) : Eigen::VectorXd(A * xc);
    Y += *alpha * r;
  }
}

void dger_(const int* m, const int* n, const double* alpha, const double* x, const int* incx,
           const double* y, const int* incy, double* a, const int* lda) {
  const int M = *m, N = *n;
  if (M == 0 || N == 0 || *alpha == 0.0) return;
  ConstVec X(first_element(x, M, *incx), M, VecStride(*incx));
  ConstVec Y(first_element(y, N, *incy), N, VecStride(*incy));
  Mat A(a, M, N, Stride(*lda));
  const Eigen::VectorXd xc = X;
  for (int j = 0; j < N; ++j) {
    const double s = *alpha * Y[j];
    if (s != 0.0) A.col(j) += s * xc;
  }
}

}  // extern "C"

namespace foldkit {
int arpack_blas_kernels() {
  return 1;
}
}  // namespace foldkit
