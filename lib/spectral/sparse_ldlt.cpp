#include "spectral/sparse_ldlt.hpp"
#include "spectral/supernodal_solve.hpp"

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/error.hpp"

#ifndef FOLDKIT_CHOLMOD
#define FOLDKIT_CHOLMOD 0
#endif
#if FOLDKIT_CHOLMOD
#include <suitesparse/cholmod.h>
#endif

namespace foldkit {

using EigenLDLT = Eigen::SimplicialLDLT<SparseMatrixd, Eigen::Lower, Eigen::AMDOrdering<int>>;

namespace {

// Lower triangle of A, diagonal included, column by column (A is
// column-major, rows ascending in each column).
void lower_pattern(const SparseMatrixd& A, std::vector<int>& p, std::vector<int>& rows) {
  const int n = static_cast<int>(A.rows());
  p.assign(static_cast<std::size_t>(n) + 1, 0);
  rows.clear();
  rows.reserve(static_cast<std::size_t>(A.nonZeros() / 2 + n));
  for (int j = 0; j < n; ++j) {
    for (SparseMatrixd::InnerIterator it(A, j); it; ++it)
      if (it.row() >= j) rows.push_back(static_cast<int>(it.row()));
    p[static_cast<std::size_t>(j) + 1] = static_cast<int>(rows.size());
  }
}

#if FOLDKIT_CHOLMOD
// Simplicial LDL^T (the shifted matrices are indefinite: CHOLMOD's
// supernodal factorisation is LL^T only), postordered, one ordering tried.
void start_common(cholmod_common& c, int ordering) {
  cholmod_start(&c);
  c.supernodal = CHOLMOD_SIMPLICIAL;
  c.final_ll = 0;  // keep LDL^T: the matrix may be indefinite
  c.nmethods = 1;
  c.method[0].ordering = ordering;
  c.postorder = 1;
  c.print = 0;
  c.error_handler = nullptr;
}

cholmod_sparse lower_view(int n, std::vector<int>& p, std::vector<int>& rows, double* values) {
  cholmod_sparse S{};
  S.nrow = S.ncol = static_cast<std::size_t>(n);
  S.nzmax = rows.size();
  S.p = p.data();
  S.i = rows.data();
  S.x = values;
  S.stype = -1;  // lower triangle stored
  S.itype = CHOLMOD_INT;
  S.xtype = values ? CHOLMOD_REAL : CHOLMOD_PATTERN;
  S.dtype = CHOLMOD_DOUBLE;
  S.sorted = 1;
  S.packed = 1;
  return S;
}
#endif

}  // namespace

struct SparseLDLTAnalysis::Impl {
  int n = 0;
  std::vector<int> p, rows;  // the analysed lower-triangle pattern
  const char* ordering = "eigen-amd";
  std::int64_t lnz = 0;
#if FOLDKIT_CHOLMOD
  mutable cholmod_common common;
  cholmod_factor* symbolic = nullptr;
  ~Impl() {
    if (symbolic) cholmod_free_factor(&symbolic, &common);
    cholmod_finish(&common);
  }
#endif
};

SparseLDLTAnalysis::SparseLDLTAnalysis(const SparseMatrixd& A) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.n = static_cast<int>(A.rows());
  if (A.cols() != m.n) throw Error("LDL^T analysis: matrix is not square");
  lower_pattern(A, m.p, m.rows);
#if FOLDKIT_CHOLMOD
  cholmod_sparse S = lower_view(m.n, m.p, m.rows, nullptr);
  start_common(m.common, CHOLMOD_METIS);
  m.ordering = "metis";
  m.symbolic = cholmod_analyze(&S, &m.common);
  if (!m.symbolic && m.common.status == CHOLMOD_NOT_INSTALLED) {
    // CHOLMOD built without its METIS interface.
    cholmod_finish(&m.common);
    start_common(m.common, CHOLMOD_AMD);
    m.ordering = "amd";
    m.symbolic = cholmod_analyze(&S, &m.common);
  }
  if (!m.symbolic)
    throw Error("CHOLMOD analysis failed (status " + std::to_string(m.common.status) + ")");
  m.lnz = static_cast<std::int64_t>(m.common.lnz);
#else
  // Entries of L from a factorisation of a diagonally dominant matrix of the
  // same pattern (Eigen does not expose its symbolic column counts).
  SparseMatrixd D = A;
  for (int j = 0; j < m.n; ++j) {
    double off = 0;
    for (SparseMatrixd::InnerIterator it(D, j); it; ++it)
      if (it.row() != j) off += std::abs(it.valueRef() = -1.0);
    D.coeffRef(j, j) = off + 1;
  }
  EigenLDLT e(D);
  if (e.info() != Eigen::Success) throw Error("Eigen SimplicialLDLT analysis failed");
  m.lnz = static_cast<std::int64_t>(e.matrixL().nestedExpression().nonZeros()) + m.n;
#endif
  if (!(m.lnz >= m.n))
    throw Error("LDL^T analysis gave " + std::to_string(m.lnz) + " factor entries for " +
                std::to_string(m.n) + " columns");
}

SparseLDLTAnalysis::~SparseLDLTAnalysis() = default;

std::int64_t SparseLDLTAnalysis::factor_nonzeros() const {
  return impl_->lnz;
}

const char* SparseLDLTAnalysis::ordering() const {
  return impl_->ordering;
}

struct SparseLDLT::Impl {
  int n = 0, negative = 0;
  std::string failure;
  std::unique_ptr<EigenLDLT> eig;
#if FOLDKIT_CHOLMOD
  cholmod_common common;
  cholmod_factor* factor = nullptr;
  // The factor by supernodes, for the solves (spectral/supernodal_solve.hpp:
  // 1.5x faster than CHOLMOD's simplicial solves on lh.gii); CHOLMOD's copy
  // is freed once the inertia is read.
  SupernodalSolve blocked;
  std::vector<int> perm;                 // row k of P A P^T is row perm[k] of A
  mutable std::vector<double> permuted;  // n, solve scratch
  Impl() {
    start_common(common, CHOLMOD_AMD);
  }
  ~Impl() {
    if (factor) cholmod_free_factor(&factor, &common);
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
  const SparseLDLTAnalysis analysis(A);
  return factor(A, analysis);
}

bool SparseLDLT::factor(const SparseMatrixd& A, const SparseLDLTAnalysis& analysis) {
  Impl& m = *impl_;
  const SparseLDLTAnalysis::Impl& an = analysis.impl();
  m.n = static_cast<int>(A.rows());
  m.negative = 0;
  m.failure.clear();
  // The factorisation follows the analysed elimination tree: an entry outside
  // that pattern would silently be dropped.
  std::vector<int> p, rows;
  lower_pattern(A, p, rows);
  if (A.cols() != m.n || m.n != an.n || p != an.p || rows != an.rows)
    throw Error("LDL^T factorisation: the matrix does not have the analysed sparsity pattern");
  double dmax = 0, dmin = INFINITY;
  auto pivot = [&](double d) {
    if (d < 0) ++m.negative;
    dmax = std::max(dmax, std::abs(d));
    dmin = std::min(dmin, std::abs(d));
  };
#if FOLDKIT_CHOLMOD
  SparseMatrixd lower = A.triangularView<Eigen::Lower>();  // CHOLMOD's input, this call only
  lower.makeCompressed();
  cholmod_sparse S = lower_view(m.n, p, rows, lower.valuePtr());
  if (m.factor) cholmod_free_factor(&m.factor, &m.common);
  m.factor = cholmod_copy_factor(an.symbolic, &m.common);
  if (!m.factor)
    throw Error("CHOLMOD: cannot copy the symbolic factor (status " +
                std::to_string(m.common.status) + ")");
  if (!cholmod_factorize(&S, m.factor, &m.common) || m.common.status != CHOLMOD_OK ||
      m.factor->minor < m.factor->n) {
    m.failure = "CHOLMOD status " + std::to_string(m.common.status) + ", breakdown at column " +
                std::to_string(m.factor->minor) + " of " + std::to_string(m.n);
    return false;
  }
  // Simplicial LDL^T: D sits at the head of each column of L.
  const int* fp = static_cast<const int*>(m.factor->p);
  const double* x = static_cast<const double*>(m.factor->x);
  for (int j = 0; j < m.n; ++j) pivot(x[fp[j]]);
  m.blocked = SupernodalSolve(m.n, fp, static_cast<const int*>(m.factor->i),
                              static_cast<const int*>(m.factor->nz), x);
  const int* perm = static_cast<const int*>(m.factor->Perm);
  m.perm.assign(perm, perm + m.n);
  m.permuted.resize(static_cast<std::size_t>(m.n));
  cholmod_free_factor(&m.factor, &m.common);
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
  // L D L^T = P A P^T: solve in the factor's order, (P b)_k = b_perm[k].
  double* y = m.permuted.data();
  for (int k = 0; k < m.n; ++k) y[k] = b[m.perm[static_cast<std::size_t>(k)]];
  m.blocked.solve(y, y);
  for (int k = 0; k < m.n; ++k) x[m.perm[static_cast<std::size_t>(k)]] = y[k];
#else
  Eigen::Map<const Eigen::VectorXd> bv(b, m.n);
  Eigen::Map<Eigen::VectorXd> xv(x, m.n);
  xv = m.eig->solve(bv);
#endif
}

}  // namespace foldkit
