// GCC 12 reports false -Wmaybe-uninitialized inside Eigen's AVX-512 kernels;
// the pragma must precede every Eigen include to take effect.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include "spectral/lanczos.hpp"
#include "spectral/ritz_pairs.hpp"
#include "spectral/start_vector.hpp"

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <ctime>
#include <limits>
#include <new>
#include <numeric>
#include <vector>

namespace foldkit {

namespace {

using Eigen::Index;
using Stride = Eigen::OuterStride<>;
using BasisMap = Eigen::Map<Eigen::MatrixXd, Eigen::Aligned64, Stride>;
using ColMap = Eigen::Map<Eigen::VectorXd, Eigen::Aligned64>;

// Basis columns per block of the Gram-Schmidt pass: 8 columns of a
// 41k-vertex surface are 2.6 MB, which stay in the last-level cache between
// the coefficients and the subtraction.
constexpr Index kBlock = 8;

double thread_cpu() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// The Lanczos basis, #V x cols doubles, each column 64-byte aligned (Eigen's
// vectorised products then sum in one order in every process). Not zeroed:
// the columns a run never reaches stay unmapped pages.
struct Basis {
  Index n, ld;
  double* p = nullptr;
  Basis(Index rows, Index columns) : n(rows), ld((rows + 7) / 8 * 8) {
    p = static_cast<double*>(std::aligned_alloc(64, sizeof(double) * std::size_t(ld * columns)));
    if (!p) throw std::bad_alloc();
  }
  ~Basis() { std::free(p); }
  Basis(const Basis&) = delete;
  Basis& operator=(const Basis&) = delete;
  ColMap col(Index j) { return ColMap(p + j * ld, n); }
  BasisMap first(Index m) { return BasisMap(p, n, m, Stride(ld)); }
};

// One Lanczos run (the header's method) in the B-orthogonal complement of Z (#V x k, B-orthonormal;
// none when null): every new vector is projected out of Z too, so the run sees OP restricted to the
// complement.
bool lanczos_run(const ShiftInvertProblem& p, const double* start, int nev, int max_steps,
                 double tol, double* values, double* vectors, LanczosCounters& c,
                 std::atomic<long>* applies, const Eigen::MatrixXd* Z) {
  const SparseMatrixd& B = *p.B;
  const Index n = B.rows();
  const double eps = std::numeric_limits<double>::epsilon();
  const double eps23 = std::pow(eps, 2.0 / 3.0);
  const double tol_r = tol > 0 ? tol : eps;
  const int J = static_cast<int>(std::min<Index>(std::max(max_steps, nev + 1), n));
  c.limit = J;
  const double t0 = thread_cpu();
  double t_solve = 0;
  auto apply = [&](const Eigen::VectorXd& Bx, Eigen::VectorXd& y) {
    const double s0 = thread_cpu();
    p.solve(Bx.data(), y.data());
    t_solve += thread_cpu() - s0;
    ++c.applies;
    if (applies) applies->fetch_add(1, std::memory_order_relaxed);
  };

  Basis V(n, J + 1);
  Eigen::VectorXd w(n), Bw(n), Bq(n), h;
  std::vector<double> alpha, beta;  // T's diagonal; beta[j] couples q_j and q_j+1
  alpha.reserve(J);
  beta.reserve(J);

  // One classical Gram-Schmidt pass of w against q_0..q_j in the B inner
  // product, h = V^T B w, w -= V h; Bw kept equal to B w. Returns the
  // B-norm of w afterwards. Every coefficient is taken against the same
  // B w, so the pass can go kBlock columns at a time, each block's
  // subtraction following its coefficients while the block is still in
  // cache: the basis is read from memory once per step instead of twice.
  auto project_out = [&](int j) {
    const Index cols = j + 1;
    h.resize(cols);
    for (Index c0 = 0; c0 < cols; c0 += kBlock) {
      const Index nb = std::min<Index>(kBlock, cols - c0);
      const BasisMap Vb(V.p + c0 * V.ld, n, nb, Stride(V.ld));
      auto hb = h.segment(c0, nb);
      hb.noalias() = Vb.transpose() * Bw;
      w.noalias() -= Vb * hb;
    }
    if (Z) {
      const Eigen::VectorXd hz = Z->transpose() * Bw;
      w.noalias() -= *Z * hz;
    }
    Bw.noalias() = B * w;
    return std::sqrt(std::max(0.0, w.dot(Bw)));
  };

  // q_0: OP applied to the start vector (the range of OP, as ARPACK does).
  {
    Eigen::VectorXd s = Eigen::Map<const Eigen::VectorXd>(start, n);
    Eigen::VectorXd Bs = B * s;
    apply(Bs, w);
    Bw.noalias() = B * w;
    for (int pass = 0; Z && pass < 2; ++pass) {
      const Eigen::VectorXd hz = Z->transpose() * Bw;
      w.noalias() -= *Z * hz;
      Bw.noalias() = B * w;
    }
    const double b0 = std::sqrt(w.dot(Bw));
    if (!(b0 > 0) || !std::isfinite(b0)) return false;
    V.col(0) = w / b0;
    Bq = Bw / b0;
  }
  int last_check = 0, m = 0;
  bool done = false;
  bool exhausted = false;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es;
  std::vector<int> wanted;
  auto converged = [&](double bound, double theta) {
    return bound <= tol_r * std::max(eps23, std::abs(theta));
  };
  for (int j = 0; j < J && !done; ++j) {
    auto qj = V.col(j);
    apply(Bq, w);  // w = OP q_j
    if (j > 0) w.noalias() -= beta[j - 1] * V.col(j - 1);
    const double a = w.dot(Bq);
    w.noalias() -= a * qj;
    Bw.noalias() = B * w;
    const double b_raw = std::sqrt(std::max(0.0, w.dot(Bw)));
    // |OP q_j| in the B norm (the three terms), the scale of this step's
    // rounding: a breakdown is a beta at that level, whatever |theta_max| is.
    const double local =
        std::sqrt(a * a + b_raw * b_raw + (j > 0 ? beta[j - 1] * beta[j - 1] : 0.0));
    // The three-term recurrence leaves w orthogonal to the basis only in
    // exact arithmetic: the solves' rounding (about eps times the condition
    // number of L - sigma B) grows by up to |theta_max| / beta per step.
    // One pass removes it; a second pass when the first took a large part
    // of w (Daniel-Gragg-Kaufman-Stewart), as after a cancellation.
    double b = project_out(j);
    alpha.push_back(a + h[j]);
    if (b < 0.717 * b_raw) {
      b = project_out(j);
      alpha.back() += h[j];
      ++c.second_passes;
    }
    if (!(b > 1e3 * eps * local)) {
      // An invariant subspace (a breakdown): a fresh vector B-orthogonal
      // to the basis; T splits into blocks there (beta = 0).
      start_vector(w.data(), n, static_cast<std::uint64_t>(j) + 2);
      Eigen::VectorXd Bs = B * w;
      apply(Bs, w);
      Bw.noalias() = B * w;
      const double fresh = std::sqrt(std::max(0.0, w.dot(Bw)));
      project_out(j);
      b = project_out(j);
      // Nothing left outside the basis: T's eigenvalues are OP's, exactly.
      exhausted = !(b > 1e3 * eps * fresh);
      if (!exhausted) {
        V.col(j + 1) = w / b;
        Bq = Bw / b;
      }
      beta.push_back(0.0);
    } else {
      V.col(j + 1) = w / b;
      Bq = Bw / b;
      beta.push_back(b);
    }
    m = j + 1;
    c.steps = m;

    // Convergence: every few steps once the basis could hold the wanted set,
    // never right after a block ended (its zero beta would make every Ritz
    // estimate zero).
    const int every = std::max(8, m / 16);
    const bool due = m - last_check >= every || m == J || exhausted;
    if (!exhausted && (m < std::min(nev + 2, J) || !due || beta[m - 1] == 0.0)) continue;
    if (m < nev) break;
    last_check = m;
    ++c.checks;
    Eigen::VectorXd d = Eigen::Map<const Eigen::VectorXd>(alpha.data(), m);
    Eigen::VectorXd e = Eigen::Map<const Eigen::VectorXd>(beta.data(), m - 1);
    es.computeFromTridiagonal(d, e, Eigen::ComputeEigenvectors);
    if (es.info() != Eigen::Success) break;
    const Eigen::VectorXd& theta = es.eigenvalues();
    wanted.resize(static_cast<std::size_t>(m));
    std::iota(wanted.begin(), wanted.end(), 0);
    std::stable_sort(wanted.begin(), wanted.end(),
                     [&](int x, int y) { return std::abs(theta[x]) > std::abs(theta[y]); });
    wanted.resize(static_cast<std::size_t>(nev));
    int conv = 0;
    // Ritz estimates from the last row only: a block that ended in a
    // breakdown is an invariant subspace (residual at rounding level), so
    // its Ritz pairs are exact.
    for (int i : wanted)
      conv += converged(beta[m - 1] * std::abs(es.eigenvectors()(m - 1, i)), theta[i]);
    c.converged = conv;
    if (conv < nev) {
      if (exhausted) break;
      continue;
    }
    done = true;
  }
  c.solve_cpu = t_solve;
  c.lanczos_cpu = thread_cpu() - t0 - t_solve;
  if (!done) return false;

  // Ritz pairs (spectral/ritz_pairs): the residual direction is q_m+1
  // scaled by beta_m; nothing after a last block that ended (beta = 0, and
  // column m was never written).
  const double tr = thread_cpu();
  ritz_pairs(es.eigenvalues(), es.eigenvectors(), V.first(m),
             beta[m - 1] != 0.0 ? V.col(m).data() : nullptr, beta[m - 1], *p.L, *p.B, nev, values,
             vectors);
  c.ritz_cpu = thread_cpu() - tr;
  return true;
}

}  // namespace

bool lanczos_shift_invert(const ShiftInvertProblem& p, const double* start, int nev, int max_steps,
                          double tol, double* values, double* vectors, LanczosCounters& c,
                          std::atomic<long>* applies, const Eigen::MatrixXd* deflate) {
  if (deflate && (deflate->rows() != p.B->rows() || deflate->cols() + nev >= p.B->rows()))
    return false;
  return lanczos_run(p, start, nev, max_steps, tol, values, vectors, c, applies, deflate);
}

}  // namespace foldkit
