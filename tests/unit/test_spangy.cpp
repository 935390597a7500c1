// SPANGY pieces against analytic references and the shared reference spectra
// ($FOLDKIT_SHARED/reference/spectra.md: slam, independent code; skipped when absent).
// GCC 12 false positive inside Eigen AVX-512 GEMM kernels.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "core/error.hpp"
#include "io/eigenpairs_file.hpp"
#include "io/mesh_io.hpp"
#include "measure/zscore_clip.hpp"
#include "mesh/icosphere.hpp"
#include "mesh/surface_check.hpp"
#include "spectral/eigen_solve.hpp"
#include "spectral/laplace_beltrami.hpp"
#include "spectral/mean_curvature.hpp"
#include "spectral/spectrum_bands.hpp"
#include "support/test_shapes.hpp"

using namespace foldkit;

namespace {

struct Result {
  EigenPairs e;
  Eigen::VectorXd H, C;
  std::vector<BandRange> bands;
  std::vector<double> power;
};

Result analyse(const Mesh& m, int N, EigenSolveOptions o = {}) {
  Result r;
  SparseMatrixd L, B;
  laplace_beltrami(m.points, m.cells, L, B);
  r.e = eigen_solve(L, B, N, o);
  r.H = mean_curvature(m.points, m.cells);
  r.C = spectral_coefficients(r.H, B, r.e.vectors);
  r.bands = spectral_bands(r.e.values);
  r.power = band_powers(r.C, r.bands);
  return r;
}

// Unit sphere, radius r(theta) = 1 + eps * P_l(cos theta) (zonal harmonic).
Mesh bumpy_sphere(int subdivisions, int l, double eps) {
  Mesh m = icosphere(subdivisions);
  for (Eigen::Index i = 0; i < m.points.rows(); ++i) {
    Eigen::Vector3d p = m.points.row(i);
    const double x = p.z();
    double p0 = 1, p1 = x;  // Legendre recurrence
    for (int k = 1; k < l; ++k) {
      double p2 = ((2 * k + 1) * x * p1 - k * p0) / (k + 1);
      p0 = p1;
      p1 = p2;
    }
    const double P = l == 0 ? 1 : p1;
    m.points.row(i) = (1 + eps * P) * p.transpose();
  }
  return m;
}

Mesh tetra() {
  Mesh m;
  m.points.resize(4, 3);
  m.points << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  m.cells.resize(4, 3);
  m.cells << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3;
  return m;
}

std::string check_message(const Mesh& m) {
  try {
    surface_check(m.points, m.cells);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(MeanCurvature, SphereGivesOneOverR) {
  for (double R : {1.0, 2.0, 7.5}) {
    Mesh m = icosphere(3, R);
    Eigen::VectorXd H = mean_curvature(m.points, m.cells);
    EXPECT_LT((H.array() - 1 / R).abs().maxCoeff(), 1e-12 / R) << R;
  }
}

TEST(MeanCurvature, InwardOrientationFlipsSign) {
  Mesh m = icosphere(2, 3.0);
  for (Eigen::Index f = 0; f < m.cells.rows(); ++f) std::swap(m.cells(f, 1), m.cells(f, 2));
  Eigen::VectorXd H = mean_curvature(m.points, m.cells);
  EXPECT_NEAR(H.mean(), -1 / 3.0, 1e-12);
}

TEST(MeanCurvature, EllipsoidPoles) {
  // Ellipsoid with semi-axes (a, a, c): at the poles H = c / a^2.
  Mesh m = icosphere(5);
  const double a = 2.0, c = 1.0;
  m.points.col(0) *= a;
  m.points.col(1) *= a;
  m.points.col(2) *= c;
  Eigen::VectorXd H = mean_curvature(m.points, m.cells);
  Eigen::Index top;
  m.points.col(2).maxCoeff(&top);
  EXPECT_NEAR(H[top], c / (a * a), 0.01 * c / (a * a));
}

TEST(MeanCurvature, ConvexSurfaceIsPositive) {
  Mesh m = test_generic_surface(4);
  Eigen::VectorXd H = mean_curvature(m.points, m.cells);
  EXPECT_GT(H.minCoeff(), 0.0);  // this ellipsoid is convex enough
}

TEST(ZscoreClip, ClipsToInlierRange) {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(100);
  for (int i = 0; i < 100; ++i) x[i] = (i % 10) * 0.1;
  x[3] = 100;
  x[7] = -100;
  Eigen::VectorXd y = x;
  EXPECT_EQ(zscore_clip(y), 2);
  EXPECT_DOUBLE_EQ(y[3], 0.9);  // the largest inlier
  EXPECT_DOUBLE_EQ(y[7], 0.0);  // the smallest inlier
  Eigen::VectorXd c = Eigen::VectorXd::Constant(5, 2.0);
  EXPECT_EQ(zscore_clip(c), 0);
}

TEST(Spangy, SphereRadius2Reference) {
  Result r = analyse(icosphere(3, 2.0), 200);
  EXPECT_LT((r.H.array() - 0.5).abs().maxCoeff(), 1e-12);
  ASSERT_EQ(r.bands.size(), 5u);
  const int ranges[5][2] = {{0, 0}, {1, 8}, {9, 35}, {36, 108}, {109, 199}};
  for (int k = 0; k < 5; ++k) {
    EXPECT_EQ(r.bands[k][0], ranges[k][0]) << k;
    EXPECT_EQ(r.bands[k][1], ranges[k][1]) << k;
  }
  EXPECT_NEAR(r.power[0], 12.5064927, 1e-7);
  for (int k = 1; k < 5; ++k) EXPECT_LT(r.power[k], 1e-20) << k;
}

TEST(Spangy, EigenvectorsBOrthonormalWithSlicing) {
  Mesh m = test_generic_surface(3);
  SparseMatrixd L, B;
  laplace_beltrami(m.points, m.cells, L, B);
  EigenSolveOptions o;
  o.slice_eigenpairs = 40;
  EigenPairs e = eigen_solve(L, B, 300, o);
  EXPECT_GE(e.stats.slices, 6);
  Eigen::MatrixXd G = e.vectors.transpose() * (B * e.vectors);
  EXPECT_LT((G - Eigen::MatrixXd::Identity(300, 300)).cwiseAbs().maxCoeff(), 1e-10);
  Eigen::MatrixXd R = L * e.vectors - B * e.vectors * e.values.asDiagonal();
  EXPECT_LT(R.cwiseAbs().maxCoeff(), 1e-9 * e.values.maxCoeff());
}

TEST(Spangy, SlicingMatchesOnePlainRun) {
  Mesh m = test_generic_surface(3);
  SparseMatrixd L, B;
  laplace_beltrami(m.points, m.cells, L, B);
  EigenSolveOptions plain;
  plain.slicing = false;
  EigenSolveOptions sliced;
  sliced.slice_eigenpairs = 30;
  const int N = 250;
  EigenPairs a = eigen_solve(L, B, N, plain), b = eigen_solve(L, B, N, sliced);
  EXPECT_EQ(a.stats.slices, 1);
  EXPECT_GE(b.stats.slices, 8);
  for (int i = 1; i < N; ++i) EXPECT_NEAR(a.values[i], b.values[i], 1e-9 * a.values[i]) << i;
  // Same eigenvectors up to sign (this surface has no repeated eigenvalues).
  Eigen::MatrixXd G = a.vectors.transpose() * (B * b.vectors);
  for (int i = 0; i < N; ++i) EXPECT_NEAR(std::abs(G(i, i)), 1.0, 1e-8) << i;
}

TEST(Spangy, SameBytesForAnyWorkerCount) {
  Mesh m = test_generic_surface(3);
  SparseMatrixd L, B;
  laplace_beltrami(m.points, m.cells, L, B);
  EigenSolveOptions o1, o2;
  o1.slice_eigenpairs = o2.slice_eigenpairs = 40;
  o2.workers = 2;
  EigenPairs a = eigen_solve(L, B, 200, o1), b = eigen_solve(L, B, 200, o2);
  EXPECT_TRUE(a.values == b.values);
  EXPECT_TRUE(a.vectors == b.vectors);
}

TEST(Spangy, PowersInvariantUnderRigidMotionAndScaling) {
  Mesh m = test_generic_surface(3);
  Result a = analyse(m, 150);
  Mesh t = m;
  const Eigen::Matrix3d Rot =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  for (Eigen::Index i = 0; i < t.points.rows(); ++i) {
    Eigen::Vector3d p = t.points.row(i);
    t.points.row(i) = (3.5 * (Rot * p) + Eigen::Vector3d(10, -4, 2)).transpose();
  }
  Result b = analyse(t, 150);
  ASSERT_EQ(a.power.size(), b.power.size());
  for (std::size_t k = 0; k < a.power.size(); ++k)
    EXPECT_NEAR(a.power[k], b.power[k], 1e-8 * a.power[0]) << k;
  EXPECT_NEAR(b.e.values[1] * 3.5 * 3.5, a.e.values[1], 1e-9 * a.e.values[1]);
}

TEST(Spangy, HarmonicBumpPowerInItsBand) {
  // r = 1 + eps P_l: the curvature gains a Y_l0 component; its power lands in
  // the band holding l(l+1) (continuum eigenvalue of the unit sphere).
  for (int l : {3, 6}) {
    Result r = analyse(bumpy_sphere(4, l, 0.02), 120);
    const double target = l * (l + 1);
    int band = -1;
    for (std::size_t k = 1; k < r.bands.size(); ++k) {
      double lo = r.e.values[r.bands[k][0]], hi = r.e.values[r.bands[k][1]];
      if (target >= lo * 0.98 && target <= hi * 1.02) band = static_cast<int>(k);
    }
    ASSERT_GT(band, 0) << l;
    double others = 0;
    for (std::size_t k = 1; k < r.power.size(); ++k)
      if (static_cast<int>(k) != band) others += r.power[k];
    EXPECT_GT(r.power[band], 20 * others) << "l = " << l << " band " << band;
  }
}

TEST(Spangy, SumOfSquaresApproachesIntegralOfH2) {
  Mesh m = bumpy_sphere(3, 4, 0.05);
  SparseMatrixd L, B;
  laplace_beltrami(m.points, m.cells, L, B);
  Eigen::VectorXd H = mean_curvature(m.points, m.cells);
  const double ih2 = H.dot(B * H);
  double prev = 0;
  for (int N : {50, 200, 600}) {
    EigenPairs e = eigen_solve(L, B, N);
    double s = spectral_coefficients(H, B, e.vectors).squaredNorm();
    EXPECT_GT(s, prev);
    EXPECT_LE(s, ih2 * (1 + 1e-10));
    prev = s;
  }
  EXPECT_GT(prev, 0.999 * ih2);
}

TEST(Spangy, DominantBandAndParcels) {
  // Two bands, band 2 dominates at vertex 0, band 1 at vertices 1, 2.
  Eigen::VectorXd f(4);
  f << 1, -1, 1, 1;
  Eigen::MatrixXd s(4, 3);
  s << 9, 0.1, 0.5, 9, -0.5, -0.1, 9, 0.3, 0.2, 9, 0.3, 0.1;
  Eigen::VectorXi lab = dominant_band(f, s);
  EXPECT_EQ(lab[0], 2);
  EXPECT_EQ(lab[1], -1);
  EXPECT_EQ(lab[2], 1);
  EXPECT_EQ(lab[3], 1);
  Mesh t = tetra();
  auto p = band_parcels(t.cells, lab, 2);
  EXPECT_EQ(p[0][0], 1);  // vertices 2,3 joined by an edge: one +1 parcel
  EXPECT_EQ(p[0][1], 1);
  EXPECT_EQ(p[1][0], 1);
  EXPECT_EQ(p[1][1], 0);
}

TEST(SurfaceCheck, AcceptsClosedSurfaces) {
  EXPECT_EQ(check_message(icosphere(2)), "");
  EXPECT_EQ(check_message(tetra()), "");
}

TEST(SurfaceCheck, NamesEachProblem) {
  Mesh open = tetra();
  open.cells.conservativeResize(3, 3);
  EXPECT_NE(check_message(open).find("not closed"), std::string::npos) << check_message(open);

  Mesh two = tetra();
  two.points.conservativeResize(8, 3);
  two.cells.conservativeResize(8, 3);
  for (int i = 0; i < 4; ++i)
    two.points.row(4 + i) = two.points.row(i) + Eigen::RowVector3d(5, 0, 0);
  for (int f = 0; f < 4; ++f)
    for (int k = 0; k < 3; ++k) two.cells(4 + f, k) = two.cells(f, k) + 4;
  EXPECT_NE(check_message(two).find("2 connected components"), std::string::npos)
      << check_message(two);

  Mesh nm = tetra();  // a fifth triangle on edge 0-1
  nm.points.conservativeResize(5, 3);
  nm.points.row(4) << 0.5, -1, 0.3;
  nm.cells.conservativeResize(5, 3);
  nm.cells.row(4) << 0, 1, 4;
  EXPECT_NE(check_message(nm).find("more than two triangles"), std::string::npos)
      << check_message(nm);

  Mesh flat = tetra();
  flat.points.row(3) << 0.5, 0.5, 0;  // in the plane of triangle 0-1-2, on edge 1-2
  EXPECT_NE(check_message(flat).find("zero-area"), std::string::npos) << check_message(flat);

  Mesh dup = icosphere(1);
  dup.points.row(5) = dup.points.row(3);
  EXPECT_NE(check_message(dup).find("duplicate"), std::string::npos) << check_message(dup);
}

TEST(EigenpairsFile, RoundTripAndMismatch) {
  Mesh m = icosphere(2);
  SparseMatrixd L, B;
  laplace_beltrami(m.points, m.cells, L, B);
  EigenPairs e = eigen_solve(L, B, 20);
  const std::string path = ::testing::TempDir() + "spangy_eigen_test.bin";
  std::remove(path.c_str());
  const auto sum = mesh_checksum(m.points, m.cells);
  write_eigenpairs(path, e.values, e.vectors, sum);
  Eigen::VectorXd v;
  Eigen::MatrixXd V;
  read_eigenpairs(path, m.points.rows(), sum, v, V);
  EXPECT_TRUE(v == e.values);
  EXPECT_TRUE(V == e.vectors);
  Mesh moved = m;
  moved.points(0, 0) += 1e-9;
  EXPECT_THROW(
      read_eigenpairs(path, m.points.rows(), mesh_checksum(moved.points, moved.cells), v, V),
      Error);
  EXPECT_THROW(read_eigenpairs(path, 10, sum, v, V), Error);
  std::remove(path.c_str());
}

namespace {

// The message of the Error eigen_solve throws for 300 eigenpairs of the
// generic surface in slices of 40 with options o; empty if it throws none.
std::string non_convergence_message(EigenSolveOptions o) {
  Mesh m = test_generic_surface(3);
  SparseMatrixd L, B;
  laplace_beltrami(m.points, m.cells, L, B);
  o.slice_eigenpairs = 40;
  try {
    eigen_solve(L, B, 300, o);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(EigenSolve, NonConvergenceIsAClearError) {
  EigenSolveOptions o;
  o.method = LanczosMethod::arpack;
  o.max_iterations = 1;
  const std::string s = non_convergence_message(o);
  EXPECT_NE(s.find("did not converge"), std::string::npos) << s;
  EXPECT_NE(s.find("info = 1"), std::string::npos) << s;
  EXPECT_NE(s.find("iterations"), std::string::npos) << s;
}

TEST(EigenSolve, UnrestartedNonConvergenceIsAClearError) {
  EigenSolveOptions o;
  o.max_steps = 50;  // 40 eigenpairs per slice need about 90 vectors
  const std::string s = non_convergence_message(o);
  EXPECT_NE(s.find("did not converge"), std::string::npos) << s;
  EXPECT_NE(s.find("in 50 steps (limit 50)"), std::string::npos) << s;
  EXPECT_NE(s.find("sigma = "), std::string::npos) << s;
}

// Our unrestarted Lanczos against ARPACK's (independent code: implicit
// restarts, its own Gram-Schmidt), sliced and plain, on a surface without
// symmetry: the same eigenvalues and eigenvectors.
TEST(EigenSolve, UnrestartedLanczosMatchesArpack) {
  Mesh m = test_generic_surface(3);
  SparseMatrixd L, B;
  laplace_beltrami(m.points, m.cells, L, B);
  for (bool slicing : {true, false}) {
    EigenSolveOptions own, ref;
    own.slicing = ref.slicing = slicing;
    own.slice_eigenpairs = ref.slice_eigenpairs = 30;
    ref.method = LanczosMethod::arpack;
    const int N = 250;
    EigenPairs a = eigen_solve(L, B, N, own), b = eigen_solve(L, B, N, ref);
    EXPECT_EQ(a.stats.restarts, 0);
    EXPECT_GT(b.stats.restarts, 0);
    for (int i = 1; i < N; ++i)
      EXPECT_NEAR(a.values[i], b.values[i], 1e-10 * b.values[i]) << i << " slicing " << slicing;
    Eigen::MatrixXd G = a.vectors.transpose() * (B * b.vectors);
    for (int i = 0; i < N; ++i) EXPECT_NEAR(std::abs(G(i, i)), 1.0, 1e-8) << i;
    Eigen::MatrixXd Ga = a.vectors.transpose() * (B * a.vectors);
    EXPECT_LT((Ga - Eigen::MatrixXd::Identity(N, N)).cwiseAbs().maxCoeff(), 1e-10);
  }
}

// Repeated eigenvalues: on an icosphere the sphere's 2l+1 copies split only
// into the icosahedral group's multiplets (up to 5 equal eigenvalues), which
// a single-vector Krylov space meets once in exact arithmetic. Every copy
// must be found, as ARPACK finds them.
TEST(EigenSolve, UnrestartedLanczosFindsRepeatedEigenvalues) {
  Mesh m = icosphere(3);
  SparseMatrixd L, B;
  laplace_beltrami(m.points, m.cells, L, B);
  for (int slice : {0, 25}) {
    EigenSolveOptions own, ref;
    own.slice_eigenpairs = ref.slice_eigenpairs = slice;
    own.slicing = ref.slicing = slice > 0;
    ref.method = LanczosMethod::arpack;
    const int N = 100;
    EigenPairs a = eigen_solve(L, B, N, own), b = eigen_solve(L, B, N, ref);
    int repeats = 0;
    for (int i = 1; i < N; ++i) {
      EXPECT_NEAR(a.values[i], b.values[i], 1e-10 * b.values[i]) << i << " slice " << slice;
      if (b.values[i] - b.values[i - 1] < 1e-9 * b.values[i]) ++repeats;
    }
    EXPECT_GT(repeats, 40);  // the test means something only with many copies
    // Same eigenspaces: a's vectors lie in b's span of the first N.
    Eigen::MatrixXd G = b.vectors.transpose() * (B * a.vectors);
    for (int i = 0; i + 10 < N; ++i) EXPECT_NEAR(G.col(i).norm(), 1.0, 1e-8) << i;
  }
}

// Every N against a dense generalised solver (Eigen's, independent) on
// icospheres, whose spectra repeat (multiplets of up to 5): unsliced runs
// (the unrestarted method confirms its set with a fresh block) and sliced
// ones (inertia and overlaps), up to N = #V - 1. Without the confirmation
// the unsliced runs returned a later eigenvalue for a missed copy at 4 to 9
// of these N per mesh.
TEST(EigenSolve, EveryNOnIcospheresMatchesADenseSolver) {
  for (int level : {0, 1, 2, 3}) {
    const Mesh m = icosphere(level);
    SparseMatrixd L, B;
    laplace_beltrami(m.points, m.cells, L, B);
    const int n = static_cast<int>(L.rows());
    const Eigen::MatrixXd Ld = L, Bd = B;
    const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> dense(Ld, Bd,
                                                                          Eigen::EigenvaluesOnly);
    std::vector<int> Ns;
    if (level < 3)
      for (int N = 1; N < n; N += (n < 50 ? 1 : 7)) Ns.push_back(N);
    else  // where the unsliced runs went wrong, and a larger one
      Ns = {20, 24, 25, 30, 31, 32, 45, 46, 52, 120};
    Ns.push_back(n - 1);
    for (int N : Ns)
      for (bool slicing : {false, true}) {
        if (slicing && N < 20) continue;
        EigenSolveOptions o;
        o.slicing = slicing;
        o.slice_eigenpairs = 12;
        const EigenPairs e = eigen_solve(L, B, N, o);
        const double scale = std::max(dense.eigenvalues()[N - 1], dense.eigenvalues()[1]);
        for (int i = 0; i < N; ++i)
          ASSERT_NEAR(e.values[i], dense.eigenvalues()[i], 1e-9 * scale)
              << "level " << level << " N " << N << " index " << i << " slicing " << slicing;
      }
  }
}

TEST(RealData, SlamExampleMesh) {
  const char* env = std::getenv("FOLDKIT_SHARED");
  const std::string path = std::string(env ? env : "../shared") + "/data/slam_example_mesh.gii";
  if (!std::ifstream(path)) GTEST_SKIP() << path << " absent";
  Mesh m = read_mesh(path);
  Result r = analyse(m, 300);
  SparseMatrixd L, B;
  laplace_beltrami(m.points, m.cells, L, B);
  EXPECT_NEAR(B.sum(), 6436.88, 0.01);
  for (double p : r.power) EXPECT_GE(p, 0.0);
  const double ih2 = r.H.dot(B * r.H);
  EXPECT_LE(r.C.squaredNorm(), ih2 * (1 + 1e-9));
  EXPECT_GT(r.C.squaredNorm(), 0.1 * ih2);
}
