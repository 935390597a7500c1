#include "spectral/sparse_ldlt.hpp"

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.hpp"

#ifndef FOLDKIT_CHOLMOD
#define FOLDKIT_CHOLMOD 0
#endif
#if FOLDKIT_CHOLMOD
#include <suitesparse/cholmod.h>
#endif

namespace foldkit {

using EigenLDLT = Eigen::SimplicialLDLT<SparseMatrixd, Eigen::Lower, Eigen::AMDOrdering<int>>;

struct SparseLDLT::Impl {
  int n = 0, negative = 0;
  std::string failure;
  std::unique_ptr<EigenLDLT> eig;
#if FOLDKIT_CHOLMOD
  cholmod_common common;
  SparseMatrixd lower;
  cholmod_factor* factor = nullptr;
  mutable cholmod_dense *X = nullptr, *Y = nullptr, *E = nullptr;
  Impl() {
    cholmod_start(&common);
    common.supernodal = CHOLMOD_SIMPLICIAL;
    common.final_ll = 0;  // keep LDL^T: the matrix may be indefinite
    common.nmethods = 1;
    common.method[0].ordering = CHOLMOD_AMD;
    common.postorder = 1;
    common.print = 0;
    common.error_handler = nullptr;
  }
  ~Impl() {
    if (factor) cholmod_free_factor(&factor, &common);
    if (X) cholmod_free_dense(&X, &common);
    if (Y) cholmod_free_dense(&Y, &common);
    if (E) cholmod_free_dense(&E, &common);
    cholmod_finish(&common);
  }
#endif
};

SparseLDLT::SparseLDLT() : impl_(std::make_unique<Impl>()) {}
SparseLDLT::~SparseLDLT() = default;
SparseLDLT::SparseLDLT(SparseLDLT&&) noexcept = default;
SparseLDLT& SparseLDLT::operator=(SparseLDLT&&) noexcept = default;

const char* SparseLDLT::backend() {
  return FOLDKIT_CHOLMOD ? "cholmod" : "eigen";
}

bool SparseLDLT::factor(const SparseMatrixd& A) {
  Impl& m = *impl_;
  m.n = static_cast<int>(A.rows());
  m.negative = 0;
  m.failure.clear();
  double dmax = 0, dmin = INFINITY;
  auto pivot = [&](double d) {
    if (d < 0) ++m.negative;
    dmax = std::max(dmax, std::abs(d));
    dmin = std::min(dmin, std::abs(d));
  };
#if FOLDKIT_CHOLMOD
  m.lower = A.triangularView<Eigen::Lower>();
  m.lower.makeCompressed();
  cholmod_sparse S;
  S.nrow = S.ncol = static_cast<std::size_t>(m.n);
  S.nzmax = static_cast<std::size_t>(m.lower.nonZeros());
  S.p = m.lower.outerIndexPtr();
  S.i = m.lower.innerIndexPtr();
  S.nz = nullptr;
  S.x = m.lower.valuePtr();
  S.z = nullptr;
  S.stype = -1;  // lower triangle stored
  S.itype = CHOLMOD_INT;
  S.xtype = CHOLMOD_REAL;
  S.dtype = CHOLMOD_DOUBLE;
  S.sorted = 1;
  S.packed = 1;
  if (m.factor) cholmod_free_factor(&m.factor, &m.common);
  m.factor = cholmod_analyze(&S, &m.common);
  if (!m.factor)
    throw Error("CHOLMOD analysis failed (status " + std::to_string(m.common.status) + ")");
  if (!cholmod_factorize(&S, m.factor, &m.common) || m.common.status != CHOLMOD_OK ||
      m.factor->minor < m.factor->n) {
    m.failure = "CHOLMOD status " + std::to_string(m.common.status) + ", breakdown at column " +
                std::to_string(m.factor->minor) + " of " + std::to_string(m.n);
    return false;
  }
  // Simplicial LDL^T: D sits at the head of each column of L.
  const int* p = static_cast<const int*>(m.factor->p);
  const double* x = static_cast<const double*>(m.factor->x);
  for (int j = 0; j < m.n; ++j) pivot(x[p[j]]);
#else
  m.eig = std::make_unique<EigenLDLT>();
  m.eig->compute(A);
  if (m.eig->info() != Eigen::Success) {
    m.failure = "Eigen SimplicialLDLT failed";
    return false;
  }
  const Eigen::VectorXd& D = m.eig->vectorD();
  for (Eigen::Index i = 0; i < D.size(); ++i) pivot(D[i]);
#endif
  // Unpivoted LDL^T of an indefinite matrix: a nearly singular leading block
  // makes later pivots grow; the computed inertia and solves are then
  // untrustworthy. Healthy shifts of cotangent Laplacians show pivot growth
  // (largest |pivot| over largest |A_jj|) of 1e2..5e3; a shift nudged off a
  // breakdown showed 2.5e5 and 1.9e6.
  const double amax = A.diagonal().cwiseAbs().maxCoeff();
  const double growth = amax > 0 ? dmax / amax : INFINITY;
  if (std::isfinite(dmax) && dmin > 1e-13 * dmax && growth < 1e5) return true;
  char b[200];
  std::snprintf(b, sizeof b,
                "smallest |pivot| %.3g, largest %.3g, growth %.3g over the largest diagonal "
                "entry (limits: ratio 1e-13, growth 1e5)",
                dmin, dmax, growth);
  m.failure = b;
  return false;
}

const std::string& SparseLDLT::failure() const {
  return impl_->failure;
}

int SparseLDLT::negative_pivots() const {
  return impl_->negative;
}

void SparseLDLT::solve(const double* b, double* x) const {
  const Impl& m = *impl_;
#if FOLDKIT_CHOLMOD
  cholmod_dense Bd;
  Bd.nrow = static_cast<std::size_t>(m.n);
  Bd.ncol = 1;
  Bd.nzmax = Bd.nrow;
  Bd.d = Bd.nrow;
  Bd.x = const_cast<double*>(b);
  Bd.z = nullptr;
  Bd.xtype = CHOLMOD_REAL;
  Bd.dtype = CHOLMOD_DOUBLE;
  auto& common = const_cast<cholmod_common&>(m.common);
  if (!cholmod_solve2(CHOLMOD_A, m.factor, &Bd, nullptr, &m.X, nullptr, &m.Y, &m.E, &common))
    throw Error("CHOLMOD solve failed (status " + std::to_string(common.status) + ")");
  const double* r = static_cast<const double*>(m.X->x);
  std::copy(r, r + m.n, x);
#else
  Eigen::Map<const Eigen::VectorXd> bv(b, m.n);
  Eigen::Map<Eigen::VectorXd> xv(x, m.n);
  xv = m.eig->solve(bv);
#endif
}

}  // namespace foldkit
