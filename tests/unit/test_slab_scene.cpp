// Slab validation scene (lib/slab_scene) and its surface measures
// (lib/wrinkle_analysis): golden values are counts and closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "mesh/boundary.hpp"
#include "model/slab_scene.hpp"
#include "model/wrinkle_analysis.hpp"
#include "support/slab_fixture.hpp"

using namespace foldkit;

namespace {
SlabSceneParams small() {
  SlabSceneParams p = test_slab_box(7, 2, 5, 0.1, 0.01);
  p.seed = 42;
  return p;
}
}  // namespace

TEST(SlabScene, CountsAndPositiveConformingTets) {
  const SlabSceneParams p = small();
  const State s = slab_scene(p);
  EXPECT_EQ(s.X.rows(), 8 * 3 * 6);
  EXPECT_EQ(s.tets.rows(), 6 * 7 * 2 * 5);
  double total = 0;
  for (int t = 0; t < s.tets.rows(); ++t) {
    const double v = test_reference_tet_volume(s, t);
    ASSERT_GT(v, 0) << "tet " << t;
    total += v;
  }
  // Conforming (no hanging diagonals): each boundary square gives exactly 2
  // triangles.
  const Tris b = boundary_faces(s.tets);
  EXPECT_EQ(b.rows(), 4 * (7 * 2 + 7 * 5 + 2 * 5));
  // Volume: box plus the top imperfection (per column, trapezoidal in x).
  SlabSceneParams flat = p;
  flat.amplitude = 0;
  const State f = slab_scene(flat);
  double vf = 0;
  for (int t = 0; t < f.tets.rows(); ++t) vf += test_reference_tet_volume(f, t);
  EXPECT_NEAR(vf, 0.7 * 0.2 * 0.5, 1e-12);
  EXPECT_NEAR(total, vf, 0.7 * 0.2 * p.amplitude);
}

TEST(SlabScene, DistanceNormalsMasksAndFields) {
  const SlabSceneParams p = small();
  const State s = slab_scene(p);
  for (int k = 0; k <= p.nz; ++k)
    for (int j = 0; j <= p.ny; ++j)
      for (int i = 0; i <= p.nx; ++i) {
        const int v = slab_node(p, i, j, k);
        EXPECT_NEAR(s.y(v), (p.nz - k) * p.spacing, 1e-12);
        EXPECT_NEAR(s.X(v, 0), i * p.spacing, 1e-12);
        EXPECT_NEAR(s.X(v, 1), j * p.spacing, 1e-12);
        if (k < p.nz) {
          EXPECT_NEAR(s.X(v, 2), k * p.spacing, 1e-12);
        } else {
          EXPECT_LE(std::abs(s.X(v, 2) - k * p.spacing), p.amplitude);
          // Same imperfection for every y of a column (plane strain).
          EXPECT_EQ(s.X(v, 2), s.X(slab_node(p, i, 0, k), 2));
        }
        EXPECT_EQ(s.velocity_mask(v, 1), 0.0);
        EXPECT_EQ(s.velocity_mask(v, 2), k == 0 ? 0.0 : 1.0);
        EXPECT_EQ(s.velocity_mask(v, 0), (k == 0 || i == 0 || i == p.nx) ? 0.0 : 1.0);
      }
  EXPECT_EQ(s.x, s.X);
  // Plain loop: Eigen's norm() trips a GCC 12 AVX-512 false warning.
  for (Eigen::Index i = 0; i < s.v.size(); ++i) EXPECT_EQ(s.v.data()[i], 0.0);
  for (int t = 0; t < s.tets.rows(); ++t) {
    EXPECT_EQ(s.tet_normal.row(t), Eigen::RowVector3d(0, 0, 1));
    EXPECT_EQ(s.growth_mask(t), 1.0);
  }
  EXPECT_EQ(s.mesh_spacing, p.spacing);
  EXPECT_EQ(s.hemispheres, 1);
  // The imperfection is deterministic in the seed and changes with it.
  EXPECT_EQ(slab_scene(p).X, s.X);
  SlabSceneParams q = p;
  q.seed = 43;
  EXPECT_NE(slab_scene(q).X, s.X);
  q = p;
  q.growth_normal_axis = 1;
  EXPECT_EQ(slab_scene(q).tet_normal.row(0), Eigen::RowVector3d(0, 1, 0));
}

TEST(SlabScene, RejectsBadParameters) {
  SlabSceneParams p = small();
  p.nx = 0;
  EXPECT_THROW(slab_scene(p), Error);
  p = small();
  p.amplitude = 0.3 * p.spacing;
  EXPECT_THROW(slab_scene(p), Error);
  p = small();
  p.spacing = -1;
  EXPECT_THROW(slab_scene(p), Error);
}

// A prescribed cosine displacement of the top: w = A cos(n pi X / L) + c.
TEST(WrinkleMeasure, CosineProfile) {
  const SlabSceneParams p = test_slab_box(64, 1, 4, 0.05);
  State s = slab_scene(p);
  const double L = p.nx * p.spacing, A = 0.01, c = 0.003;
  const int n = 9;
  for (int v = 0; v < s.X.rows(); ++v)
    if (s.y(v) == 0) s.x(v, 2) += A * std::cos(n * std::numbers::pi * s.X(v, 0) / L) + c;
  s.params_set = true;
  s.params.alpha = 0.5;
  s.params.thickness_initial = 0.1;
  s.params.thickening = 0;
  s.t = 0.4;
  const WrinkleMeasure m = wrinkle_measure(s);
  EXPECT_EQ(m.top_nodes, p.nx + 1);
  EXPECT_NEAR(m.length, L, 1e-12);
  EXPECT_EQ(m.dominant_mode, n);
  EXPECT_NEAR(m.wavelength, 2 * L / n, 1e-12);
  EXPECT_NEAR(m.wavelength_interpolated, 2 * L / n, 1e-9);
  EXPECT_NEAR(m.dominant_coefficient, A, 1e-12);
  // Trapezoid rule integrates cos^2 exactly on the full-period uniform grid.
  EXPECT_NEAR(m.amplitude_rms, A / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(m.amplitude_half_range, A, 1e-12);
  EXPECT_NEAR(m.thickening, c, 1e-12);
  const double g = 1 + 0.5 * 0.4 / (1 + std::exp(-10.0));
  EXPECT_NEAR(m.g, g, 1e-14);
  EXPECT_NEAR(m.strain, 1 - 1 / g, 1e-14);
  EXPECT_NEAR(m.film_thickness, 0.1, 1e-15);
  // Flat profile: no bend.
  s.x = s.X;
  EXPECT_NEAR(wrinkle_measure(s).max_turn_deg, 0.0, 1e-9);
}

TEST(WrinkleMeasure, TurningAngleOfAKink) {
  const SlabSceneParams p = test_slab_box(4, 1, 1, 1);
  State s = slab_scene(p);
  // Top node at x = 2 pushed down by 1: segments at -45 and +45 degrees.
  for (int j = 0; j <= 1; ++j) s.x(slab_node(p, 2, j, 1), 2) -= 1;
  EXPECT_NEAR(wrinkle_measure(s).max_turn_deg, 90.0, 1e-9);
}

TEST(SlabScene, GradedSharpFilmAndMirrorCells) {
  SlabSceneParams p = test_sharp_film_slab(4, 5, 0.1, 4, 0.2);
  // Substrate 0.3 in ceil(0.3 / 0.1) = 3 layers, film 0.2 in 4 layers of 0.05.
  const std::vector<double> lv = slab_levels(p);
  const std::vector<double> want = {0, 0.1, 0.2, 0.3, 0.35, 0.4, 0.45, 0.5};
  ASSERT_EQ(lv.size(), want.size());
  for (std::size_t k = 0; k < lv.size(); ++k) EXPECT_NEAR(lv[k], want[k], 1e-15);
  const State s = slab_scene(p);
  EXPECT_EQ(s.tets.rows(), 6 * 4 * 1 * 7);
  EXPECT_NEAR(s.mesh_spacing, 0.05, 1e-15);
  double vol = 0, film = 0;
  for (int t = 0; t < s.tets.rows(); ++t) {
    const double v = test_reference_tet_volume(s, t);
    ASSERT_GT(v, 0) << "tet " << t;
    vol += v;
    film += v * s.growth_mask[t];
  }
  EXPECT_NEAR(vol, 0.4 * 0.1 * 0.5, 1e-14);
  EXPECT_NEAR(film, 0.4 * 0.1 * 0.2, 1e-14);  // mask 1 exactly in the film
  // Mirror cells still conform: 2 triangles per boundary square.
  EXPECT_EQ(boundary_faces(s.tets).rows(), 4 * (4 * 1 + 4 * 7 + 1 * 7));
  p.sharp_film = false;
  EXPECT_THROW(
      [] {
        SlabSceneParams q;
        q.sharp_film = true;
        slab_scene(q);
      }(),
      Error);
  p.film_thickness = 0.5;
  EXPECT_THROW(slab_scene(p), Error);
}
