// Self-contact and midplane constraint: closest points against analytic
// cases and brute-force sampling, proximity lists against brute force, force
// laws against their closed forms, momentum, determinism across threads.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <set>
#include <tuple>
#include <utility>

#include "core/error.hpp"
#include "mesh/point_triangle_distance.hpp"
#include "mesh/segment_segment_distance.hpp"
#include "mesh/spatial_hash.hpp"
#include "model/contact.hpp"
#include "support/contact_sheets.hpp"

namespace {
// A plain loop: Eigen's vectorised abs/max reductions trip a false
// -Wmaybe-uninitialized in GCC 12's AVX-512 headers.
bool all_zero(const foldkit::Points& P) {
  for (Eigen::Index i = 0; i < P.size(); ++i)
    if (P.data()[i] != 0.0) return false;
  return true;
}
}  // namespace

using namespace foldkit;
using Eigen::Vector3d;

namespace {

Vector3d row3(const Points& x, int i) {
  return x.row(i).transpose();
}

}  // namespace

// ---------------------------------------------------------------------------
// Point-triangle distance

TEST(PointTriangleDistance, AnalyticRegions) {
  const Vector3d a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  struct Case {
    Vector3d p, closest;
    double u, v, w;
  };
  const Case cases[] = {
      {{-1, -1, 2}, {0, 0, 0}, 1, 0, 0},                 // vertex a
      {{3, -1, -1}, {1, 0, 0}, 0, 1, 0},                 // vertex b
      {{-0.5, 4, 0.5}, {0, 1, 0}, 0, 0, 1},              // vertex c
      {{0.25, -2, 1}, {0.25, 0, 0}, 0.75, 0.25, 0},      // edge ab
      {{-3, 0.75, -1}, {0, 0.75, 0}, 0.25, 0, 0.75},     // edge ac
      {{1, 1, 0.3}, {0.5, 0.5, 0}, 0, 0.5, 0.5},         // edge bc
      {{0.2, 0.3, -0.7}, {0.2, 0.3, 0}, 0.5, 0.2, 0.3},  // face
  };
  for (const Case& k : cases) {
    const ClosestPoint r = point_triangle_distance(k.p, a, b, c);
    EXPECT_NEAR((r.point - k.closest).norm(), 0.0, 1e-14) << k.p.transpose();
    EXPECT_NEAR(r.u, k.u, 1e-14);
    EXPECT_NEAR(r.v, k.v, 1e-14);
    EXPECT_NEAR(r.w, k.w, 1e-14);
    EXPECT_NEAR(r.distance, (k.p - k.closest).norm(), 1e-14);
  }
}

TEST(PointTriangleDistance, MatchesBruteForceSampling) {
  std::mt19937 rng(7);
  std::normal_distribution<double> g(0.0, 1.0);
  const int n = 150;  // samples per edge
  for (int trial = 0; trial < 200; ++trial) {
    const Vector3d a(g(rng), g(rng), g(rng)), b(g(rng), g(rng), g(rng)), c(g(rng), g(rng), g(rng));
    const Vector3d p = 1.5 * Vector3d(g(rng), g(rng), g(rng));
    const ClosestPoint r = point_triangle_distance(p, a, b, c);
    ASSERT_GE(r.u, 0.0);
    ASSERT_GE(r.v, 0.0);
    ASSERT_GE(r.w, 0.0);
    ASSERT_NEAR(r.u + r.v + r.w, 1.0, 1e-12);
    ASSERT_NEAR((r.u * a + r.v * b + r.w * c - r.point).norm(), 0.0, 1e-12);
    double best = 1e300;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) {
        const Vector3d q = a + (b - a) * (double(i) / n) + (c - a) * (double(j) / n);
        best = std::min(best, (p - q).norm());
      }
    const double h = std::max({(b - a).norm(), (c - a).norm(), (c - b).norm()}) / n;
    EXPECT_LE(r.distance, best + 1e-12) << "trial " << trial;
    EXPECT_GE(r.distance, best - h) << "trial " << trial;
  }
}

TEST(PointTriangleDistance, DegenerateTrianglesStayFinite) {
  const Vector3d p(0.3, 1.0, 0.2);
  // Collinear: distance to the segment [(0,0,0), (2,0,0)].
  const ClosestPoint r = point_triangle_distance(p, {0, 0, 0}, {1, 0, 0}, {2, 0, 0});
  EXPECT_NEAR(r.distance, std::hypot(1.0, 0.2), 1e-14);
  EXPECT_NEAR(r.point.x(), 0.3, 1e-14);
  // All three vertices equal.
  const ClosestPoint s = point_triangle_distance(p, {1, 1, 1}, {1, 1, 1}, {1, 1, 1});
  EXPECT_NEAR(s.distance, (p - Vector3d(1, 1, 1)).norm(), 1e-14);
}

// ---------------------------------------------------------------------------
// Spatial hash

namespace {
// nb random boxes with corners in [0, 10]^3 and sides up to `size`, drawn
// from rng (which the caller's queries then continue).
void random_boxes(std::mt19937& rng, int nb, double size, Points& lo, Points& hi) {
  std::uniform_real_distribution<double> u(0, 10), s(0, size);
  lo.resize(nb, 3);
  hi.resize(nb, 3);
  for (int b = 0; b < nb; ++b)
    for (int k = 0; k < 3; ++k) {
      lo(b, k) = u(rng);
      hi(b, k) = lo(b, k) + s(rng);
    }
}
}  // namespace

TEST(SpatialHash, ReportsEveryOverlappingBoxOnce) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 10), s(0, 3);
  const int nb = 300;
  Points lo, hi;
  random_boxes(rng, nb, 3.0, lo, hi);
  const SpatialHash grid(lo, hi, 0.7);
  for (int q = 0; q < 200; ++q) {
    Eigen::RowVector3d qlo(u(rng) - 1, u(rng) - 1, u(rng) - 1);
    Eigen::RowVector3d qhi = qlo + Eigen::RowVector3d(s(rng), s(rng), s(rng));
    std::vector<int> got;
    grid.query(qlo, qhi, [&](int b) { got.push_back(b); });
    std::vector<int> sorted = got;
    std::sort(sorted.begin(), sorted.end());
    ASSERT_TRUE(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end()) << "duplicate";
    // Exactly the boxes that meet the query box: none that only share a cell.
    std::vector<int> want;
    for (int b = 0; b < nb; ++b)
      if ((lo.row(b).array() <= qhi.array()).all() && (hi.row(b).array() >= qlo.array()).all())
        want.push_back(b);
    EXPECT_EQ(sorted, want) << "query " << q;
  }
}

// Crowded cells (hundreds of boxes each; the selection runs in chunks of
// 64): exactly the boxes that meet the query, across the chunk borders.
TEST(SpatialHash, CrowdedCellsReportEveryMeetingBox) {
  std::mt19937 rng(8);
  Points lo, hi;
  random_boxes(rng, 700, 2.0, lo, hi);
  const SpatialHash grid(lo, hi, 6.0);
  ASSERT_GT(grid.entries() / 8, 64u);  // at most 8 cells: every cell over 64 entries on average
  const Eigen::RowVector3d qlo(1, 1, 1), qhi(9, 9, 9);
  std::vector<int> all;
  grid.query(qlo, qhi, [&](int b) { all.push_back(b); });
  std::sort(all.begin(), all.end());
  std::vector<int> want;
  for (int b = 0; b < lo.rows(); ++b)
    if ((lo.row(b).array() <= qhi.array()).all() && (hi.row(b).array() >= qlo.array()).all())
      want.push_back(b);
  ASSERT_GT(want.size(), 300u);
  EXPECT_EQ(all, want);
}

namespace {
// Every pair (a, b), a < b, of boxes that meet, by brute force; selected:
// only pairs with a selected box.
// keys: only pairs sharing no key.
std::vector<std::pair<int, int>> meeting_pairs(const Points& lo, const Points& hi,
                                               const char* selected, const int* keys) {
  std::vector<std::pair<int, int>> out;
  for (int a = 0; a < lo.rows(); ++a)
    for (int b = a + 1; b < lo.rows(); ++b) {
      if (selected && !selected[a] && !selected[b]) continue;
      if (keys && (keys[2 * a] == keys[2 * b] || keys[2 * a] == keys[2 * b + 1] ||
                   keys[2 * a + 1] == keys[2 * b] || keys[2 * a + 1] == keys[2 * b + 1]))
        continue;
      if ((lo.row(a).array() <= hi.row(b).array()).all() &&
          (lo.row(b).array() <= hi.row(a).array()).all())
        out.emplace_back(a, b);
    }
  return out;
}
}  // namespace

// The join against brute force: every meeting pair once and no other,
// with and without keys and a selection (the grid then built near the selected boxes only), on a
// dense grid, on a sparse one (one far box: 700^3 cells, mostly empty) and
// on crowded cells (over 256 boxes: the pair-by-pair path).
TEST(SpatialHash, CellPairsAreExactlyTheMeetingPairs) {
  for (const int kind : {0, 1, 2}) {
    const bool sparse = kind == 1, crowded = kind == 2;
    const double cell = crowded ? 6.0 : 0.7;
    const int nb = crowded ? 2000 : 400;
    std::mt19937 rng(9);
    Points lo, hi;
    random_boxes(rng, nb, 2.0, lo, hi);
    if (sparse) {
      lo.row(nb - 1).setConstant(490.0);
      hi.row(nb - 1).setConstant(490.5);
    }
    if (crowded) {
      ASSERT_GT(SpatialHash(lo, hi, cell).entries() / 8, 256u);  // 8 cells
    }
    std::vector<char> sel(static_cast<std::size_t>(nb));
    for (char& c : sel) c = static_cast<char>(rng() % 8 == 0);
    // Keys from a small range: about one pair in six shares one.
    std::vector<int> keys(2 * static_cast<std::size_t>(nb));
    for (int& key : keys) key = static_cast<int>(rng() % 24);
    const std::vector<const char*> selections = {nullptr, sel.data()};
    const std::vector<const int*> keyings = {nullptr, keys.data()};
    for (const char* selected : selections)
      for (const int* keyed : keyings) {
        const SpatialHash grid(lo, hi, cell, selected, keyed);
        std::vector<std::pair<int, int>> got;
        for (std::size_t k = 0; k < grid.occupied_cells(); ++k)
          grid.cell_pairs(k, selected, [&](int a, int b) { got.emplace_back(a, b); });
        const std::size_t visits = got.size();
        std::sort(got.begin(), got.end());
        EXPECT_TRUE(std::adjacent_find(got.begin(), got.end()) == got.end()) << "duplicate";
        EXPECT_EQ(got.size(), visits);
        const auto want = meeting_pairs(lo, hi, selected, keyed);
        ASSERT_GT(want.size(), 20u);
        EXPECT_EQ(got, want) << "kind " << kind << " selected " << (selected != nullptr) << " keys "
                             << (keyed != nullptr);
        // A selection keeps the grid near the selected boxes: fewer entries
        // (the crowded grid's 8 cells all hold one).
        if (selected && !crowded) {
          EXPECT_LT(grid.entries(), SpatialHash(lo, hi, cell).entries());
        }
      }
  }
}

TEST(SpatialHash, HugeSparseGridUsesWideKeys) {
  // 2000^3 cells: more keys than fit the packed 32-bit path.
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(0, 10), s(0, 0.012);
  const int nb = 400;
  Points lo(nb, 3), hi(nb, 3);
  for (int b = 0; b < nb; ++b)
    for (int k = 0; k < 3; ++k) {
      lo(b, k) = u(rng);
      hi(b, k) = lo(b, k) + s(rng);
    }
  const SpatialHash grid(lo, hi, 0.005);
  for (int q = 0; q < nb; ++q) {
    const Eigen::RowVector3d qlo = lo.row(q).array() - 0.004, qhi = lo.row(q).array() + 0.004;
    std::vector<int> got;
    grid.query(qlo, qhi, [&](int b) { got.push_back(b); });
    std::sort(got.begin(), got.end());
    EXPECT_TRUE(std::binary_search(got.begin(), got.end(), q));
    for (int b = 0; b < nb; ++b) {
      const bool overlap =
          (lo.row(b).array() <= qhi.array()).all() && (hi.row(b).array() >= qlo.array()).all();
      if (overlap) {
        EXPECT_TRUE(std::binary_search(got.begin(), got.end(), b));
      }
    }
  }
}

// ---------------------------------------------------------------------------
// Proximity lists

TEST(Contact, ListMatchesBruteForceOnRandomSoup) {
  std::mt19937 rng(11);
  const double a = 0.05;
  std::uniform_real_distribution<double> u(0, 8 * a);
  std::uniform_int_distribution<int> pick(0, 199);
  Points x(200, 3);
  for (int i = 0; i < 200; ++i) x.row(i) << u(rng), u(rng), u(rng);
  Tris f(400, 3);
  for (int t = 0; t < 400; ++t) {
    int i = pick(rng), j, k;
    do j = pick(rng);
    while (j == i);
    do k = pick(rng);
    while (k == i || k == j);
    f.row(t) << i, j, k;
  }
  Contact c(f, 200, a, 5.0, 1, 0, 0.0, Points());
  c.rebuild(x);
  std::set<std::pair<int, int>> brute;
  for (int n : c.surface_nodes())
    for (int t = 0; t < f.rows(); ++t) {
      if (f(t, 0) == n || f(t, 1) == n || f(t, 2) == n) continue;
      if (point_triangle_distance(row3(x, n), row3(x, f(t, 0)), row3(x, f(t, 1)), row3(x, f(t, 2)))
              .distance < c.hs())
        brute.emplace(n, t);
    }
  ASSERT_GT(brute.size(), 100u);
  std::vector<std::pair<int, int>> list;
  for (std::size_t q = 0; q < c.pairs(); ++q)
    list.emplace_back(c.pair_nodes()[q], c.pair_triangles()[q]);
  EXPECT_TRUE(std::is_sorted(list.begin(), list.end()));
  const std::set<std::pair<int, int>> got(list.begin(), list.end());
  EXPECT_TRUE(got == brute);
  EXPECT_EQ(list.size(), brute.size());
}

TEST(Contact, PairsExcludeTrianglesContainingTheNode) {
  // A fine grid (spacing 0.3 a): every incident triangle is within hs.
  std::vector<Vector3d> pts;
  std::vector<std::array<int, 3>> tris;
  const double a = 0.1;
  add_grid(pts, tris, 8, 8, 0.3 * a, 0, 0, 0, true);
  const Points x = to_points(pts);
  const Tris f = to_tris(tris);
  Contact c(f, x.rows(), a, 5.0, 1, 0, 0.0, Points());
  c.rebuild(x);
  ASSERT_GT(c.pairs(), 0u);
  for (std::size_t q = 0; q < c.pairs(); ++q) {
    const int n = c.pair_nodes()[q], t = c.pair_triangles()[q];
    EXPECT_TRUE(f(t, 0) != n && f(t, 1) != n && f(t, 2) != n) << n << " in " << t;
  }
}

TEST(Contact, ListCoversEveryContactWithinTheRebuildDistance) {
  TwoSheets s = two_sheets(12, 5);
  Contact c(s.faces, s.x.rows(), s.a, 5.0, 1, 0, 0.0, Points());
  c.rebuild(s.x);
  std::mt19937 rng(9);
  std::normal_distribution<double> g(0, 1);
  Points y = s.x;
  for (Eigen::Index i = 0; i < y.rows(); ++i) {
    Vector3d d(g(rng), g(rng), g(rng));
    y.row(i) += (0.999 * c.rebuild_distance() * d.normalized()).transpose();
  }
  ASSERT_FALSE(c.needs_rebuild(y));
  std::set<std::pair<int, int>> list;
  for (std::size_t q = 0; q < c.pairs(); ++q)
    list.emplace(c.pair_nodes()[q], c.pair_triangles()[q]);
  int close = 0;
  for (int n : c.surface_nodes())
    for (int t = 0; t < s.faces.rows(); ++t) {
      const auto& f = s.faces;
      if (f(t, 0) == n || f(t, 1) == n || f(t, 2) == n) continue;
      if (point_triangle_distance(row3(y, n), row3(y, f(t, 0)), row3(y, f(t, 1)), row3(y, f(t, 2)))
              .distance < c.hc()) {
        ++close;
        EXPECT_TRUE(list.count({n, t})) << n << " " << t;
      }
    }
  EXPECT_GT(close, 50);
}

TEST(Contact, NeedsRebuildAtStatedDisplacement) {
  const double a = 0.1;
  Points x(4, 3);
  x << 0, 0, 0, 1, 0, 0, 0, 1, 0, 5, 5, 5;  // node 3 is not on the surface
  Tris f(1, 3);
  f << 0, 1, 2;
  Contact c(f, 4, a, 5.0, 1, 0, 0.0, Points());
  EXPECT_TRUE(c.needs_rebuild(x));  // no anchor yet
  EXPECT_EQ(c.anchor().rows(), 0);
  c.rebuild(x);
  EXPECT_EQ(c.anchor(), x);
  const double delta = 0.5 * (0.7 * a - 0.2 * a);
  EXPECT_DOUBLE_EQ(c.rebuild_distance(), delta);
  Points y = x;
  y.row(3) += Eigen::RowVector3d(10, 0, 0);
  EXPECT_FALSE(c.needs_rebuild(y));
  y.row(1) += Eigen::RowVector3d(0.6, 0.8, 0) * (0.99 * delta);
  EXPECT_FALSE(c.needs_rebuild(y));
  y.row(1) = x.row(1) + Eigen::RowVector3d(0.6, 0.8, 0) * (1.01 * delta);
  EXPECT_TRUE(c.needs_rebuild(y));
}

// ---------------------------------------------------------------------------
// Forces

TEST(Contact, ForceLawAndDirection) {
  // Node 3 above the interior of triangle 0-1-2 at height d: force
  // kc a^2 (hc - d)/hc along +z on the node, minus that split barycentrically.
  const double a = 0.1, K = 5.0;
  Points x(6, 3);
  const double d = 0.05 * a;
  x << 0, 0, 0, a, 0, 0, 0, a, 0, 0.2 * a, 0.3 * a, d, 0.2 * a, 5 * a, 5 * a, 5 * a, 0.3 * a, 5 * a;
  Tris f(2, 3);
  f << 0, 1, 2, 3, 4, 5;
  Contact c(f, 6, a, K, 1, 0, 0.0, Points());
  c.rebuild(x);
  Points F = Points::Zero(6, 3);
  c.add_forces(x, F);
  EXPECT_EQ(c.active_pairs(x), 1u);
  const double mag = 10 * K * a * a * (0.2 * a - d) / (0.2 * a);
  EXPECT_NEAR(F(3, 0), 0.0, 1e-15);
  EXPECT_NEAR(F(3, 1), 0.0, 1e-15);
  EXPECT_NEAR(F(3, 2), mag, 1e-14 * mag);
  EXPECT_NEAR(F(0, 2), -0.5 * mag, 1e-14 * mag);
  EXPECT_NEAR(F(1, 2), -0.2 * mag, 1e-14 * mag);
  EXPECT_NEAR(F(2, 2), -0.3 * mag, 1e-14 * mag);
  // add_forces adds.
  c.add_forces(x, F);
  EXPECT_NEAR(F(3, 2), 2 * mag, 1e-14 * mag);
  // On the triangle: full force along the outward normal (+z).
  x(3, 2) = 0.0;
  F.setZero();
  c.add_forces(x, F);
  EXPECT_NEAR(F(3, 2), 10 * K * a * a, 1e-12);
  // Outside hc: nothing.
  x(3, 2) = 0.21 * a;
  F.setZero();
  c.add_forces(x, F);
  EXPECT_TRUE(all_zero(F));
  EXPECT_EQ(c.active_pairs(x), 0u);
}

TEST(Contact, FixedContactDistanceSetsTheLawAndTheSkin) {
  // hc given (model units) instead of 0.2 a: a node 0.3 a above the
  // triangle is outside the default hc and inside hc = 0.4 a, where the force
  // is kc a^2 (hc - d) / hc; the skin is max(0.7 a, 3.5 hc). The node's own
  // triangle stands upright in the plane y = 0.3 a, at least 0.42 a from
  // every vertex and edge of the lower one, so only this pair acts.
  const double a = 0.1, K = 5.0, d = 0.3 * a;
  Points x(6, 3);
  x << 0, 0, 0, a, 0, 0, 0, a, 0, 0.2 * a, 0.3 * a, d, 0.2 * a, 0.3 * a, d + 5 * a, 1.2 * a,
      0.3 * a, d + 5 * a;
  Tris f(2, 3);
  f << 0, 1, 2, 3, 4, 5;
  Contact plain(f, 6, a, K, 1, 0, 0.0, Points());
  EXPECT_DOUBLE_EQ(plain.hc(), 0.2 * a);
  EXPECT_DOUBLE_EQ(plain.hs(), 0.7 * a);
  plain.rebuild(x);
  Points F = Points::Zero(6, 3);
  plain.add_forces(x, F);
  EXPECT_TRUE(all_zero(F));
  const double hc = 0.4 * a;
  Contact wide(f, 6, a, K, 1, 0, 0.0, Points(), 10.0, hc);
  EXPECT_DOUBLE_EQ(wide.hc(), hc);
  EXPECT_DOUBLE_EQ(wide.hs(), 3.5 * hc);
  EXPECT_DOUBLE_EQ(wide.rebuild_distance(), 0.5 * (3.5 * hc - hc));
  wide.rebuild(x);
  wide.add_forces(x, F);
  EXPECT_EQ(wide.active_pairs(x), 1u);
  const double mag = 10 * K * a * a * (hc - d) / hc;
  EXPECT_NEAR(F(3, 2), mag, 1e-14 * mag);
  EXPECT_NEAR(F(0, 2), -0.5 * mag, 1e-14 * mag);
  // A smaller hc keeps the 0.7 a skin.
  Contact narrow(f, 6, a, K, 1, 0, 0.0, Points(), 10.0, 0.1 * a);
  EXPECT_DOUBLE_EQ(narrow.hs(), 0.7 * a);
  EXPECT_THROW(Contact(f, 6, a, K, 1, 0, 0.0, Points(), 10.0, -0.1 * a), Error);
  EXPECT_THROW(Contact(f, 6, a, K, 1, 0, 0.0, Points(), 10.0, std::nan("")), Error);
}

TEST(Contact, NodeDrivenIntoTriangleStopsOutsideHalfSkin) {
  // Triangle 0-1-2 at z = 0 facing +z, held fixed. Node 3 belongs to a tall
  // triangle far above and falls onto it. Symplectic Euler with the model's
  // dt; energy balance gives the stopping distance
  // d_min = hc - v0 sqrt(m hc / (kc a^2)).
  const double a = 0.02, K = 5.0, rho = 0.01;
  const double m = rho * a * a * a, dt = 0.05 * std::sqrt(rho * a * a / K);
  const double hc = 0.2 * a, kc = 10 * K;
  const double v0 = 0.3 * hc * std::sqrt(kc * a * a / (m * hc));  // reaches 0.3 hc into the skin
  Points x(6, 3);
  x << -3 * a, -3 * a, 0, 4 * a, -3 * a, 0, -3 * a, 4 * a, 0, 0.1 * a, 0.2 * a, 0.9 * a, 0.1 * a,
      0.2 * a, 8 * a, 1.1 * a, 0.2 * a, 8 * a;
  Tris f(2, 3);
  f << 0, 1, 2, 3, 5, 4;
  Contact c(f, 6, a, K, 1, 0, 0.0, Points());
  double v = -v0, zmin = 1e9;
  int rebuilds = 0;
  for (int step = 0; step < 4000; ++step) {
    if (c.needs_rebuild(x)) {
      c.rebuild(x);
      ++rebuilds;
    }
    Points F = Points::Zero(6, 3);
    c.add_forces(x, F);
    v += F(3, 2) / m * dt;
    x(3, 2) += v * dt;
    zmin = std::min(zmin, x(3, 2));
    ASSERT_GT(x(3, 2), 0.0) << "crossed the triangle at step " << step;
  }
  EXPECT_GT(rebuilds, 1);
  EXPECT_GT(v, 0.0);  // bounced
  EXPECT_GT(zmin, 0.5 * hc);
  EXPECT_NEAR(zmin, 0.7 * hc, 0.03 * hc);
}

TEST(Contact, ParallelSheetsPushedTogetherDoNotInterpenetrate) {
  // Bottom sheet fixed (faces +z); top sheet (faces -z), offset sideways so
  // nodes meet faces, edges and vertices, pushed down by a constant load and
  // an initial velocity, damped as in the model.
  const double a = 0.02, K = 5.0, rho = 0.01, gamma = 2.0;
  const double m = rho * a * a * a, dt = 0.05 * std::sqrt(rho * a * a / K);
  std::vector<Vector3d> pts;
  std::vector<std::array<int, 3>> tris;
  const int n = 7;
  add_grid(pts, tris, n, n, a, 0, 0, 0, true);
  add_grid(pts, tris, n - 2, n - 2, a, 1.3 * a, 1.2 * a, 0.4 * a, false);
  Points x = to_points(pts);
  const Tris f = to_tris(tris);
  const int nb = n * n;
  const Eigen::Index nv = x.rows();
  Contact c(f, nv, a, K, 1, 0, 0.0, Points());
  Points v = Points::Zero(nv, 3);
  const double load = 0.1 * 10 * K * a * a;  // static penetration 0.1 hc per contact
  for (Eigen::Index i = nb; i < nv; ++i) v(i, 2) = -0.5;
  for (int step = 0; step < 8000; ++step) {
    if (c.needs_rebuild(x)) c.rebuild(x);
    Points F = Points::Zero(nv, 3);
    c.add_forces(x, F);
    for (Eigen::Index i = nb; i < nv; ++i) {
      F(i, 2) -= load;
      // Only the normal motion is integrated: the sheets have no elasticity
      // of their own, so free nodes would slide off each other sideways.
      F(i, 2) -= gamma * (a * a * a) * v(i, 2);
      v(i, 2) += F(i, 2) / m * dt;
      x(i, 2) += v(i, 2) * dt;
      ASSERT_GT(x(i, 2), 0.0) << "top node " << i << " crossed at step " << step;
    }
  }
  // Settled in contact: gap below hc, above zero, nothing moving.
  for (Eigen::Index i = nb; i < nv; ++i) {
    EXPECT_GT(x(i, 2), 0.25 * c.hc());
    EXPECT_LT(x(i, 2), c.hc());
    EXPECT_LT(v.row(i).norm(), 1e-6);
  }
  // Every bottom node is still below the top surface.
  for (int i = 0; i < nb; ++i)
    for (Eigen::Index t = 2 * (n - 1) * (n - 1); t < f.rows(); ++t) {
      const ClosestPoint cp =
          point_triangle_distance(row3(x, i), row3(x, f(t, 0)), row3(x, f(t, 1)), row3(x, f(t, 2)));
      const Vector3d nrm =
          (row3(x, f(t, 1)) - row3(x, f(t, 0))).cross(row3(x, f(t, 2)) - row3(x, f(t, 0)));
      if (cp.u > 0 && cp.v > 0 && cp.w > 0) {  // node under the triangle's interior
        EXPECT_GT((row3(x, i) - cp.point).dot(nrm), 0.0) << i << " vs " << t;
      }
    }
}

TEST(Contact, MomentumIsConserved) {
  TwoSheets s = two_sheets(14, 1);
  Contact c(s.faces, s.x.rows(), s.a, 5.0, 1, 0, 0.0, Points());
  c.rebuild(s.x);
  ASSERT_GT(c.active_pairs(s.x), 100u);
  Points F = Points::Zero(s.x.rows(), 3);
  c.add_forces(s.x, F);
  const Eigen::RowVector3d sum = F.colwise().sum();
  const double scale = F.rowwise().norm().sum();
  EXPECT_LT(sum.norm(), 1e-13 * scale);
  Vector3d torque = Vector3d::Zero();
  for (Eigen::Index i = 0; i < F.rows(); ++i)
    torque += row3(s.x, static_cast<int>(i)).cross(row3(F, static_cast<int>(i)));
  EXPECT_LT(torque.norm(), 1e-13 * scale);
}

TEST(Contact, SameBytesForAnyThreadCount) {
  TwoSheets s = two_sheets(60, 2);
  auto run = [&](int threads, Contact& c) {
    omp_set_num_threads(threads);
    c.rebuild(s.x);
    Points F = Points::Constant(s.x.rows(), 3, 0.125);
    c.add_forces(s.x, F);
    return F;
  };
  Contact c1(s.faces, s.x.rows(), s.a, 5.0, 2, 0, 0.5, s.x);
  Contact c2(s.faces, s.x.rows(), s.a, 5.0, 2, 0, 0.5, s.x);
  const Points F1 = run(1, c1), F2 = run(2, c2);
  omp_set_num_threads(omp_get_num_procs());
  ASSERT_GT(c1.active_pairs(s.x), 1000u);
  EXPECT_EQ(c1.pair_nodes(), c2.pair_nodes());
  EXPECT_EQ(c1.pair_triangles(), c2.pair_triangles());
  EXPECT_EQ(0, std::memcmp(F1.data(), F2.data(), sizeof(double) * F1.size()));
}

TEST(Contact, RestartFromStoredAnchorIsExact) {
  TwoSheets s = two_sheets(20, 4);
  Contact run(s.faces, s.x.rows(), s.a, 5.0, 1, 0, 0.0, Points());
  run.rebuild(s.x);
  Points y = s.x;
  y.col(2).array() += 0.3 * run.rebuild_distance();
  ASSERT_FALSE(run.needs_rebuild(y));
  Contact restarted(s.faces, s.x.rows(), s.a, 5.0, 1, 0, 0.0, Points());
  restarted.rebuild(run.anchor());
  Points F1 = Points::Zero(y.rows(), 3), F2 = F1;
  run.add_forces(y, F1);
  restarted.add_forces(y, F2);
  EXPECT_EQ(0, std::memcmp(F1.data(), F2.data(), sizeof(double) * F1.size()));
}

// ---------------------------------------------------------------------------
// Midplane

TEST(Contact, MidplanePushesCrossedNodesBack) {
  const double a = 0.1, K = 5.0, off = 0.3, hc = 0.2 * a;
  // Three separate triangles far apart (no contact between them). Axis 1 (y).
  // Node 0: starts at y < off - a, crosses. Node 3: starts below, stays.
  // Node 6: starts within 0.5 a of the plane, crosses: not held.
  // Node 9 (fourth triangle): starts above, crosses downward.
  Points X(12, 3);
  X << 0, off - 2 * a, 0, 0, off - 3 * a, 0, 0, off - 3 * a, 1,      //
      5, off - 1.5 * a, 0, 5, off - 3 * a, 0, 5, off - 3 * a, 1,     //
      10, off - 0.4 * a, 0, 10, off - 3 * a, 0, 10, off - 3 * a, 1,  //
      15, off + 2 * a, 0, 15, off + 3 * a, 0, 15, off + 3 * a, 1;
  Tris f(4, 3);
  f << 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11;
  Points x = X;
  x(0, 1) = off + 0.1 * a;
  x(3, 1) = off - 0.2 * a;
  x(6, 1) = off + 0.1 * a;
  x(9, 1) = off - 0.05 * a;
  Contact whole(f, 12, a, K, 2, 1, off, X);
  whole.rebuild(x);
  EXPECT_EQ(whole.pairs(), 0u);
  Points F = Points::Zero(12, 3);
  whole.add_forces(x, F);
  EXPECT_NEAR(F(0, 1), -(0.1 * a) / hc * a * a * K, 1e-15);
  EXPECT_NEAR(F(9, 1), (0.05 * a) / hc * a * a * K, 1e-15);
  F(0, 1) = F(9, 1) = 0.0;
  EXPECT_TRUE(all_zero(F));  // node 3 stayed, node 6 in the band
  EXPECT_EQ(whole.midplane_crossings(x), 2u);

  Contact half(f, 12, a, K, 1, 1, off, X);
  half.rebuild(x);
  Points G = Points::Zero(12, 3);
  half.add_forces(x, G);
  EXPECT_TRUE(all_zero(G));
}

TEST(Contact, RejectsBadInput) {
  Tris f(1, 3);
  f << 0, 1, 3;
  EXPECT_THROW(Contact(f, 3, 0.1, 5.0, 1, 0, 0.0, Points()), Error);
  f << 0, 1, 2;
  EXPECT_THROW(Contact(f, 3, 0.0, 5.0, 1, 0, 0.0, Points()), Error);
  EXPECT_THROW(Contact(f, 3, 0.1, 5.0, 3, 0, 0.0, Points()), Error);
  EXPECT_THROW(Contact(f, 3, 0.1, 5.0, 2, 0, 0.0, Points()), Error);  // no reference
  Contact c(f, 3, 0.1, 5.0, 1, 0, 0.0, Points());
  Points bad = Points::Zero(2, 3);
  EXPECT_THROW(c.rebuild(bad), Error);
  Points nan = Points::Zero(3, 3);
  nan(1, 0) = std::nan("");
  EXPECT_THROW(c.rebuild(nan), Error);
}

// ---------------------------------------------------------------------------
// Rest gaps and the mass-scaled stiffness (docs/design.md
// section 4.7)

namespace {
// Triangle 0-1-2 in z = 0 facing +z; node 3 at (0.2 a, 0.3 a, z) on a far
// triangle 3-4-5. The closest point of node 3 is (0.2 a, 0.3 a, 0), weights
// (0.5, 0.2, 0.3).
Points node_over_triangle(double a, double z) {
  Points x(6, 3);
  x << 0, 0, 0, a, 0, 0, 0, a, 0, 0.2 * a, 0.3 * a, z, 0.2 * a, 5 * a, 5 * a, 5 * a, 0.3 * a, 5 * a;
  return x;
}
Tris two_triangles() {
  Tris f(2, 3);
  f << 0, 1, 2, 3, 4, 5;
  return f;
}
// Index of the pair (node 3, triangle 0) in c's lists.
std::size_t node3_pair(const Contact& c) {
  for (std::size_t q = 0; q < c.pairs(); ++q)
    if (c.pair_nodes()[q] == 3 && c.pair_triangles()[q] == 0) return q;
  ADD_FAILURE() << "no pair (3, 0)";
  return 0;
}
}  // namespace

TEST(Contact, PairCloserThanHcAtRestExertsNoForceAndResistsFurtherApproach) {
  // At rest the node is 0.5 hc above the triangle: the old law pushed it with
  // kc a^2 / 2 at step 0. With the rest gap 0.5 hc there is no force until
  // the node comes closer, then kc a^2 (0.5 hc - d) / hc.
  const double a = 0.1, K = 5.0, hc = 0.2 * a;
  const Points X = node_over_triangle(a, 0.5 * hc);
  Contact c(two_triangles(), 6, a, K, 1, 0, 0.0, X);
  c.rebuild(X);
  const std::size_t q = node3_pair(c);
  EXPECT_NEAR(c.rest_gaps()[q], 0.5 * hc, 1e-15);
  EXPECT_EQ(c.active_pairs(X), 1u);  // closer than hc ...
  EXPECT_EQ(c.loaded_pairs(X), 0u);  // ... but not loaded
  Points F = Points::Zero(6, 3);
  c.add_forces(X, F);
  EXPECT_TRUE(all_zero(F));
  // Moving away: still nothing.
  Points x = node_over_triangle(a, 0.8 * hc);
  F.setZero();
  c.add_forces(x, F);
  EXPECT_TRUE(all_zero(F));
  // Closer: the penalty counts from the rest gap.
  x = node_over_triangle(a, 0.3 * hc);
  F.setZero();
  c.add_forces(x, F);
  const double mag = 10 * K * a * a * (0.5 * hc - 0.3 * hc) / hc;
  EXPECT_NEAR(F(3, 2), mag, 1e-14 * mag);
  EXPECT_NEAR(F(0, 2), -0.5 * mag, 1e-14 * mag);
  EXPECT_EQ(c.loaded_pairs(x), 1u);
  // Without a reference the old law holds (force at rest).
  Contact old(two_triangles(), 6, a, K, 1, 0, 0.0, Points());
  old.rebuild(X);
  F.setZero();
  old.add_forces(X, F);
  EXPECT_NEAR(F(3, 2), 10 * K * a * a * 0.5, 1e-12);
}

TEST(Contact, SheetsTouchingAtRestStayStillAndNeverCrossFurtherIn) {
  // Two sheets 0.1 a apart (0.5 hc) in their stress-free reference: no force
  // at step 0; then the top sheet is pushed down by a load. Every top node
  // stops above the bottom sheet and, being held from the rest gap, stays
  // within the rest gap of where a penalty from 0.5 hc puts it.
  const double a = 0.02, K = 5.0, rho = 0.01, gamma = 2.0;
  const double m = rho * a * a * a, dt = 0.05 * std::sqrt(rho * a * a / K);
  std::vector<Vector3d> pts;
  std::vector<std::array<int, 3>> tris;
  const int n = 7;
  add_grid(pts, tris, n, n, a, 0, 0, 0, true);
  add_grid(pts, tris, n - 2, n - 2, a, 1.3 * a, 1.2 * a, 0.1 * a, false);
  const Points X = to_points(pts);
  Points x = X;
  const Tris f = to_tris(tris);
  const int nb = n * n;
  const Eigen::Index nv = x.rows();
  Contact c(f, nv, a, K, 1, 0, 0.0, X);
  c.rebuild(x);
  ASSERT_GT(c.active_pairs(x), 20u);
  Points F0 = Points::Zero(nv, 3);
  c.add_forces(x, F0);
  EXPECT_TRUE(all_zero(F0)) << "force at rest";
  Points v = Points::Zero(nv, 3);
  const double load = 0.05 * 10 * K * a * a;
  for (int step = 0; step < 6000; ++step) {
    if (c.needs_rebuild(x)) c.rebuild(x);
    Points F = Points::Zero(nv, 3);
    c.add_forces(x, F);
    for (Eigen::Index i = nb; i < nv; ++i) {
      F(i, 2) -= load + gamma * (a * a * a) * v(i, 2);
      v(i, 2) += F(i, 2) / m * dt;
      x(i, 2) += v(i, 2) * dt;
      ASSERT_GT(x(i, 2), 0.0) << "top node " << i << " crossed at step " << step;
    }
  }
  for (Eigen::Index i = nb; i < nv; ++i) {
    EXPECT_GT(x(i, 2), 0.0);
    EXPECT_LT(x(i, 2), 0.1 * a);
    EXPECT_LT(v.row(i).norm(), 1e-6);
  }
}

TEST(Contact, LightPairsGetTheReferencePairsOneStepResponse) {
  // Node 3 over the triangle at 0.5 hc (far at rest). Masses m_node and
  // m_vertex: reduced mass 1 / (1/m3 + (0.25 + 0.04 + 0.09)/m_v).
  const double a = 0.1, K = 5.0, rho = 0.01, hc = 0.2 * a;
  const double dt = 0.05 * std::sqrt(rho * a * a / K), m_ref = 0.5 * rho * a * a * a;
  const Points x = node_over_triangle(a, 0.5 * hc);
  Contact c(two_triangles(), 6, a, K, 1, 0, 0.0, node_over_triangle(a, 3 * hc));
  c.rebuild(x);
  const double full = 10 * K * a * a * 0.5;
  // Heavy pair: the full penalty.
  std::vector<double> mass(6, 10 * m_ref);
  Points F = Points::Zero(6, 3);
  c.add_forces(x, F, mass, m_ref);
  EXPECT_NEAR(F(3, 2), full, 1e-13 * full);
  // Light pair (a node of 0.002 rho a^3 as on brain_simp_red.mesh).
  mass.assign(6, 0.01 * rho * a * a * a);
  mass[3] = 0.002 * rho * a * a * a;
  const double m_pair = 1.0 / (1.0 / mass[3] + 0.38 / mass[0]);
  F.setZero();
  c.add_forces(x, F, mass, m_ref);
  EXPECT_NEAR(F(3, 2), full * m_pair / m_ref, 1e-12 * full);
  // Its one-step response k dt^2 / m_pair: 0.25 (kc 10 K, hc = 0.2 a), the
  // reference pair's, instead of 0.25 m_ref / m_pair = 67 unscaled.
  const double k = F(3, 2) / (0.5 * hc);
  EXPECT_NEAR(k * dt * dt / m_pair, 0.25, 1e-12);
  EXPECT_THROW(c.add_forces(x, F, std::vector<double>(5, 1.0), m_ref), Error);
  EXPECT_THROW(c.add_forces(x, F, mass, 0.0), Error);
  mass[3] = 0.0;
  EXPECT_THROW(c.add_forces(x, F, mass, m_ref), Error);
}

TEST(Contact, LightNodeIntegratedExplicitlyStaysBounded) {
  // The failure on real brains in miniature: a node of 0.002 rho a^3 pressed
  // 0.1 hc into its rest gap. Unscaled, omega dt = sqrt(62.5) and the
  // explicit step diverges at once; scaled, it oscillates with omega dt = 0.5
  // and never moves more than a fraction of hc per step.
  const double a = 0.1, K = 5.0, rho = 0.01, hc = 0.2 * a;
  const double dt = 0.05 * std::sqrt(rho * a * a / K), m_ref = 0.5 * rho * a * a * a;
  const Points X = node_over_triangle(a, 0.5 * hc);
  std::vector<double> mass(6, 1e6);  // triangle held still
  mass[3] = 0.002 * rho * a * a * a;
  auto run = [&](bool scaled) {
    Contact c(two_triangles(), 6, a, K, 1, 0, 0.0, X);
    c.rebuild(X);
    Points x = node_over_triangle(a, 0.4 * hc);
    double v = 0.0, max_step = 0.0;
    for (int step = 0; step < 200; ++step) {
      Points F = Points::Zero(6, 3);
      if (scaled)
        c.add_forces(x, F, mass, m_ref);
      else
        c.add_forces(x, F);
      v += F(3, 2) / mass[3] * dt;
      x(3, 2) += v * dt;
      max_step = std::max(max_step, std::abs(v * dt));
      if (!(max_step < 100 * hc)) break;
    }
    return max_step;
  };
  EXPECT_LT(run(true), 0.1 * hc);
  EXPECT_GT(run(false), hc);
}

TEST(Contact, RestDataAndMassScaledForcesAreSameBytesForAnyThreadCountAndRestart) {
  const MassedSheets s = massed_sheets(60, 5);
  Points y = s.x;
  y.col(2).array() -= 0.02 * s.a;  // pressed 0.1 hc into the rest gaps
  auto run = [&](int threads, const Points& anchor) {
    return massed_sheet_forces(s, y, threads, anchor, [](const Contact& c, const Points& F) {
      return std::make_pair(c.rest_gaps(), F);
    });
  };
  const auto [g1, F1] = run(1, s.x);
  const auto [g2, F2] = run(2, s.x);
  omp_set_num_threads(omp_get_num_procs());
  ASSERT_GT(g1.size(), 1000u);
  EXPECT_LT(*std::min_element(g1.begin(), g1.end()), 0.2 * s.a);  // rest gaps in use
  EXPECT_EQ(g1, g2);
  EXPECT_EQ(0, std::memcmp(F1.data(), F2.data(), sizeof(double) * F1.size()));
  EXPECT_FALSE(all_zero(F1 - Points::Constant(s.x.rows(), 3, 0.125)));
  // A restart rebuilds at the stored anchor and recomputes the rest data from
  // the reference: same bytes.
  Contact first = sheet_contact(s);
  first.rebuild(s.x);
  Contact restarted = sheet_contact(s);
  restarted.rebuild(first.anchor());
  EXPECT_EQ(first.rest_gaps(), restarted.rest_gaps());
}

// ---------------------------------------------------------------------------
// Segment-segment distance and edge-edge pairs (docs/design.md section 4.7)

TEST(SegmentSegmentDistance, AnalyticCases) {
  struct Case {
    Vector3d a, b, c, d;
    double s, t, distance;
  };
  const Case cases[] = {
      // Perpendicular, crossing above each other's interiors at height 0.3.
      {{-1, 0, 0.3}, {3, 0, 0.3}, {0, -2, 0}, {0, 2, 0}, 0.25, 0.5, 0.3},
      // Perpendicular, the first ends before the second's line: endpoint a.
      {{1, 0, 0}, {3, 0, 0}, {0, -2, 0}, {0, 2, 0}, 0.0, 0.5, 1.0},
      // Skew, the second clamped at its end d.
      {{-1, 0, 1}, {1, 0, 1}, {0, 3, 0}, {0, 1, 0}, 0.5, 1.0, std::sqrt(2.0)},
      // Parallel and overlapping: s = 0 (first start), t its projection.
      {{0, 0, 0}, {2, 0, 0}, {-1, 0.5, 0}, {3, 0.5, 0}, 0.0, 0.25, 0.5},
      // Parallel, disjoint along the line: end b against start c.
      {{0, 0, 0}, {1, 0, 0}, {3, 0, 0}, {4, 0, 0}, 1.0, 0.0, 2.0},
      // Point against segment, both ways.
      {{0.5, 1, 0}, {0.5, 1, 0}, {0, 0, 0}, {2, 0, 0}, 0.0, 0.25, 1.0},
      {{0, 0, 0}, {2, 0, 0}, {1.5, -2, 0}, {1.5, -2, 0}, 0.75, 0.0, 2.0},
  };
  for (const Case& k : cases) {
    const SegmentClosest r = segment_segment_distance(k.a, k.b, k.c, k.d);
    EXPECT_NEAR(r.s, k.s, 1e-14) << k.a.transpose() << " " << k.c.transpose();
    EXPECT_NEAR(r.t, k.t, 1e-14);
    EXPECT_NEAR(r.distance, k.distance, 1e-14);
    EXPECT_NEAR((r.p1 - (k.a + k.s * (k.b - k.a))).norm(), 0.0, 1e-14);
    EXPECT_NEAR((r.p2 - (k.c + k.t * (k.d - k.c))).norm(), 0.0, 1e-14);
  }
}

TEST(SegmentSegmentDistance, MatchesBruteForceSampling) {
  std::mt19937 rng(11);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const Vector3d a(g(rng), g(rng), g(rng)), b(g(rng), g(rng), g(rng)), c(g(rng), g(rng), g(rng)),
        d(g(rng), g(rng), g(rng));
    const SegmentClosest r = segment_segment_distance(a, b, c, d);
    double best = 1e9;
    const int n = 400;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j) {
        const double s = double(i) / n, t = double(j) / n;
        best = std::min(best, ((a + s * (b - a)) - (c + t * (d - c))).norm());
      }
    EXPECT_LE(r.distance, best + 1e-12) << trial;
    EXPECT_GT(r.distance, best - 2e-2) << trial;  // grid step 1/400 of segments ~2 long
  }
}

namespace {
// Two large triangles whose edges cross like two ridges, far from each
// other's vertices: triangle 0-1-2 is vertical in the plane y = 0 with its
// lower edge 0-1 along x at height z; triangle 3-4-5 is vertical in x = 0
// with its upper edge 3-4 along y at height 0. Every vertex is at least L
// from the other triangle, so no node-triangle pair ever sees the edges
// meet. Outward normals: 0-1-2 faces -y, 3-4-5 faces +x (their sides do not
// matter to the edge pair).
Points crossing_ridges(double L, double z) {
  Points x(6, 3);
  x << -L, 0, z, 3 * L, 0, z, 0, 0, z + L, 0, -L, 0, 0, 3 * L, 0, 0, 0, -L;
  return x;
}
}  // namespace

TEST(Contact, EdgePairForceLawOnCrossingRidges) {
  // Edges 0-1 and 3-4 cross at (0, 0) a distance d apart: closest points at
  // s = 0.25 and t = 0.25; force kc a^2 (0.5 hc - d)/hc along +z on edge
  // 0-1 (the edge pairs' contact distance is 0.5 hc), split 0.75 / 0.25, and
  // the opposite on edge 3-4.
  const double a = 0.1, K = 5.0, L = 2 * a, hc = 0.2 * a, d = 0.3 * hc;
  const Points x = crossing_ridges(L, d);
  Contact c(two_triangles(), 6, a, K, 1, 0, 0.0, Points());
  c.rebuild(x);
  EXPECT_EQ(c.active_pairs(x), 0u);  // no node-triangle pair is close
  ASSERT_EQ(c.surface_edges().rows(), 6);
  EXPECT_EQ(c.loaded_edge_pairs(x), 1u);
  Points F = Points::Zero(6, 3);
  c.add_forces(x, F);
  const double mag = 10 * K * a * a * (0.5 * hc - d) / hc;
  EXPECT_NEAR(F(0, 2), 0.75 * mag, 1e-13 * mag);
  EXPECT_NEAR(F(1, 2), 0.25 * mag, 1e-13 * mag);
  EXPECT_NEAR(F(3, 2), -0.75 * mag, 1e-13 * mag);
  EXPECT_NEAR(F(4, 2), -0.25 * mag, 1e-13 * mag);
  EXPECT_NEAR(F.col(0).norm() + F.col(1).norm(), 0.0, 1e-13 * mag);
  EXPECT_NEAR(F(2, 2), 0.0, 1e-15);
  EXPECT_NEAR(F(5, 2), 0.0, 1e-15);
  // Mass-scaled: reduced mass 1 / sum(weight^2 / m) = m / (2 (0.75^2 + 0.25^2))
  // = 0.8 m with every node of mass m = 0.25 m_ref: stiffness times 0.2.
  const double m_ref = 0.5 * 0.01 * a * a * a;
  const std::vector<double> mass(6, 0.25 * m_ref);
  Points Fm = Points::Zero(6, 3);
  c.add_forces(x, Fm, mass, m_ref);
  EXPECT_NEAR(Fm(0, 2), 0.2 * 0.75 * mag, 1e-13 * mag);
  // Beyond 0.5 hc: nothing.
  const Points far = crossing_ridges(L, 0.51 * hc);
  Points F0 = Points::Zero(6, 3);
  c.add_forces(far, F0);
  EXPECT_TRUE(all_zero(F0));
  // Closer than 0.5 hc at rest (a fine patch of one sheet): no edge pair,
  // however close the edges come.
  const Points X = crossing_ridges(L, 0.25 * hc);
  Contact r(two_triangles(), 6, a, K, 1, 0, 0.0, X);
  r.rebuild(X);
  EXPECT_EQ(r.edge_pairs(), 0u);
  Points Fr = Points::Zero(6, 3);
  r.add_forces(crossing_ridges(L, 0.1 * hc), Fr);
  EXPECT_TRUE(all_zero(Fr));
  // Farther than 0.5 hc at rest: listed and loaded as without a reference.
  const Points X2 = crossing_ridges(L, 0.6 * hc);
  Contact r2(two_triangles(), 6, a, K, 1, 0, 0.0, X2);
  r2.rebuild(x);
  EXPECT_EQ(r2.loaded_edge_pairs(x), 1u);
  // Near-parallel edges fade out: edge 3-4 turned 10 degrees away from
  // edge 0-1 (sin^2 = 0.0302), the force is 0.302 of the crossing one.
  Points xp = crossing_ridges(L, d);
  const double th = 10.0 * M_PI / 180.0;
  xp.row(3) << -L * std::cos(th), -L * std::sin(th), 0;
  xp.row(4) << 3 * L * std::cos(th), 3 * L * std::sin(th), 0;
  xp.row(5) << 0, 0, -L;
  Contact p(two_triangles(), 6, a, K, 1, 0, 0.0, Points());
  p.rebuild(xp);
  Points Fp = Points::Zero(6, 3);
  p.add_forces(xp, Fp);
  const double sin2 = std::sin(th) * std::sin(th);
  EXPECT_NEAR(Fp(0, 2) + Fp(1, 2), sin2 / kEdgeParallelSin2 * mag, 1e-12 * mag);
}

TEST(Contact, EdgePairsSkipAdjacentEdgesAndMatchBruteForce) {
  TwoSheets s = two_sheets(12, 3);
  Contact c(s.faces, s.x.rows(), s.a, 5.0, 1, 0, 0.0, Points());
  c.rebuild(s.x);
  const Edges& E = c.surface_edges();
  std::set<std::pair<int, int>> want;
  for (int i = 0; i < E.rows(); ++i)
    for (int e = i + 1; e < E.rows(); ++e) {
      if (E(i, 0) == E(e, 0) || E(i, 0) == E(e, 1) || E(i, 1) == E(e, 0) || E(i, 1) == E(e, 1))
        continue;
      if (segment_segment_distance(row3(s.x, E(i, 0)), row3(s.x, E(i, 1)), row3(s.x, E(e, 0)),
                                   row3(s.x, E(e, 1)))
              .distance < c.edge_list_radius())
        want.insert({i, e});
    }
  std::set<std::pair<int, int>> got;
  for (std::size_t q = 0; q < c.edge_pairs(); ++q)
    got.insert({c.edge_pair_first()[q], c.edge_pair_second()[q]});
  ASSERT_GT(want.size(), 500u);
  EXPECT_EQ(got, want);
  EXPECT_EQ(got.size(), c.edge_pairs());  // no duplicates
  // Listed in order.
  for (std::size_t q = 1; q < c.edge_pairs(); ++q)
    EXPECT_LT(std::make_pair(c.edge_pair_first()[q - 1], c.edge_pair_second()[q - 1]),
              std::make_pair(c.edge_pair_first()[q], c.edge_pair_second()[q]));
}

TEST(Contact, CrossingRidgesPushedTogetherStopAtTheEdgePair) {
  // The brain_simp_red failure in miniature (docs/design.md section 4.7):
  // two surfaces whose triangles are many hc wide meet edge on edge, so no
  // node comes within hc of a triangle. Ridge 0-1-2 is pushed down onto the
  // fixed ridge 3-4-5 by a constant load, as a rigid body along z (damped as
  // in the model). Node-triangle contact alone lets it pass through; the
  // edge pair stops it at the static penetration load / k short of hc.
  const double a = 0.02, K = 5.0, rho = 0.01, hc = 0.2 * a, L = 3 * a;
  const double m = rho * a * a * a, dt = 0.05 * std::sqrt(rho * a * a / K);
  const double k = 10 * K * a * a / hc, load = 0.1 * k * hc;  // 0.1 hc static penetration
  Points x = crossing_ridges(L, 0.7 * hc);
  Contact c(two_triangles(), 6, a, K, 1, 0, 0.0, x);
  std::vector<double> mass(6, 1e6);  // ridge 3-4-5 held
  for (int i = 0; i < 3; ++i) mass[static_cast<std::size_t>(i)] = m;
  // Half the critical damping of the rigid ridge on the pair's spring.
  const double damp = std::sqrt(k * 3 * m);
  double v = 0.0, zmin = 1e9;
  for (int step = 0; step < 6000; ++step) {
    if (c.needs_rebuild(x)) c.rebuild(x);
    ASSERT_EQ(c.active_pairs(x), 0u) << "a node-triangle pair sees the ridges at step " << step;
    Points F = Points::Zero(6, 3);
    c.add_forces(x, F, mass, 0.5 * m);  // reduced mass 1.6 m: not scaled
    const double fz = F(0, 2) + F(1, 2) + F(2, 2) - load - damp * v;
    v += fz / (3 * m) * dt;
    for (int i = 0; i < 3; ++i) x(i, 2) += v * dt;
    zmin = std::min(zmin, x(0, 2));
    ASSERT_GT(x(0, 2), 0.0) << "edge 0-1 passed through edge 3-4 at step " << step;
  }
  EXPECT_NEAR(x(0, 2), 0.4 * hc, 1e-6 * hc);  // settled: k (0.5 hc - z) = load
  EXPECT_GT(zmin, 0.1 * hc);
}

TEST(Contact, EdgePairForcesAreSameBytesForAnyThreadCountAndRestart) {
  const MassedSheets s = massed_sheets(60, 9);
  Points y = s.x;
  y.col(2).array() *= 0.4;  // gap 0.06 a = 0.3 hc: edge pairs loaded
  auto run = [&](int threads, const Points& anchor) {
    return massed_sheet_forces(s, y, threads, anchor, [&y](const Contact& c, const Points& F) {
      return std::make_tuple(c.edge_pair_first(), c.edge_pair_second(), F, c.loaded_edge_pairs(y));
    });
  };
  const auto [a1, b1, F1, n1] = run(1, s.x);
  const auto [a2, b2, F2, n2] = run(2, s.x);
  omp_set_num_threads(omp_get_num_procs());
  EXPECT_GT(n1, 1000u);
  EXPECT_EQ(n1, n2);
  EXPECT_EQ(a1, a2);
  EXPECT_EQ(b1, b2);
  EXPECT_EQ(0, std::memcmp(F1.data(), F2.data(), sizeof(double) * F1.size()));
  // Rebuilt at the same anchor after a restart: the same lists.
  const auto [a3, b3, F3, n3] = run(1, s.x);
  EXPECT_EQ(a1, a3);
  EXPECT_EQ(0, std::memcmp(F1.data(), F3.data(), sizeof(double) * F1.size()));
}

// Largest |entry| (a plain loop: Eigen's AVX-512 reduction trips GCC 12's
// -Wmaybe-uninitialized).
static double max_abs(const Points& m) {
  double r = 0.0;
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index k = 0; k < m.cols(); ++k) r = std::max(r, std::abs(m(i, k)));
  return r;
}

// add_forces skips the pairs that cannot have come within their contact
// distance since the anchor (docs/design.md section 4.7); a contact rebuilt
// at the current positions evaluates every pair afresh. Lists are sorted by
// pair in both, so the active pairs are summed in the same order and the
// forces must be the same bytes, with and without the mass scaling.
TEST(Contact, SkippedPairsChangeNoForceAgainstAFreshRebuild) {
  const MassedSheets s = massed_sheets(14, 11u);
  const Eigen::Index n_lower = 14 * 14;
  // Anchor and reference: the upper sheet 0.3 a higher (gap about 0.45 a:
  // listed, nothing closer than hc).
  Points apart = s.x;
  for (Eigen::Index i = n_lower; i < s.x.rows(); ++i) apart(i, 2) += 0.3 * s.a;
  // Now: the sheets as made (gap about 0.15 a), half the upper sheet pressed
  // 0.08 a further down, every node jittered, so nodes moved by different
  // amounts and both kinds of pair act.
  Points y = s.x;
  std::mt19937 rng(5u);
  std::uniform_real_distribution<double> u(-0.02, 0.02);
  for (Eigen::Index i = 0; i < y.rows(); ++i) {
    for (int k = 0; k < 3; ++k) y(i, k) += s.a * u(rng);
    if (i >= n_lower && y(i, 0) < 7 * s.a) y(i, 2) -= 0.08 * s.a;
  }
  Contact anchored(s.faces, s.x.rows(), s.a, 5.0, 1, 0, 0.0, apart);
  anchored.rebuild(apart);
  Contact fresh(s.faces, s.x.rows(), s.a, 5.0, 1, 0, 0.0, apart);
  fresh.rebuild(y);
  ASSERT_GT(anchored.loaded_pairs(y), 20u);
  ASSERT_GT(anchored.loaded_edge_pairs(y), 5u);
  Points f1 = Points::Zero(y.rows(), 3), f2 = Points::Zero(y.rows(), 3);
  anchored.add_forces(y, f1);
  fresh.add_forces(y, f2);
  EXPECT_GT(max_abs(f1), 0.0);
  EXPECT_TRUE(f1 == f2) << "largest difference " << max_abs(f1 - f2);
  Points g1 = Points::Zero(y.rows(), 3), g2 = Points::Zero(y.rows(), 3);
  anchored.add_forces(y, g1, s.mass, s.m_ref);
  fresh.add_forces(y, g2, s.mass, s.m_ref);
  EXPECT_TRUE(g1 == g2) << "largest difference " << max_abs(g1 - g2);
  // Called again at the anchor itself (no movement), nothing acts.
  Points h = Points::Zero(y.rows(), 3);
  anchored.add_forces(apart, h);
  EXPECT_EQ(max_abs(h), 0.0);
}

// update() re-anchors only the nodes that moved and re-lists their pairs:
// along a walk in which a few nodes travel far and the rest creep (as in a
// folding brain), its lists must be those of a full rebuild at its anchors
// after every update, and its forces those of a contact rebuilt in full at
// every trigger (the skin argument), to the bit, for 1 and 2 threads.
namespace {
// The lists c must hold at its anchors, by brute force over every
// node-triangle and edge-edge pair (independent of the grids and of the
// relisting code that rebuild() and update() share): node-triangle pairs
// closer than hs, edge pairs closer than the list radius that share no
// vertex and are not closer than the edge gap in the reference X.
void expect_brute_force_lists(const Contact& c, const Tris& f, const Points& X, int at) {
  const Points& y = c.anchor();
  std::set<std::pair<int, int>> want, got;
  for (int n : c.surface_nodes())
    for (int t = 0; t < f.rows(); ++t) {
      if (f(t, 0) == n || f(t, 1) == n || f(t, 2) == n) continue;
      if (point_triangle_distance(row3(y, n), row3(y, f(t, 0)), row3(y, f(t, 1)), row3(y, f(t, 2)))
              .distance < c.hs())
        want.emplace(n, t);
    }
  for (std::size_t q = 0; q < c.pairs(); ++q) got.emplace(c.pair_nodes()[q], c.pair_triangles()[q]);
  EXPECT_EQ(got, want) << "node-triangle pairs at update " << at;
  const Edges& E = c.surface_edges();
  auto dist = [&](const Points& p, int i, int e) {
    return segment_segment_distance(row3(p, E(i, 0)), row3(p, E(i, 1)), row3(p, E(e, 0)),
                                    row3(p, E(e, 1)))
        .distance;
  };
  want.clear();
  got.clear();
  for (int i = 0; i < E.rows(); ++i)
    for (int e = i + 1; e < E.rows(); ++e) {
      if (E(i, 0) == E(e, 0) || E(i, 0) == E(e, 1) || E(i, 1) == E(e, 0) || E(i, 1) == E(e, 1))
        continue;
      if (dist(y, i, e) < c.edge_list_radius() && !(dist(X, i, e) < c.edge_gap()))
        want.emplace(i, e);
    }
  for (std::size_t q = 0; q < c.edge_pairs(); ++q)
    got.emplace(c.edge_pair_first()[q], c.edge_pair_second()[q]);
  EXPECT_EQ(got, want) << "edge pairs at update " << at;
}
}  // namespace

TEST(Contact, UpdateListsWhatAFullRebuildAtItsAnchorsLists) {
  const TwoSheets s = two_sheets(16, 11);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    Contact partial = sheet_contact(s), full = sheet_contact(s);
    Points x = s.x;
    const Eigen::Index nv = x.rows();
    const double step = 0.02 * partial.rebuild_distance();
    std::size_t partial_updates = 0;
    for (int k = 0; k < 200; ++k) {
      // Every 16th node fast, the rest creeping, and all of them at once
      // twice (a full rebuild inside update).
      const bool all_fast = k == 80 || k == 150;
      for (Eigen::Index i = 0; i < nv; ++i) {
        const double speed = all_fast ? 40.0 : (i % 16 == 0 ? 8.0 : 0.05);
        for (int d = 0; d < 3; ++d) x(i, d) += speed * step * u(rng);
      }
      if (partial.needs_rebuild(x)) {
        const std::size_t before = partial.rebuilds();
        partial.update(x);
        if (partial.rebuilds() == before) ++partial_updates;
        Contact fresh = sheet_contact(s);
        fresh.rebuild(partial.anchor());
        ASSERT_EQ(partial.pair_nodes(), fresh.pair_nodes()) << "update " << k;
        ASSERT_EQ(partial.pair_triangles(), fresh.pair_triangles()) << "update " << k;
        ASSERT_EQ(partial.rest_gaps(), fresh.rest_gaps()) << "update " << k;
        ASSERT_EQ(partial.edge_pair_first(), fresh.edge_pair_first()) << "update " << k;
        ASSERT_EQ(partial.edge_pair_second(), fresh.edge_pair_second()) << "update " << k;
        if (threads == 1 && partial_updates % 4 == 1)
          expect_brute_force_lists(partial, s.faces, s.x, k);
      }
      if (full.needs_rebuild(x)) full.rebuild(x);
      Points F1 = Points::Zero(nv, 3), F2 = F1;
      partial.add_forces(x, F1);
      full.add_forces(x, F2);
      ASSERT_EQ(0, std::memcmp(F1.data(), F2.data(), sizeof(double) * F1.size())) << "step " << k;
    }
    // Both paths taken: partial updates that re-anchored a part of the
    // nodes, and the full rebuild when most of them moved.
    EXPECT_GT(partial_updates, 5u);
    EXPECT_GE(partial.rebuilds(), 3u);  // the first anchor and the all-fast steps
    EXPECT_LT(partial.reanchored_nodes(),
              (partial.rebuilds() + partial.updates()) * partial.surface_nodes().size() / 2);
    EXPECT_GT(partial.active_pairs(x), 100u);
  }
  omp_set_num_threads(omp_get_num_procs());
}

// step_forces (grow's call) is the check, the update and the mass-scaled
// forces called one by one, to the bit: on sheets of more than 32768
// surface nodes (so the movement pass runs in parallel on two threads),
// along a walk with velocities that triggers partial updates and a full
// rebuild, for 1 and 2 threads.
TEST(Contact, StepForcesIsTheCheckTheUpdateAndTheForces) {
  const MassedSheets s = massed_sheets(130, 9u);
  ASSERT_GT(s.x.rows(), 32768);
  std::vector<Points> first;
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    Contact stepped = sheet_contact(s), apart = sheet_contact(s);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Points x = s.x, v = Points::Zero(x.rows(), 3);
    const double step = 0.05 * stepped.rebuild_distance();
    std::vector<Points> forces;
    for (int k = 0; k < 12; ++k) {
      const bool all_fast = k == 8;
      for (Eigen::Index i = 0; i < x.rows(); ++i) {
        const double speed = all_fast ? 30.0 : (i % 16 == 0 ? 6.0 : 0.05);
        for (int d = 0; d < 3; ++d) v(i, d) = speed * step * u(rng);
      }
      x += v;
      Points F1 = Points::Zero(x.rows(), 3), F2 = F1;
      stepped.step_forces(x, &v, F1, s.mass, s.m_ref);
      if (apart.anchor().rows() == 0 || apart.needs_rebuild(x)) apart.update(x, &v);
      apart.add_forces(x, F2, s.mass, s.m_ref);
      ASSERT_EQ(0, std::memcmp(F1.data(), F2.data(), sizeof(double) * F1.size())) << "step " << k;
      ASSERT_TRUE(stepped.anchor() == apart.anchor()) << "step " << k;
      forces.push_back(F1);
    }
    EXPECT_EQ(stepped.updates(), apart.updates());
    EXPECT_EQ(stepped.rebuilds(), apart.rebuilds());
    EXPECT_GE(stepped.updates(), 2u);
    EXPECT_GE(stepped.rebuilds(), 2u);  // the first anchor and the all-fast step
    EXPECT_GT(max_abs(forces.back()), 0.0);
    if (threads == 1)
      first = forces;
    else
      for (std::size_t k = 0; k < forces.size(); ++k)
        EXPECT_TRUE(forces[k] == first[k]) << "step " << k << ": 2 threads differ from 1";
  }
  omp_set_num_threads(omp_get_num_procs());
}

// update(x, v) anchors a moved node whose velocity follows its movement
// since its last anchor (within 26 degrees) ahead of it along that movement
// (at most 0.75 reanchor_distance()): a sheet sliding steadily is then due for a new list
// every 1.375 rebuild distances of travel instead of every one, while every
// node stays within reanchor_distance() of its anchor and the forces stay
// those of a contact rebuilt at the current positions, to the bit. Nodes on
// a random walk (velocity = their last step) are seldom led, so they are
// re-anchored hardly more often than without velocities (3986 against
// 3801; 4392 with a 60-degree gate).
TEST(Contact, UpdateAnchorsAheadAlongTheMotion) {
  const TwoSheets s = two_sheets(16, 7);
  const Eigen::Index nv = s.x.rows(), upper = 16 * 16;
  Contact c = sheet_contact(s);
  const double delta = c.rebuild_distance(), speed = 0.05 * delta;  // travel per step
  Points x = s.x, v = Points::Zero(nv, 3);
  for (Eigen::Index i = upper; i < nv; ++i) v(i, 0) = speed;
  std::vector<int> due;  // steps at which the lists were updated
  for (int k = 0; k < 240; ++k) {
    x += v;
    if (c.needs_rebuild(x)) {
      c.update(x, &v);
      due.push_back(k);
      ASSERT_FALSE(c.needs_rebuild(x)) << "step " << k;
      for (int n : c.surface_nodes())
        ASSERT_LE((x.row(n) - c.anchor().row(n)).norm(), c.reanchor_distance() * (1 + 1e-12))
            << "node " << n << ", step " << k;
    }
    Contact fresh = sheet_contact(s);
    fresh.rebuild(x);
    Points F1 = Points::Zero(nv, 3), F2 = F1;
    c.add_forces(x, F1);
    fresh.add_forces(x, F2);
    ASSERT_EQ(0, std::memcmp(F1.data(), F2.data(), sizeof(double) * F1.size())) << "step " << k;
  }
  ASSERT_GE(due.size(), 4u);
  // Anchored at x, the sheet would be due every delta / v = 20 steps;
  // anchored 0.375 delta ahead, every 1.375 delta / v = 27.5.
  for (std::size_t q = 2; q < due.size(); ++q) EXPECT_GE(due[q] - due[q - 1], 27) << "update " << q;
  EXPECT_GT(c.active_pairs(x), 50u);

  // A random walk: every 8th node fast, the rest creeping; the same walk
  // with and without its velocities.
  std::size_t reanchored[2];
  for (int with_v : {0, 1}) {
    Contact w = sheet_contact(s);
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Points y = s.x, step = Points::Zero(nv, 3);
    for (int k = 0; k < 300; ++k) {
      for (Eigen::Index i = 0; i < nv; ++i)
        for (int d = 0; d < 3; ++d) step(i, d) = (i % 8 == 0 ? 0.3 : 0.01) * delta * u(rng);
      y += step;
      if (w.needs_rebuild(y)) w.update(y, with_v ? &step : nullptr);
      ASSERT_FALSE(w.needs_rebuild(y));
    }
    reanchored[with_v] = w.reanchored_nodes();
  }
  EXPECT_LE(reanchored[1], reanchored[0] * 11 / 10)
      << "led " << reanchored[1] << " against " << reanchored[0];
}
