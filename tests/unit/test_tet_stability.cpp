// tet_stability and dt_scale_bounds against closed forms.
#include <gtest/gtest.h>

#include <omp.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "model/tet_stability.hpp"
#include "support/test_shapes.hpp"

using namespace foldkit;

namespace {
// Regular tet of edge 1, positively oriented.
Points regular() {
  Points X(4, 3);
  X << 0, 0, 0, 1, 0, 0, 0.5, std::sqrt(3.0) / 2, 0, 0.5, std::sqrt(3.0) / 6, std::sqrt(2.0 / 3);
  return X;
}
Tets one() {
  Tets T(1, 4);
  T << 0, 1, 2, 3;
  return T;
}
}  // namespace

TEST(TetStability, RegularTet) {
  const TetStability s = tet_stability(regular(), one());
  const double h = std::sqrt(2.0 / 3.0);  // altitude of the unit regular tet
  EXPECT_NEAR(s.min_altitude, h, 1e-14);
  EXPECT_EQ(s.worst_tet, 0);
  EXPECT_NEAR(s.min_edge, 1.0, 1e-14);
  EXPECT_NEAR(s.min_volume, 1.0 / (6.0 * std::sqrt(2.0)), 1e-14);
  EXPECT_EQ(s.nonpositive, 0);
  // One tet: Vn = V / 4, S = V / h^2, so the nodal length is h / 2.
  EXPECT_NEAR(s.min_nodal_length, h / 2, 1e-14);
}

TEST(TetStability, FlatAndInvertedTetsHaveZeroAltitude) {
  Points X = regular();
  X(3, 2) = 0;  // apex in the base plane
  TetStability s = tet_stability(X, one());
  EXPECT_EQ(s.min_altitude, 0.0);
  EXPECT_EQ(s.nonpositive, 1);
  EXPECT_EQ(s.min_nodal_length, 0.0);
  X(3, 2) = -0.1;  // inverted
  s = tet_stability(X, one());
  EXPECT_EQ(s.min_altitude, 0.0);
  EXPECT_LT(s.min_volume, 0.0);
}

TEST(TetStability, WorstOfTwoAndBadIndex) {
  Points X(5, 3);
  X.topRows(4) = regular();
  X.row(4) << 0.5, std::sqrt(3.0) / 6, -0.01;  // thin tet below the base
  Tets T(2, 4);
  T << 0, 1, 2, 3, 0, 2, 1, 4;
  const TetStability s = tet_stability(X, T);
  EXPECT_EQ(s.worst_tet, 1);
  EXPECT_NEAR(s.min_altitude, 0.01, 1e-12);  // the apex height: its largest face is the base
  T(1, 3) = 7;
  EXPECT_THROW(tet_stability(X, T), Error);
  EXPECT_THROW(tet_stability(X, Tets(0, 4)), Error);
}

// A deformed mesh: an inverted tet is counted and otherwise ignored, so the
// thin tet beside it decides; nodes used only by the inverted tet are skipped.
TEST(TetStability, DeformedMeshSkipsInvertedTets) {
  Points X(6, 3);
  X.topRows(4) = regular();
  X.row(4) << 0.5, std::sqrt(3.0) / 6, -0.01;  // thin tet 1 below the base (altitude 0.01)
  X.row(5) << 0.5, std::sqrt(3.0) / 6, -0.5;   // tet 2 (0, 1, 2, 5) is inverted
  Tets T(3, 4);
  T << 0, 1, 2, 3, 0, 2, 1, 4, 0, 1, 2, 5;
  const TetStability all = tet_stability(X, T);
  EXPECT_EQ(all.min_altitude, 0.0);
  EXPECT_EQ(all.worst_tet, 2);
  EXPECT_EQ(all.min_nodal_length, 0.0);
  const TetStability s = tet_stability(X, T, true);
  EXPECT_EQ(s.nonpositive, 1);
  EXPECT_EQ(s.worst_tet, 1);
  EXPECT_NEAR(s.min_altitude, 0.01, 1e-12);
  EXPECT_LT(s.min_volume, 0.0);
  // The same as the mesh without tet 2 (node 5 unused).
  const TetStability two = tet_stability(X, T.topRows(2));
  EXPECT_EQ(s.min_nodal_length, two.min_nodal_length);
  EXPECT_EQ(s.worst_node, two.worst_node);
  EXPECT_GT(s.min_nodal_length, 0.0);
}

TEST(TetStability, CflDtScale) {
  ModelParams p;  // K 5, mu_white 1.167 > mu_grey 1
  // dt = 0.05 s sqrt(rho / K) a equals h / sqrt((K + 4/3 mu) / rho) at
  // s = (h / a) / (0.05 sqrt((K + 4/3 mu) / K)).
  const double want = 0.3 / (0.05 * std::sqrt((5.0 + 4.0 / 3.0 * 1.167) / 5.0));
  EXPECT_NEAR(cfl_dt_scale(0.03, 0.1, p), want, 1e-12);
  TetStability s;
  s.min_altitude = 1e-5 * 0.1;
  s.min_nodal_length = 0.2 * 0.1;
  const DtScaleBounds b = dt_scale_bounds(s, 0.1, p);
  const double altitude =
      kUnstableOverAltitudeCfl * cfl_dt_scale(0.1 * std::pow(1e-5, 0.2), 0.1, p);
  const double nodal = cfl_dt_scale(0.02, 0.1, p);
  EXPECT_NEAR(b.refuse, std::max(altitude, 6.0 * nodal), 1e-12);
  EXPECT_NEAR(b.estimate, std::min(3.0 * nodal, 0.5 * altitude), 1e-12);
}

namespace {
// A jittered box of 6 x 5 x 5 cubes (900 tets, 252 nodes; 8 copies are more
// than one chunk of the parallel form), with a few tets pressed
// flat or inverted and one NaN coordinate, so that every branch of the
// serial pass is taken.
struct BoxMesh {
  Points X;
  Tets T;
};
BoxMesh jittered_box(int copies, std::uint64_t seed = 12345) {
  const Mesh box = test_tet_box(6, 5, 5, Eigen::Vector3d::Zero(), Eigen::Vector3d(1.2, 1, 1));
  BoxMesh m;
  const Eigen::Index nv = box.points.rows(), nt = box.cells.rows();
  m.X.resize(nv * copies, 3);
  m.T.resize(nt * copies, 4);
  std::uint64_t s = seed;
  auto uniform = [&] {  // deterministic, in [-1, 1)
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(s >> 11) / 4503599627370496.0 - 1.0;
  };
  for (int c = 0; c < copies; ++c) {
    for (Eigen::Index i = 0; i < nv; ++i)
      for (int d = 0; d < 3; ++d)
        m.X(c * nv + i, d) = box.points(i, d) + c * 2.0 * (d == 0) + 0.04 * uniform();
    for (Eigen::Index t = 0; t < nt; ++t)
      for (int k = 0; k < 4; ++k) m.T(c * nt + t, k) = static_cast<int>(c * nv + box.cells(t, k));
  }
  // Invert a few tets by moving one corner through its opposite face, and
  // flatten one exactly.
  for (Eigen::Index t : {Eigen::Index(17), Eigen::Index(nt + 300), Eigen::Index(5 * nt + 2)}) {
    if (t >= m.T.rows()) continue;
    const Eigen::RowVector3d c =
        (m.X.row(m.T(t, 1)) + m.X.row(m.T(t, 2)) + m.X.row(m.T(t, 3))) / 3.0;
    m.X.row(m.T(t, 0)) = c + 0.3 * (c - m.X.row(m.T(t, 0)));
  }
  m.X.row(m.T(40, 0)) = (m.X.row(m.T(40, 1)) + m.X.row(m.T(40, 2))) / 2.0;
  return m;
}

// The serial pass as it stood before the parallel form (commit 3c6fb9a),
// kept here as the reference the library must reproduce bit for bit.
TetStability reference_pass(const Points& X, const Tets& T, bool skip_nonpositive) {
  if (T.rows() == 0) throw Error("tet stability: no tetrahedra");
  constexpr double inf = std::numeric_limits<double>::infinity();
  TetStability r;
  r.min_altitude = r.min_edge = r.min_volume = r.min_nodal_length = inf;
  std::vector<double> vn(static_cast<std::size_t>(X.rows()), 0.0),
      stiff(static_cast<std::size_t>(X.rows()), 0.0);
  std::vector<char> flat(static_cast<std::size_t>(X.rows()), 0);
  static constexpr int kFace[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};
  for (Eigen::Index t = 0; t < T.rows(); ++t) {
    Eigen::Vector3d p[4];
    for (int k = 0; k < 4; ++k) {
      const int i = T(t, k);
      if (i < 0 || i >= X.rows())
        throw Error("tet " + std::to_string(t) + ": vertex index " + std::to_string(i) +
                    " out of range");
      p[k] = X.row(i).transpose();
    }
    const double vol = (p[1] - p[0]).dot((p[2] - p[0]).cross(p[3] - p[0])) / 6.0;
    if (skip_nonpositive && !(vol > 0)) {
      ++r.nonpositive;
      r.min_volume = std::min(r.min_volume, vol);
      continue;
    }
    double area[4], amax = 0;
    for (int k = 0; k < 4; ++k) {
      const auto& f = kFace[k];  // the face opposite vertex k
      area[k] = 0.5 * (p[f[1]] - p[f[0]]).cross(p[f[2]] - p[f[0]]).norm();
      amax = std::max(amax, area[k]);
    }
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) r.min_edge = std::min(r.min_edge, (p[j] - p[i]).norm());
    // A flat or inverted tet has altitude 0 (as unstable as a flat one;
    // orientation is reported by min_volume). NaN coordinates count as worst.
    double h = amax > 0 ? 3.0 * std::max(vol, 0.0) / amax : 0.0;
    if (std::isnan(h)) h = 0.0;
    if (h < r.min_altitude) {
      r.min_altitude = h;
      r.worst_tet = t;
    }
    r.min_volume = std::min(r.min_volume, vol);
    r.nonpositive += !(vol > 0);
    for (int k = 0; k < 4; ++k) {
      const auto n = static_cast<std::size_t>(T(t, k));
      if (!(vol > 0)) {
        flat[n] = 1;
        continue;
      }
      vn[n] += vol / 4.0;
      stiff[n] += area[k] * area[k] / (9.0 * vol);  // V / h_k^2 with h_k = 3 V / area_k
    }
  }
  for (std::size_t n = 0; n < vn.size(); ++n) {
    if (!flat[n] && !(stiff[n] > 0)) continue;  // used by no tet
    const double h = flat[n] ? 0.0 : std::sqrt(vn[n] / stiff[n]);
    if (h < r.min_nodal_length || std::isnan(h)) {
      r.min_nodal_length = std::isnan(h) ? 0.0 : h;
      r.worst_node = static_cast<Eigen::Index>(n);
    }
  }
  return r;
}

void expect_same_bits(const TetStability& a, const TetStability& b) {
  EXPECT_EQ(std::memcmp(&a.min_altitude, &b.min_altitude, sizeof(double)), 0);
  EXPECT_EQ(a.worst_tet, b.worst_tet);
  EXPECT_EQ(std::memcmp(&a.min_edge, &b.min_edge, sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(&a.min_volume, &b.min_volume, sizeof(double)), 0);
  EXPECT_EQ(a.nonpositive, b.nonpositive);
  EXPECT_EQ(std::memcmp(&a.min_nodal_length, &b.min_nodal_length, sizeof(double)), 0);
  EXPECT_EQ(a.worst_node, b.worst_node);
}
}  // namespace

// tet_stability (parallel since grow computes it at every sub-stepped base
// step) gives the former serial pass's bits for 1 and 2 threads, on meshes
// with flat, inverted and NaN tets and in both modes; the figures themselves
// are pinned by the closed-form tests above.
TEST(TetStability, ParallelFormIsTheSerialPassBitForBit) {
  // Several jitters: a rounding change in one node's sums shows in the
  // minimum only when that node is the worst one.
  for (std::uint64_t seed = 1; seed <= 13; ++seed) {
    const int copies = seed == 13 ? 8 : 1;
    BoxMesh m = jittered_box(copies, seed);
    TetStabilityScratch scratch;
    for (bool with_nan : {false, true}) {
      if (with_nan) m.X(m.T(60, 2), 1) = std::nan("");
      for (bool skip : {false, true}) {
        const TetStability serial = reference_pass(m.X, m.T, skip);
        EXPECT_GT(serial.nonpositive, 0);
        for (int threads : {1, 2}) {
          omp_set_num_threads(threads);
          SCOPED_TRACE("seed " + std::to_string(seed) + ", copies " + std::to_string(copies) +
                       ", NaN " + std::to_string(with_nan) + ", skip " + std::to_string(skip) +
                       ", threads " + std::to_string(threads));
          expect_same_bits(tet_stability(m.X, m.T, scratch, skip), serial);
          expect_same_bits(tet_stability(m.X, m.T, skip), serial);
        }
      }
    }
  }
  omp_set_num_threads(1);
}
