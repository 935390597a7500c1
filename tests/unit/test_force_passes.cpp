// The force passes on every instruction set this CPU supports
// (model/force_passes.hpp, core/simd_path.hpp): the same forces, energy and
// inverted count on the same mesh as the scalar build, within 1e-12 of the
// largest force (the paths differ only by fused multiply-adds); each path
// the same bytes for 1 and 2 threads.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "core/error.hpp"
#include "core/simd_path.hpp"
#include "grow_test_mesh.hpp"
#include "model/elastic_body.hpp"

using namespace foldkit;
using foldkit::testing::grid_state;

namespace {

struct Result {
  Points f;
  double energy = 0;
  long inverted = 0;
};

// A grid of n^3 cubes, grown (t = 0.4) and jittered, with one interior node
// pushed through its neighbours' faces so that both the closed form and
// the inversion-safe fallback run.
struct Case {
  State s;
  ModelParams p;
  explicit Case(int n) {
    s = grid_state(n, 0.1);
    p.thickness_initial = 0.08;
    p.thickening = 0.05;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> U(-0.01, 0.01);
    for (Eigen::Index i = 0; i < s.x.rows(); ++i)
      for (int c = 0; c < 3; ++c) s.x(i, c) = 1.1 * s.X(i, c) + U(rng);
    for (Eigen::Index e = 0; e < s.growth_mask.size(); ++e)
      s.growth_mask[e] = 0.5 + 0.5 * std::sin(double(e));
    const int m = n + 1, centre = (n / 2) + m * ((n / 2) + m * (n / 2));
    s.x.row(centre) += Eigen::RowVector3d(0.2, -0.15, 0.05);
  }
  Result run(SimdPath path, int threads) const {
    ElasticBody body(s.X, s.tets, s.tet_normal, s.y, s.growth_mask, p);
    body.set_simd_path(path);
    omp_set_num_threads(threads);
    Result r;
    r.inverted = body.forces(s.x, 0.4, r.f, &r.energy);
    omp_set_num_threads(1);
    return r;
  }
};

double max_abs(const Points& a) {
  double m = 0.0;
  for (Eigen::Index i = 0; i < a.size(); ++i) m = std::max(m, std::fabs(a.data()[i]));
  return m;
}

std::vector<SimdPath> supported() {
  std::vector<SimdPath> v;
  for (SimdPath p : {SimdPath::scalar, SimdPath::avx2, SimdPath::avx512})
    if (simd_path_supported(p)) v.push_back(p);
  return v;
}

}  // namespace

TEST(SimdPath, NamesAndSelection) {
  EXPECT_STREQ(simd_path_name(SimdPath::scalar), "scalar");
  EXPECT_STREQ(simd_path_name(SimdPath::avx2), "avx2");
  EXPECT_STREQ(simd_path_name(SimdPath::avx512), "avx512");
  EXPECT_TRUE(simd_path_supported(SimdPath::scalar));
  EXPECT_TRUE(simd_path_supported(simd_path_best()));
  // avx512 code is built for x86-64-v4, which includes AVX2 + FMA.
  if (simd_path_supported(SimdPath::avx512)) {
    EXPECT_TRUE(simd_path_supported(SimdPath::avx2));
  }
  EXPECT_EQ(simd_path_from(nullptr), simd_path_best());
  EXPECT_EQ(simd_path_from(""), simd_path_best());
  EXPECT_EQ(simd_path_from("auto"), simd_path_best());
  EXPECT_EQ(simd_path_from("scalar"), SimdPath::scalar);
  EXPECT_THROW(simd_path_from("sse9"), Error);
  EXPECT_THROW(simd_path_from("AVX2"), Error);
  for (SimdPath p : {SimdPath::avx2, SimdPath::avx512}) {
    if (simd_path_supported(p))
      EXPECT_EQ(simd_path_from(simd_path_name(p)), p);
    else
      EXPECT_THROW(simd_path_from(simd_path_name(p)), Error);
  }
}

TEST(ForcePasses, EveryPathGivesTheScalarForces) {
  // 4 x 4 x 4 cubes: 384 tets (a partial last block of 8 included: 48 whole
  // blocks, so also try 5^3 = 750 tets, 93.75 blocks).
  for (int n : {4, 5}) {
    const Case k(n);
    const Result ref = k.run(SimdPath::scalar, 1);
    ASSERT_GT(ref.inverted, 0) << "the case should invert some tets";
    const double scale = max_abs(ref.f);
    ASSERT_GT(scale, 1e-6);
    for (SimdPath p : supported()) {
      const Result r = k.run(p, 1);
      EXPECT_EQ(r.inverted, ref.inverted) << simd_path_name(p);
      EXPECT_LE(max_abs(Points(r.f - ref.f)), 1e-12 * scale) << simd_path_name(p);
      EXPECT_NEAR(r.energy, ref.energy, 1e-12 * std::fabs(ref.energy)) << simd_path_name(p);
    }
  }
}

TEST(ForcePasses, EveryPathSameBytesForAnyThreadCount) {
  // 9^3 cubes, 4374 tets: above the threshold at which forces() goes
  // parallel.
  const Case k(9);
  ASSERT_GE(k.s.tets.rows(), 4096);
  for (SimdPath p : supported()) {
    const Result a = k.run(p, 1), b = k.run(p, 2);
    EXPECT_EQ(a.inverted, b.inverted);
    EXPECT_EQ(std::memcmp(a.f.data(), b.f.data(), sizeof(double) * a.f.size()), 0)
        << simd_path_name(p);
    EXPECT_EQ(std::memcmp(&a.energy, &b.energy, sizeof(double)), 0) << simd_path_name(p);
  }
}

TEST(ForcePasses, SetPathRejectsWhatTheCpuLacks) {
  const Case k(2);
  ElasticBody body(k.s.X, k.s.tets, k.s.tet_normal, k.s.y, k.s.growth_mask, k.p);
  for (SimdPath p : {SimdPath::scalar, SimdPath::avx2, SimdPath::avx512}) {
    if (simd_path_supported(p)) {
      body.set_simd_path(p);
      EXPECT_EQ(body.simd(), p);
    } else {
      EXPECT_THROW(body.set_simd_path(p), Error);
    }
  }
}
