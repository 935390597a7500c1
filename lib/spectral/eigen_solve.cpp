// GCC 12 reports false -Wmaybe-uninitialized inside Eigen's AVX-512 kernels;
// the pragma must precede every Eigen include to take effect.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include "spectral/eigen_solve.hpp"
#include "spectral/arpack_blas.hpp"
#include "spectral/lanczos.hpp"
#include "spectral/ritz_pairs.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <exception>
#include <memory>
#include <numeric>
#include <sstream>
#include <vector>

#include "core/error.hpp"
#include "spectral/process_pool.hpp"
#include "spectral/sparse_ldlt.hpp"
#include "spectral/start_vector.hpp"

extern "C" {
// ARPACK (arpack-ng, LP64): reverse-communication symmetric Lanczos.
void dsaupd_(int* ido, const char* bmat, const int* n, const char* which, const int* nev,
             const double* tol, double* resid, const int* ncv, double* v, const int* ldv,
             int* iparam, int* ipntr, double* workd, double* workl, const int* lworkl, int* info,
             std::size_t bmat_len, std::size_t which_len);
}

namespace foldkit {

namespace {

using Clock = std::chrono::steady_clock;

// Eigen's dense products stay single-threaded while solving: a fixed
// summation order whatever --threads is, and no OpenMP in forked children.
struct EigenThreads {
  int saved = Eigen::nbThreads();
  EigenThreads() { Eigen::setNbThreads(1); }
  ~EigenThreads() { Eigen::setNbThreads(saved); }
};

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string num(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

// LDL^T of L - sigma B and its inertia.
struct Factor {
  double sigma = 0;
  int below = 0;  // eigenvalues < sigma (negative pivots)
  bool singular = false;
  std::unique_ptr<SparseLDLT> ldlt;
};

Factor factor_at(const SparseMatrixd& L, const SparseMatrixd& B, const SparseLDLTAnalysis& an,
                 double sigma) {
  Factor f;
  f.sigma = sigma;
  SparseMatrixd M = L - sigma * B;
  f.ldlt = std::make_unique<SparseLDLT>();
  f.singular = !f.ldlt->factor(M, an);
  f.below = f.ldlt->negative_pivots();
  return f;
}

// Factors at sigma; nudges sigma upwards while L - sigma B is (nearly)
// singular. An unpivoted LDL^T of an indefinite matrix can also meet a tiny
// pivot away from any eigenvalue (a nearly singular leading block), so the
// nudges grow geometrically up to a tenth of the Weyl spacing `scale`: the
// slicing only needs a shift near its target, not at it.
Factor factor_near(const SparseMatrixd& L, const SparseMatrixd& B, const SparseLDLTAnalysis& an,
                   double sigma, double scale) {
  std::string why;
  double step = scale * 1e-7;
  const double sigma0 = sigma;
  for (int attempt = 0; attempt < 12; ++attempt) {
    Factor f = factor_at(L, B, an, sigma);
    if (!f.singular) return f;
    why = f.ldlt->failure();
    sigma += step;
    step *= 4;
  }
  throw Error("LDL^T factorisation of L - sigma B failed at 12 shifts from sigma = " + num(sigma0) +
              " to " + num(sigma) + " (1/mm^2): " + why +
              " (singular or not positive semi-definite L, or B not positive definite)");
}

struct RunStatus {
  int info = 0;        // ARPACK info of the failing call (0 = fine)
  int stage = 0;       // 0 ok, 1 dsaupd, 3 too few converged, 4 exception, 5 own Lanczos
  int iterations = 0;  // iparam(3) on return; Lanczos steps with the own method
  int nconv = 0;       // iparam(5)
  int done = 0;
  int second_passes = 0;  // own method: second Gram-Schmidt passes
  // CPU seconds of this run: solves, Lanczos itself (ARPACK or ours), Ritz vectors
  double solve_cpu = 0, arpack_cpu = 0, ritz_cpu = 0;
  std::atomic<long> applies{0};
};

double thread_cpu() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// 64-byte aligned work arrays: the vectorised BLAS kernels (arpack_blas.cpp)
// then sum in the same order in every process.
struct AlignedBuffer {
  double* p = nullptr;
  explicit AlignedBuffer(std::size_t count) {
    p = static_cast<double*>(std::aligned_alloc(64, ((count * sizeof(double) + 63) / 64) * 64));
    if (!p) throw std::bad_alloc();
    std::memset(p, 0, count * sizeof(double));
  }
  ~AlignedBuffer() { std::free(p); }
  AlignedBuffer(const AlignedBuffer&) = delete;
  AlignedBuffer& operator=(const AlignedBuffer&) = delete;
};

// One shift-invert Lanczos run: the nev eigenpairs nearest f.sigma.
// values: nev; vectors: n by nev column-major. Sorted ascending.
//
// Ritz vectors are formed here rather than by dseupd: dseupd applies nev
// Householder reflectors to the whole n by ncv Lanczos basis one at a time
// (memory bound, the largest cost on big meshes); one blocked product
// V * S gives the same vectors, followed by dseupd's purification step for
// shift-invert (z += r s_ncv / theta, one step of inverse iteration), and
// Rayleigh quotients as eigenvalues (spectral/ritz_pairs).
void arpack_run(const Factor& f, const SparseMatrixd& L, const SparseMatrixd& B, int nev, int ncv,
                int maxit, double tol, double* values, double* vectors, RunStatus& st) {
  const int n = static_cast<int>(B.rows());
  int ido = 0, info = 1;
  const int lworkl = ncv * (ncv + 8);
  AlignedBuffer resid(n), v(static_cast<std::size_t>(n) * ncv), workd(3 * std::size_t(n)),
      workl(static_cast<std::size_t>(lworkl));
  start_vector(resid.p, n, 0);  // ARPACK info = 1: the same for every run
  int iparam[11] = {0}, ipntr[11] = {0};
  iparam[0] = 1;  // exact shifts
  iparam[2] = maxit;
  iparam[6] = 3;  // shift-invert
  Eigen::VectorXd tmp(n);
  double t_start = thread_cpu(), t_solve = 0;
  for (;;) {
    dsaupd_(&ido, "G", &n, "LM", &nev, &tol, resid.p, &ncv, v.p, &n, iparam, ipntr, workd.p,
            workl.p, &lworkl, &info, 1, 2);
    if (ido == -1 || ido == 1 || ido == 2) {
      Eigen::Map<const Eigen::VectorXd> x(&workd.p[ipntr[0] - 1], n);
      Eigen::Map<Eigen::VectorXd> y(&workd.p[ipntr[1] - 1], n);
      if (ido == 2) {
        y.noalias() = B * x;
        continue;
      }
      double t0 = thread_cpu();
      if (ido == -1)
        tmp.noalias() = B * x;
      else
        tmp = Eigen::Map<const Eigen::VectorXd>(&workd.p[ipntr[2] - 1], n);
      f.ldlt->solve(tmp.data(), y.data());
      t_solve += thread_cpu() - t0;
      st.applies.fetch_add(1, std::memory_order_relaxed);
    } else {
      break;
    }
  }
  st.iterations = iparam[2];
  st.nconv = iparam[4];
  st.solve_cpu = t_solve;
  st.arpack_cpu = thread_cpu() - t_start - t_solve;
  if (info != 0) {
    st.info = info;
    st.stage = 1;
    return;
  }
  if (st.nconv < nev) {
    st.stage = 3;
    return;
  }
  const double t_ritz = thread_cpu();
  // Tridiagonal T (ncv by ncv) of OP V = V T + r e_ncv^T: H(ncv, 2) at ipntr(5),
  // subdiagonal in H(2:ncv, 1), diagonal in H(1:ncv, 2).
  const double* H = &workl.p[ipntr[4] - 1];
  Eigen::VectorXd diag(ncv), sub(ncv - 1);
  for (int i = 0; i < ncv; ++i) diag[i] = H[ncv + i];
  for (int i = 1; i < ncv; ++i) sub[i - 1] = H[i];
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es;
  es.computeFromTridiagonal(diag, sub, Eigen::ComputeEigenvectors);
  if (es.info() != Eigen::Success) {
    st.stage = 3;
    st.nconv = 0;
    return;
  }
  ritz_pairs(es.eigenvalues(), es.eigenvectors(), Eigen::Map<const Eigen::MatrixXd>(v.p, n, ncv),
             resid.p, 1.0, L, B, nev, values, vectors);
  st.ritz_cpu = thread_cpu() - t_ritz;
}

// Lanczos vectors an unrestarted run of nev eigenpairs may make: about 2.1
// per eigenpair suffice on lh.gii, so the default leaves a wide margin
// (the basis's unused columns cost no memory).
int step_limit(int nev, int max_steps) {
  return max_steps > 0 ? max_steps : 6 * nev + 100;
}

// The same run by our unrestarted Lanczos (spectral/lanczos.hpp), from the
// same starting vector.
void unrestarted_run(const Factor& f, const SparseMatrixd& L, const SparseMatrixd& B, int nev,
                     int max_steps, double tol, double* values, double* vectors, RunStatus& st) {
  const int n = static_cast<int>(B.rows());
  AlignedBuffer start(n);
  start_vector(start.p, n, 0);
  ShiftInvertProblem p;
  p.L = &L;
  p.B = &B;
  p.sigma = f.sigma;
  p.solve = [&f](const double* x, double* y) { f.ldlt->solve(x, y); };
  LanczosCounters c;
  const bool ok = lanczos_shift_invert(p, start.p, nev, std::min(n, step_limit(nev, max_steps)),
                                       tol, values, vectors, c, &st.applies);
  st.iterations = c.steps;
  st.nconv = c.converged;
  st.second_passes = c.second_passes;
  st.solve_cpu = c.solve_cpu;
  st.arpack_cpu = c.lanczos_cpu;
  st.ritz_cpu = c.ritz_cpu;
  if (!ok) st.stage = 5;
}

// Plain copy of a RunStatus, kept after the shared mapping is gone.
struct RunOutcome {
  int info = 0, stage = 0, iterations = 0, nconv = 0, done = 0, second_passes = 0;
  double solve_cpu = 0, arpack_cpu = 0, ritz_cpu = 0;
};

struct RunSpec {
  const Factor* factor;
  int nev, ncv;
  // results
  std::vector<double> values;
  Eigen::MatrixXd vectors;
  RunOutcome outcome;
};

[[noreturn]] void throw_run_failure(const RunSpec& r, int maxit, int max_steps, int n,
                                    LanczosMethod method) {
  const RunOutcome& s = r.outcome;
  std::ostringstream m;
  if (s.stage == 4 || (s.stage == 0 && !s.done)) {
    m << "eigen-solve: the Lanczos run at shift sigma = " << num(r.factor->sigma) << " ("
      << (method == LanczosMethod::arpack ? "ARPACK" : "unrestarted") << ", " << r.nev
      << " eigenpairs) failed in its worker process";
    throw Error(m.str());
  }
  if (s.stage == 5) {
    // The limit lanczos_shift_invert applies: at least nev + 1, at most #V.
    const int limit = std::min(n, std::max(step_limit(r.nev, max_steps), r.nev + 1));
    m << "eigen-solve did not converge: the unrestarted Lanczos converged only " << s.nconv
      << " of " << r.nev << " eigenpairs in " << s.iterations << " steps (limit " << limit
      << "), shift sigma = " << num(r.factor->sigma);
    if (limit < n) m << "; raise --max-steps";
    throw Error(m.str());
  }
  m << "eigen-solve did not converge: ARPACK ";
  if (s.stage == 1)
    m << "dsaupd info = " << s.info;
  else
    m << "converged only " << s.nconv << " of " << r.nev << " Ritz values";
  m << " after " << s.iterations << " iterations (limit " << maxit << "), " << s.nconv << " of "
    << r.nev << " eigenpairs converged, shift sigma = " << num(r.factor->sigma)
    << ", ncv = " << r.ncv;
  if (s.stage == 1 && s.info == 1) m << "; raise the iteration limit";
  throw Error(m.str());
}

// Runs every Lanczos run, `workers` at a time in forked processes
// (spectral/process_pool.hpp; ARPACK is not reentrant). Results do not
// depend on `workers`.
void execute_runs(std::vector<RunSpec>& runs, const SparseMatrixd& L, const SparseMatrixd& B,
                  int maxit, double tol, int workers, const EigenSolveOptions& opt,
                  long& applies_done, double applies_total) {
  const int n = static_cast<int>(B.rows());
  const int nr = static_cast<int>(runs.size());
  // Shared block: statuses, then values and vectors per run, each 64-byte
  // aligned (the BLAS kernels then sum in the same order in every process).
  auto round64 = [](std::size_t b) { return (b + 63) / 64 * 64; };
  std::size_t bytes = round64(sizeof(RunStatus) * nr + 64);
  std::vector<std::size_t> offset(nr);
  for (int k = 0; k < nr; ++k) {
    offset[k] = bytes;
    bytes += round64(sizeof(double) * static_cast<std::size_t>(runs[k].nev) * (std::size_t(n) + 1));
  }
  const bool forked = pool_forks(workers, nr);
  SharedMemory mem(bytes, forked, "eigen-solve");
  char* base = mem.data();
  auto* status = reinterpret_cast<RunStatus*>(base);
  for (int k = 0; k < nr; ++k) new (&status[k]) RunStatus();
  auto values_of = [&](int k) { return reinterpret_cast<double*>(base + offset[k]); };
  auto vectors_of = [&](int k) { return values_of(k) + runs[k].nev; };
  auto applies_now = [&]() {
    long a = 0;
    for (int k = 0; k < nr; ++k) a += status[k].applies.load(std::memory_order_relaxed);
    return a;
  };
  auto progress = [&](int done) {
    if (!opt.progress) return;
    const long a = applies_done + applies_now();
    opt.progress(std::min(double(a), 0.99 * applies_total), applies_total,
                 forked ? "Lanczos runs done " + std::to_string(done) + "/" + std::to_string(nr)
                        : "Lanczos run " + std::to_string(done) + "/" + std::to_string(nr));
  };
  const std::vector<TaskResult> result = run_tasks(
      nr, workers,
      [&](int k) {
        if (opt.method == LanczosMethod::arpack)
          arpack_run(*runs[k].factor, L, B, runs[k].nev, runs[k].ncv, maxit, tol, values_of(k),
                     vectors_of(k), status[k]);
        else
          unrestarted_run(*runs[k].factor, L, B, runs[k].nev, opt.max_steps, tol, values_of(k),
                          vectors_of(k), status[k]);
      },
      progress, "eigen-solve");
  applies_done += applies_now();
  // Copy out, then check.
  for (int k = 0; k < nr; ++k) {
    RunSpec& r = runs[k];
    r.values.assign(values_of(k), values_of(k) + r.nev);
    r.vectors = Eigen::Map<Eigen::MatrixXd>(vectors_of(k), n, r.nev);
    if (result[k].threw) status[k].stage = 4;
    status[k].done = result[k].done;
  }
  for (int k = 0; k < nr; ++k)
    runs[k].outcome = {status[k].info,      status[k].stage,      status[k].iterations,
                       status[k].nconv,     status[k].done,       status[k].second_passes,
                       status[k].solve_cpu, status[k].arpack_cpu, status[k].ritz_cpu};
  for (int k = 0; k < nr; ++k)
    if (runs[k].outcome.stage != 0 || !runs[k].outcome.done)
      throw_run_failure(runs[k], maxit, opt.max_steps, n, opt.method);
}

// Inertia check of one run: the eigenvalues strictly inside the range of
// those it found (shrunk by 1e-8 (|lambda| + unit) at each end, so that
// equal eigenvalues at an end may be any of their copies) must all be among
// them. A single Krylov space meets each distinct eigenvalue once in exact
// arithmetic, so a copy of a repeated one can be missing (icospheres: 4 to
// 9 of every N below 60 unsliced before this check). Missing ones are the
// eigenvalues nearest the run's shift outside the span of those found: a
// Lanczos run deflated by them finds them, and they join the run (nev
// grows). Returns whether any were added; throws when the deflated run
// fails.
bool complete_run(const SparseMatrixd& L, const SparseMatrixd& B, const SparseLDLTAnalysis& an,
                  double unit, double tol, const EigenSolveOptions& opt, RunSpec& r,
                  long& applies) {
  const int n = static_cast<int>(L.rows());
  const auto [mn, mx] = std::minmax_element(r.values.begin(), r.values.end());
  const double lo = *mn + 1e-8 * (std::abs(*mn) + unit), hi = *mx - 1e-8 * (std::abs(*mx) + unit);
  if (!(lo < hi)) return false;
  const Factor flo = factor_near(L, B, an, lo, unit), fhi = factor_near(L, B, an, hi, -unit);
  int inside = 0;
  for (double v : r.values) inside += v >= flo.sigma && v < fhi.sigma;
  const int missing = fhi.below - flo.below - inside;
  if (missing <= 0) return false;
  if (r.nev + missing >= n - 1)
    throw Error("eigen-solve: " + std::to_string(missing) + " eigenvalues between " +
                num(flo.sigma) + " and " + num(fhi.sigma) + " were missed");
  const Factor& f = *r.factor;
  ShiftInvertProblem p;
  p.L = &L;
  p.B = &B;
  p.sigma = f.sigma;
  p.solve = [&f](const double* x, double* y) { f.ldlt->solve(x, y); };
  Eigen::VectorXd start(n), values(missing);
  start_vector(start.data(), n, 1);  // not the first run's vector
  Eigen::MatrixXd vectors(n, missing);
  LanczosCounters c;
  const Eigen::MatrixXd found = r.vectors;
  if (!lanczos_shift_invert(p, start.data(), missing,
                            std::min(n, step_limit(missing, opt.max_steps)), tol, values.data(),
                            vectors.data(), c, nullptr, &found))
    throw Error("eigen-solve: a deflated Lanczos run for " + std::to_string(missing) +
                " missed eigenvalues near sigma = " + num(f.sigma) + " did not converge (" +
                std::to_string(c.converged) + " in " + std::to_string(c.steps) + " steps)");
  applies += c.applies;
  // The union, ascending.
  std::vector<std::pair<double, int>> all;
  for (int i = 0; i < r.nev; ++i) all.emplace_back(r.values[static_cast<std::size_t>(i)], i);
  for (int i = 0; i < missing; ++i) all.emplace_back(values[i], r.nev + i);
  std::stable_sort(all.begin(), all.end());
  const int total = r.nev + missing;
  std::vector<double> v(static_cast<std::size_t>(total));
  Eigen::MatrixXd V(n, total);
  for (int k = 0; k < total; ++k) {
    const auto [value, i] = all[static_cast<std::size_t>(k)];
    v[static_cast<std::size_t>(k)] = value;
    if (i < r.nev)
      V.col(k) = found.col(i);
    else
      V.col(k) = vectors.col(i - r.nev);
  }
  r.values = std::move(v);
  r.vectors = std::move(V);
  r.nev = total;
  return true;
}

// Piecewise-linear counting function through inertia points (sigma, count).
struct CountTable {
  std::vector<std::pair<double, double>> pts;  // sorted by sigma, starting at (0, 0)
  double weyl_slope;                           // area / (4 pi)
  void add(double s, int c) {
    pts.emplace_back(s, c);
    std::sort(pts.begin(), pts.end());
  }
  // Estimated count below lambda.
  double count(double lambda) const {
    if (lambda <= 0) return 0;
    for (std::size_t i = 1; i < pts.size(); ++i)
      if (lambda <= pts[i].first) {
        auto [s0, c0] = pts[i - 1];
        auto [s1, c1] = pts[i];
        return c0 + (c1 - c0) * (lambda - s0) / (s1 - s0);
      }
    return pts.back().second + slope_top() * (lambda - pts.back().first);
  }
  // Estimated lambda of index t.
  double lambda(double t) const {
    if (t <= 0) return 0;
    for (std::size_t i = 1; i < pts.size(); ++i)
      if (t <= pts[i].second && pts[i].second > pts[i - 1].second) {
        auto [s0, c0] = pts[i - 1];
        auto [s1, c1] = pts[i];
        if (t >= c0) return s0 + (s1 - s0) * (t - c0) / (c1 - c0);
      }
    return pts.back().first + (t - pts.back().second) / slope_top();
  }
  double slope_top() const {
    for (std::size_t i = pts.size(); i-- > 1;)
      if (pts[i].second > pts[i - 1].second)
        return (pts[i].second - pts[i - 1].second) / (pts[i].first - pts[i - 1].first);
    return weyl_slope;
  }
};

// B-orthonormalises the columns [a, b) and rediagonalises them (Rayleigh-Ritz):
// used for (near-)equal eigenvalues whose vectors came from different runs.
void cluster_fix(const SparseMatrixd& L, const SparseMatrixd& B, Eigen::VectorXd& values,
                 Eigen::MatrixXd& vecs, int a, int b) {
  Eigen::MatrixXd X = vecs.middleCols(a, b - a);
  Eigen::MatrixXd BX = B * X;
  Eigen::MatrixXd G = X.transpose() * BX;
  Eigen::LLT<Eigen::MatrixXd> llt(G);
  if (llt.info() != Eigen::Success)
    throw Error("eigen-solve: eigenvectors of a cluster near lambda = " + num(values[a]) +
                " are linearly dependent");
  // X R^-1 with G = R^T R.
  Eigen::MatrixXd R = llt.matrixU();
  X = R.triangularView<Eigen::Upper>().solve<Eigen::OnTheRight>(X);
  Eigen::MatrixXd H = X.transpose() * (L * X);
  H = 0.5 * (H + H.transpose()).eval();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(H);
  vecs.middleCols(a, b - a) = X * es.eigenvectors();
  values.segment(a, b - a) = es.eigenvalues();
}

}  // namespace

int planned_slices(int n, int N, int slice_eigenpairs, bool slicing) {
  // Eigenpairs per run: the re-orthogonalisation grows as n m^2 per run,
  // the per-run overhead (factorisation, overlap) as n; small meshes favour
  // short runs.
  const int m = slice_eigenpairs > 0 ? slice_eigenpairs : (n < 8000 ? 40 : 100);
  if (!slicing || N <= 3 * m / 2) return 1;
  const int K = (N + m - 1) / m;
  return K + K % 2;
}

EigenPairs eigen_solve(const SparseMatrixd& L, const SparseMatrixd& B, int N,
                       const EigenSolveOptions& opt) {
  const int n = static_cast<int>(L.rows());
  if (L.cols() != n || B.rows() != n || B.cols() != n)
    throw Error("eigen-solve: L and B must be square and of the same size");
  if (N < 1 || N >= n)
    throw Error("eigen-solve: number of eigenpairs N = " + std::to_string(N) +
                " must be between 1 and the vertex count minus one (" + std::to_string(n - 1) +
                ")");
  EigenThreads eigen_threads;
  static const int kernels = arpack_blas_kernels();
  (void)kernels;
  const int maxit = std::max(1, opt.max_iterations);
  const double tol = opt.tolerance;
  // Plain loop: Eigen's vectorised sum() depends on the alignment of B's
  // value array, which varies with the heap, and the shifts depend on area.
  double area = 0;
  for (Eigen::Index i = 0; i < B.nonZeros(); ++i) area += B.valuePtr()[i];
  if (!(area > 0) || !std::isfinite(area))
    throw Error("eigen-solve: mass matrix sums to " + num(area));
  CountTable table;
  table.weyl_slope = area / (4 * M_PI);
  table.pts = {{0.0, 0.0}};
  const double lambda_unit = 4 * M_PI / area;  // Weyl spacing of eigenvalues
  EigenPairs out;
  auto t_fact = Clock::now();
  double fact_s = 0;
  // One fill-reducing ordering for every shift: L - sigma B has the pattern
  // of L + B whatever sigma is (spectral/sparse_ldlt.hpp).
  const SparseMatrixd pattern = L + B;
  const SparseLDLTAnalysis analysis(pattern);

  const int K = planned_slices(n, N, opt.slice_eigenpairs, opt.slicing);
  const bool slice = K > 1;

  std::vector<Factor> factors;
  std::vector<RunSpec> runs;
  if (!slice) {
    // One run around a small negative shift: L - sigma B positive definite.
    factors.push_back(factor_near(L, B, analysis, -1e-2 * lambda_unit, lambda_unit));
    fact_s += seconds_since(t_fact);
    int ncv = std::min(n, std::max(2 * N + 1, N + 20));
    runs.push_back({&factors[0], N, ncv, {}, {}, {}});
  } else {
    const double spacing = double(N) / K;
    std::vector<double> target(K), sigma(K);
    for (int k = 0; k < K; ++k) {
      target[k] = (k + 0.5) * spacing;
      sigma[k] = table.lambda(target[k]);  // Weyl's law at first
    }
    factors.resize(K);
    std::vector<char> fresh(K, 1);
    for (int iter = 0;; ++iter) {
      // An exception must not leave the parallel region (std::terminate):
      // keep the first by slice index, rethrow after it.
      std::vector<std::exception_ptr> failed(K);
#pragma omp parallel for schedule(dynamic, 1)
      for (int k = 0; k < K; ++k) {
        if (!fresh[k]) continue;
        try {
          factors[k] = factor_near(L, B, analysis, sigma[k], lambda_unit);
        } catch (...) {
          failed[k] = std::current_exception();
        }
      }
      for (auto& e : failed)
        if (e) std::rethrow_exception(e);
      bool ok = true;
      for (int k = 0; k < K; ++k)
        if (fresh[k]) table.add(factors[k].sigma, factors[k].below);
      std::fill(fresh.begin(), fresh.end(), 0);
      for (int k = 0; k < K; ++k)
        if (std::abs(factors[k].below - target[k]) > 0.25 * spacing) {
          ok = false;
          fresh[k] = 1;
          sigma[k] = table.lambda(target[k]);
        }
      if (opt.progress)
        opt.progress(0, 1, "factorised " + std::to_string(table.pts.size() - 1) + " shifts");
      if (ok || iter == 3) break;
    }
    fact_s += seconds_since(t_fact);
    std::sort(factors.begin(), factors.end(),
              [](const Factor& a, const Factor& b) { return a.sigma < b.sigma; });
    // Drop shifts that duplicate a count or sit above everything needed.
    std::vector<Factor> kept;
    for (auto& f : factors) {
      if (!kept.empty() && f.below == kept.back().below) continue;
      if (!kept.empty() && kept.back().below >= N) continue;
      kept.push_back(std::move(f));
    }
    factors = std::move(kept);
    // Indices each run covers beyond its share: the overlap in which adjacent
    // runs must agree, and where the cut is placed at the largest gap.
    const int pad = 6;
    const int nk = static_cast<int>(factors.size());
    for (int k = 0; k < nk; ++k) {
      const Factor& f = factors[k];
      int lo = k == 0 ? 0 : (factors[k - 1].below + f.below) / 2 - pad;
      int hi = k == nk - 1 ? N + pad : (f.below + factors[k + 1].below) / 2 + pad;
      lo = std::max(0, lo);
      hi = std::min(n, hi);
      const double d = std::max(f.sigma - table.lambda(lo), table.lambda(hi - 1) - f.sigma);
      double est = table.count(f.sigma + d) - table.count(f.sigma - d);
      int nev = static_cast<int>(std::ceil(1.05 * est)) + 4;
      nev = std::max(nev, hi - lo + 2);
      nev = std::min(nev, n - 2);
      int ncv = std::min(n, 2 * nev + 1);
      runs.push_back({&factors[k], nev, ncv, {}, {}, {}});
    }
  }

  // Lanczos runs, then for slicing: coverage, agreement, assembly.
  auto t_lz = Clock::now();
  long applies = 0;
  double total = 0;
  for (auto& r : runs) total += 1.15 * r.ncv;
  out.values.resize(N);
  out.vectors.resize(n, N);
  if (!slice) {
    execute_runs(runs, L, B, maxit, tol, 1, opt, applies, total);
    // No other run checks this one: count by inertia, and find what a
    // single Krylov space missed (copies of repeated eigenvalues).
    for (int round = 0; round < 4; ++round)
      if (!complete_run(L, B, analysis, lambda_unit, tol, opt, runs[0], applies)) break;
    for (int i = 0; i < N; ++i) out.values[i] = runs[0].values[static_cast<std::size_t>(i)];
    out.vectors = runs[0].vectors.leftCols(N);
  } else {
    bool repaired = false;
    int repairs = 0;
    for (int attempt = 0;; ++attempt) {
      // Slices: inertia gives every run's first index and adjacent runs must
      // agree on their overlap, which catches a missed copy.
      if (!repaired) execute_runs(runs, L, B, maxit, tol, opt.workers, opt, applies, total);
      repaired = false;
      // first index covered by each run
      bool again = false;
      const int nk = static_cast<int>(runs.size());
      std::vector<int> first(nk), last(nk);
      for (int k = 0; k < nk; ++k) {
        const RunSpec& r = runs[k];
        int nb = 0;
        for (double v : r.values)
          if (v < r.factor->sigma) ++nb;
        first[k] = r.factor->below - nb;
        last[k] = first[k] + r.nev - 1;
        if (first[k] < 0)
          throw Error("eigen-solve: Lanczos run at sigma = " + num(r.factor->sigma) + " found " +
                      std::to_string(nb) + " eigenvalues below its shift, inertia says " +
                      std::to_string(r.factor->below));
      }
      std::vector<int> grow(nk, 0);
      if (first[0] != 0) grow[0] = 1;
      if (last[nk - 1] < N - 1) grow[nk - 1] = 1;
      for (int k = 0; k + 1 < nk; ++k)
        if (first[k + 1] > std::min(last[k], last[k + 1]) - 1)
          grow[k] = grow[k + 1] = 1;  // need an overlap of two
      for (int k = 0; k < nk; ++k)
        if (grow[k]) {
          again = true;
          runs[k].nev = std::min(n - 2, runs[k].nev * 3 / 2 + 10);
          runs[k].ncv = std::min(n, 2 * runs[k].nev + 1);
        }
      if (again) {
        if (attempt >= 3)
          throw Error("eigen-solve: spectrum slices do not cover the eigenpairs 0.." +
                      std::to_string(N - 1));
        // Rerun everything (cheap to reason about; rare).
        for (auto& r : runs) total += 1.15 * r.ncv;
        continue;
      }
      // A run that missed a copy of a repeated eigenvalue disagrees with a
      // neighbour on their overlap: both are checked by inertia and
      // completed (complete_run), then the runs are placed again.
      int bad = -1;
      for (int k = 0; k + 1 < nk && bad < 0; ++k)
        for (int i = std::max(first[k], first[k + 1]); i <= std::min(last[k], last[k + 1]); ++i) {
          const double va = runs[k].values[static_cast<std::size_t>(i - first[k])],
                       vb = runs[k + 1].values[static_cast<std::size_t>(i - first[k + 1])];
          if (std::abs(va - vb) > 1e-7 * std::max(std::abs(va), lambda_unit)) {
            bad = k;
            break;
          }
        }
      if (bad >= 0 && repairs < 4) {
        ++repairs;
        const bool a = complete_run(L, B, analysis, lambda_unit, tol, opt, runs[bad], applies);
        const bool b = complete_run(L, B, analysis, lambda_unit, tol, opt, runs[bad + 1], applies);
        if (a || b) {
          repaired = true;
          --attempt;  // not a widening
          continue;
        }
      }
      // Boundaries: in each overlap, cut at the largest relative gap.
      std::vector<int> cut(nk + 1);
      cut[0] = 0;
      cut[nk] = N;
      const double vscale = lambda_unit;
      for (int k = 0; k + 1 < nk; ++k) {
        const RunSpec &a = runs[k], &b = runs[k + 1];
        const int shared_last = std::min(last[k], last[k + 1]);
        int lo = std::max({first[k + 1], first[k] + 1, cut[k] + 1});
        int hi = std::min(shared_last, N - 1);
        // agreement of shared eigenvalues
        for (int i = std::max(first[k], first[k + 1]); i <= shared_last; ++i) {
          double va = a.values[i - first[k]], vb = b.values[i - first[k + 1]];
          if (std::abs(va - vb) > 1e-7 * std::max(std::abs(va), vscale))
            throw Error("eigen-solve: slices at sigma = " + num(a.factor->sigma) + " and " +
                        num(b.factor->sigma) + " disagree on eigenvalue " + std::to_string(i) +
                        " (" + num(va) + " vs " + num(vb) + "): an eigenpair was missed");
        }
        if (lo > hi)
          throw Error("eigen-solve: spectrum slices at sigma = " + num(a.factor->sigma) + " and " +
                      num(b.factor->sigma) + " leave no place to cut between them");
        int best = lo;
        double gap = -1;
        for (int i = lo; i <= hi; ++i) {
          // candidate: run k owns < i, run k+1 owns >= i
          double below = a.values[i - 1 - first[k]], above = b.values[i - first[k + 1]];
          double g = (above - below) / std::max(std::abs(above), vscale);
          if (g > gap) {
            gap = g;
            best = i;
          }
        }
        cut[k + 1] = std::min(best, N);
      }
      for (int k = 0; k < nk; ++k)
        for (int i = cut[k]; i < cut[k + 1]; ++i) {
          out.values[i] = runs[k].values[i - first[k]];
          out.vectors.col(i) = runs[k].vectors.col(i - first[k]);
        }
      for (auto& r : runs) r.vectors.resize(0, 0);
      // Near-equal eigenvalues across a cut: B-orthonormalise and rediagonalise.
      for (int k = 1; k < nk; ++k) {
        int c = cut[k];
        if (c <= 0 || c >= N) continue;
        auto close = [&](int i) {  // i-1 and i nearly equal
          return out.values[i] - out.values[i - 1] <=
                 1e-8 * std::max(std::abs(out.values[i]), vscale);
        };
        if (!close(c)) continue;
        int a = c - 1, b = c + 1;
        while (a > 0 && close(a)) --a;
        while (b < N && close(b)) ++b;
        cluster_fix(L, B, out.values, out.vectors, a, b);
      }
      break;
    }
  }
  out.stats.factorisation_s = fact_s;
  out.stats.lanczos_s = seconds_since(t_lz);
  out.stats.slices = static_cast<int>(runs.size());
  out.stats.operator_applies = applies;
  for (auto& r : runs) {
    if (opt.method == LanczosMethod::arpack) out.stats.restarts += r.outcome.iterations;
    out.stats.second_passes += r.outcome.second_passes;
    out.stats.solve_cpu_s += r.outcome.solve_cpu;
    out.stats.arpack_cpu_s += r.outcome.arpack_cpu;
    out.stats.ritz_cpu_s += r.outcome.ritz_cpu;
  }
  for (int i = 0; i < N; ++i)
    if (!std::isfinite(out.values[i]))
      throw Error("eigen-solve: eigenvalue " + std::to_string(i) + " is not finite");
  if (!out.vectors.allFinite()) throw Error("eigen-solve: eigenvectors are not finite");
  if (opt.progress) opt.progress(total, total, "done");
  return out;
}

}  // namespace foldkit
