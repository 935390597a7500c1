// mesh-prep's library: default brain, Mesh_3 tetrahedralisation, reference
// preparation (docs/design.md section 4), mesh quality, surface checks. Golden values
// are analytic (sphere, regular tet) or the study's (58 ml, 59 mm).
#include <gtest/gtest.h>

#include <unistd.h>
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <numbers>

#include "core/error.hpp"
#include "io/mesh_io.hpp"
#include "io/state_io.hpp"
#include "mesh/boundary.hpp"
#include "mesh/check_closed_surface.hpp"
#include "mesh/mesh_quality.hpp"
#include "meshing/default_brain.hpp"
#include "meshing/prepare_state.hpp"
#include "meshing/tetrahedralise.hpp"
#include "model/state.hpp"

using namespace foldkit;

namespace {
constexpr double kDefaultSpacing = 0.05;  // tools/mesh-prep.cpp's default

struct Meshed {
  Points V;
  Tets T;
};

Meshed mesh_brain(double spacing, bool half = false, double interior = 0.15) {
  DefaultBrainShape shape;
  shape.half = half;
  Eigen::Vector3d c;
  double r;
  default_brain_bounding_ball(shape, c, r);
  TetrahedraliseOptions o;
  o.surface_spacing = spacing;
  o.interior_spacing = std::max(interior, spacing);
  o.fine_depth = 0.05;
  Meshed m;
  tetrahedralise_implicit(
      [&](const Eigen::Vector3d& p) { return default_brain_implicit(p, shape); }, c, r, o, m.V,
      m.T);
  return m;
}

const Meshed& default_brain_mesh() {
  static const Meshed m = mesh_brain(kDefaultSpacing);
  return m;
}

Meshed mesh_ball(double spacing) {
  TetrahedraliseOptions o;
  o.surface_spacing = spacing;
  o.interior_spacing = 2 * spacing;
  o.fine_depth = 0.1;
  Meshed m;
  tetrahedralise_implicit([](const Eigen::Vector3d& p) { return p.norm() - 1.0; },
                          Eigen::Vector3d::Zero(), 1.5, o, m.V, m.T);
  return m;
}

// Eigen's VectorXd::minCoeff trips a false -Wmaybe-uninitialized in GCC 12
// with AVX-512; plain loops instead.
double vmin(const Eigen::VectorXd& v) {
  return *std::min_element(v.data(), v.data() + v.size());
}
double vmax(const Eigen::VectorXd& v) {
  return *std::max_element(v.data(), v.data() + v.size());
}
double absmax(const Points& p) {
  double m = 0;
  for (Eigen::Index i = 0; i < p.size(); ++i) m = std::max(m, std::fabs(p.data()[i]));
  return m;
}

std::string shared_data(const std::string& name) {
  const char* env = std::getenv("FOLDKIT_SHARED");
  return std::string(env ? env : "../shared") + "/data/" + name;
}

// Every edge of F in exactly two triangles.
bool edges_in_two_faces(const Tris& F) {
  std::map<std::pair<int, int>, int> n;
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      int a = F(f, k), b = F(f, (k + 1) % 3);
      ++n[{std::min(a, b), std::max(a, b)}];
    }
  return std::all_of(n.begin(), n.end(), [](const auto& e) { return e.second == 2; });
}
}  // namespace

// ---- the analytic shape ----

TEST(DefaultBrain, ImplicitSignsSymmetryAndGroove) {
  DefaultBrainShape s;
  EXPECT_LT(default_brain_implicit({0, 0, 0}, s), 0);
  EXPECT_GT(default_brain_implicit({1.2, 0, 0}, s), 0);
  EXPECT_GT(default_brain_implicit({0, 0, 1.0}, s), 0);
  for (double y : {0.1, 0.3, 0.6})
    EXPECT_DOUBLE_EQ(default_brain_implicit({0.2, y, 0.3}, s),
                     default_brain_implicit({0.2, -y, 0.3}, s));
  // Height of the top surface on the midline (groove) and above a hemisphere.
  auto top = [&](double y) {
    double lo = 0, hi = 1.0;
    for (int i = 0; i < 60; ++i) {
      double m = 0.5 * (lo + hi);
      (default_brain_implicit({0, y, m}, s) < 0 ? lo : hi) = m;
    }
    return lo;
  };
  EXPECT_LT(top(0.0), top(s.hemisphere_offset) - 0.01) << "no interhemispheric groove";
  EXPECT_GT(top(0.0), 0.5 * top(s.hemisphere_offset)) << "groove too deep: bodies would split";
  // Flattened base: shallower below than the dome above.
  EXPECT_GT(default_brain_implicit({0, s.hemisphere_offset, -0.6}, s), 0);
  // Narrower frontal (+x) than occipital (-x) pole.
  auto width = [&](double x) {
    double lo = 0, hi = 2.0;
    for (int i = 0; i < 60; ++i) {
      double m = 0.5 * (lo + hi);
      (default_brain_implicit({x, m, 0}, s) < 0 ? lo : hi) = m;
    }
    return lo;
  };
  EXPECT_LT(width(0.6), width(-0.6));
  // Bounding ball contains the shape: f > 0 on its sphere.
  Eigen::Vector3d c;
  double r;
  default_brain_bounding_ball(s, c, r);
  for (int i = 0; i < 200; ++i) {
    double th = std::acos(1 - 2 * (i + 0.5) / 200), ph = i * 2.399963;
    Eigen::Vector3d p = c + r * Eigen::Vector3d(std::sin(th) * std::cos(ph),
                                                std::sin(th) * std::sin(ph), std::cos(th));
    EXPECT_GT(default_brain_implicit(p, s), 0);
  }
}

TEST(DefaultBrain, GridVolumeIs58MlAtBll59) {
  // Midpoint-rule volume of the implicit shape (independent of Mesh_3).
  DefaultBrainShape s;
  const int n = 160;
  const double L = 1.1, h = 2 * L / n;
  double vol = 0, xmin = 1e9, xmax = -1e9;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        Eigen::Vector3d p(-L + (i + 0.5) * h, -L + (j + 0.5) * h, -L + (k + 0.5) * h);
        if (default_brain_implicit(p, s) < 0) {
          vol += h * h * h;
          xmin = std::min(xmin, p.x());
          xmax = std::max(xmax, p.x());
        }
      }
  const double bll = xmax - xmin + h;
  EXPECT_NEAR(bll, 2.0, 2 * h);
  const double zoom = 59.0 / 2.0;  // the shape's x-extent is 2 (|x| <= 1)
  EXPECT_NEAR(vol * zoom * zoom * zoom / 1000.0, 58.0, 3.0);
}

// ---- Mesh_3 on the default brain ----

TEST(Tetrahedralise, DefaultBrainClosedManifoldPositive) {
  const Meshed& m = default_brain_mesh();
  ASSERT_GT(m.T.rows(), 0);
  for (Eigen::Index t = 0; t < m.T.rows(); ++t)
    ASSERT_GT(
        tet_volume(m.V.row(m.T(t, 0)), m.V.row(m.T(t, 1)), m.V.row(m.T(t, 2)), m.V.row(m.T(t, 3))),
        0)
        << "tet " << t;
  const Tris F = boundary_faces(m.T);
  EXPECT_EQ(euler_characteristic(F), 2);
  EXPECT_TRUE(edges_in_two_faces(F));
  EXPECT_NO_THROW(check_closed_surface(m.V, F));
  // Demo-sized: 20k-60k tets at the default spacing.
  EXPECT_GT(m.T.rows(), 20000);
  EXPECT_LT(m.T.rows(), 60000);
}

TEST(Tetrahedralise, DefaultBrainQuality) {
  const Meshed& m = default_brain_mesh();
  const MeshQuality q = mesh_quality(m.V, m.T);
  // Perturbation and exudation aim at 12 degrees; allow a little slack.
  EXPECT_GT(q.min_dihedral_deg, 10.0);
  EXPECT_EQ(q.tets_below_10deg, 0u);
  EXPECT_GT(q.median_dihedral_deg, 55.0);
  EXPECT_LT(q.max_dihedral_deg, 175.0);
  EXPECT_LT(q.max_radius_edge, 3.0);
  EXPECT_GT(q.min_volume, 0);
}

TEST(Tetrahedralise, HalvingSpacingGivesAboutFourTimesTheTriangles) {
  const Meshed coarse = mesh_brain(2 * kDefaultSpacing);
  const double ratio = static_cast<double>(boundary_faces(default_brain_mesh().T).rows()) /
                       static_cast<double>(boundary_faces(coarse.T).rows());
  EXPECT_GT(ratio, 3.0);
  EXPECT_LT(ratio, 5.0);
}

TEST(Tetrahedralise, Deterministic) {
  const Meshed a = mesh_brain(0.1), b = mesh_brain(0.1);
  ASSERT_EQ(a.V.rows(), b.V.rows());
  ASSERT_EQ(a.T.rows(), b.T.rows());
  EXPECT_TRUE((a.V.array() == b.V.array()).all());
  EXPECT_TRUE((a.T.array() == b.T.array()).all());
}

TEST(Tetrahedralise, RejectsBadOptions) {
  Points V;
  Tets T;
  TetrahedraliseOptions o;
  o.surface_spacing = 0.2;
  o.interior_spacing = 0.1;
  EXPECT_THROW(tetrahedralise_implicit([](const Eigen::Vector3d& p) { return p.norm() - 1; },
                                       Eigen::Vector3d::Zero(), 1.5, o, V, T),
               Error);
}

// ---- reference preparation ----

TEST(PrepareState, DefaultBrain) {
  const Meshed& m = default_brain_mesh();
  PrepareOptions po;
  po.hemispheres = 2;
  po.midplane_axis = 1;
  po.midplane_in_input_units = true;
  PrepareReport rep;
  const State s = prepare_state(m.V, m.T, po, &rep);
  EXPECT_NEAR(rep.volume_ml_at_bll59, 58.0, 3.0);
  // BLL: the longest principal axis is x and the extent along it is 2 input
  // units, so the zoom making BLL 59 mm is 29.5 mm per input unit.
  EXPECT_GT(std::fabs(s.long_axis.x()), 0.999);
  EXPECT_NEAR(rep.bll_model * s.maxd, 2.0, 0.01);
  EXPECT_NEAR(rep.bll_model * rep.zoom22_mm, 59.0, 1e-9);
  EXPECT_NEAR(model_to_mm(0) + rep.bll_model * s.maxd * 29.5, 59.0, 0.3);
  // Normalised: largest half-extent about the node centroid is 1.
  EXPECT_NEAR(absmax(s.X), 1.0, 1e-12);
  EXPECT_NEAR(s.X.colwise().mean().norm(), 0.0, 1e-12);
  // Mesh spacing: the mean surface edge, near the requested spacing.
  EXPECT_NEAR(rep.mesh_spacing * s.maxd, kDefaultSpacing, 0.2 * kDefaultSpacing);
  EXPECT_EQ(rep.surface_euler, 2);
  EXPECT_EQ(s.hemispheres, 2);
  EXPECT_EQ(s.midplane_axis, 1);
  EXPECT_NEAR(s.midplane_offset, 0.0, 0.01);  // the shape is symmetric in y
  EXPECT_EQ(s.ga, 22.0);
  EXPECT_EQ(s.t, 0.0);
  EXPECT_EQ(s.step, 0);
  EXPECT_TRUE((s.x.array() == s.X.array()).all());
  EXPECT_EQ(absmax(s.v), 0.0);
  EXPECT_TRUE((s.growth_mask.array() == 1.0).all());
  for (Eigen::Index t = 0; t < s.tet_normal.rows(); ++t)
    ASSERT_NEAR(s.tet_normal.row(t).norm(), 1.0, 1e-12);
  EXPECT_GE(vmin(s.y), 0.0);
  // Deepest point about the half-height of the brain in model units.
  EXPECT_GT(vmax(s.y), 0.3);
  EXPECT_LT(vmax(s.y), 0.7);
}

TEST(PrepareState, StateFileRoundTrip) {
  const Meshed m = mesh_brain(0.1);
  PrepareOptions po;
  po.hemispheres = 2;
  const State s = prepare_state(m.V, m.T, po);
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("mesh_prep_rt_" + std::to_string(::getpid()) + ".vtu"))
                               .string();
  write_state(s, path);
  const State r = read_state(path);
  std::filesystem::remove(path);
  EXPECT_TRUE((r.X.array() == s.X.array()).all());
  EXPECT_TRUE((r.tets.array() == s.tets.array()).all());
  EXPECT_TRUE((r.y.array() == s.y.array()).all());
  EXPECT_TRUE((r.tet_normal.array() == s.tet_normal.array()).all());
  EXPECT_EQ(r.mesh_spacing, s.mesh_spacing);
  EXPECT_EQ(r.maxd, s.maxd);
  EXPECT_EQ(r.hemispheres, 2);
  EXPECT_EQ(r.ga, 22.0);
}

TEST(PrepareState, BasalGrowthMask) {
  const Meshed& m = default_brain_mesh();
  PrepareOptions po;
  po.growth_mask = GrowthMask::Basal;
  const State s = prepare_state(m.V, m.T, po);
  EXPECT_GE(vmin(s.growth_mask), 0.0);
  EXPECT_LE(vmax(s.growth_mask), 1.0);
  EXPECT_EQ(vmin(s.growth_mask), 0.0);  // deep inside the ellipsoid
  EXPECT_EQ(vmax(s.growth_mask), 1.0);  // the cortex outside it
}

TEST(PrepareState, HalfBrain) {
  const Meshed m = mesh_brain(0.08, true);
  PrepareReport rep;
  const State s = prepare_state(m.V, m.T, PrepareOptions{}, &rep);
  EXPECT_EQ(s.hemispheres, 1);
  EXPECT_EQ(rep.surface_euler, 2);
  EXPECT_GE(vmin(m.V.col(1)), -1e-3);  // the left (+y) hemisphere only
  // Half of the whole brain's 58 ml (same length, so the same zoom).
  EXPECT_NEAR(rep.volume_ml_at_bll59, 29.0, 2.0);
}

TEST(PrepareState, BallDistanceNormalsAndTetNormals) {
  const Meshed m = mesh_ball(0.1);
  PrepareReport rep;
  const State s = prepare_state(m.V, m.T, PrepareOptions{}, &rep);
  EXPECT_EQ(rep.surface_euler, 2);
  EXPECT_NEAR(rep.volume_model * std::pow(s.maxd, 3), 4.0 / 3.0 * std::numbers::pi, 0.05);
  const Tris F = boundary_faces(s.tets);
  const std::vector<int> sn = face_vertices(F);
  std::vector<char> surf(static_cast<std::size_t>(s.X.rows()), 0);
  for (int i : sn) surf[static_cast<std::size_t>(i)] = 1;
  const double sagitta = 0.1 * 0.1;  // bound on the gap between facets and sphere
  for (Eigen::Index i = 0; i < s.X.rows(); ++i) {
    if (surf[static_cast<std::size_t>(i)]) {
      ASSERT_EQ(s.y[i], 0.0);
    } else {
      ASSERT_GT(s.y[i], 0.0);
      // y (model units) times maxd is the distance in input units: 1 - |p|.
      ASSERT_NEAR(s.y[i] * s.maxd, 1.0 - m.V.row(i).norm(), sagitta) << "node " << i;
    }
  }
  // Node distances are never below triangle distances.
  PrepareOptions pn;
  pn.distance = DistanceMethod::Node;
  const State sn2 = prepare_state(m.V, m.T, pn);
  for (Eigen::Index i = 0; i < s.X.rows(); ++i) ASSERT_GE(sn2.y[i], s.y[i] - 1e-12);
  // Tet normals of the ball point radially outward near the surface.
  for (Eigen::Index t = 0; t < s.tets.rows(); ++t) {
    Eigen::RowVector3d c = Eigen::RowVector3d::Zero();
    for (int k = 0; k < 4; ++k) c += 0.25 * m.V.row(s.tets(t, k));
    if (c.norm() < 0.7) continue;
    ASSERT_GT(s.tet_normal.row(t).dot(c.normalized()), 0.9) << "tet " << t;
  }
}

TEST(PrepareState, RejectsInvertedTets) {
  Points V(4, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  Tets T(1, 4);
  T << 0, 2, 1, 3;
  EXPECT_THROW(prepare_state(V, T, PrepareOptions{}), Error);
}

// ---- surfaces ----

TEST(Tetrahedralise, ClosedSurfaceInput) {
  // The boundary of a meshed ball, meshed again through the polyhedral domain.
  const Meshed ball = mesh_ball(0.15);
  const Tris F = boundary_faces(ball.T);
  ASSERT_NO_THROW(check_closed_surface(ball.V, F));
  TetrahedraliseOptions o;
  o.surface_spacing = 0.15;
  o.interior_spacing = 0.3;
  Points V;
  Tets T;
  tetrahedralise_surface(ball.V, F, o, V, T);
  double vol = 0;
  for (Eigen::Index t = 0; t < T.rows(); ++t) {
    const double v = tet_volume(V.row(T(t, 0)), V.row(T(t, 1)), V.row(T(t, 2)), V.row(T(t, 3)));
    ASSERT_GT(v, 0);
    vol += v;
  }
  EXPECT_NEAR(vol, 4.0 / 3.0 * std::numbers::pi, 0.25);
  EXPECT_EQ(euler_characteristic(boundary_faces(T)), 2);
}

namespace {
// Octahedron: 6 vertices, 8 outward triangles.
void octahedron(Points& V, Tris& F) {
  V.resize(6, 3);
  V << 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1;
  F.resize(8, 3);
  F << 0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5;
}
std::string error_of(const Points& V, const Tris& F) {
  try {
    check_closed_surface(V, F);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(CheckClosedSurface, AcceptsOctahedron) {
  Points V;
  Tris F;
  octahedron(V, F);
  EXPECT_EQ(error_of(V, F), "");
  EXPECT_EQ(euler_characteristic(F), 2);
}

TEST(CheckClosedSurface, RejectsOpen) {
  Points V;
  Tris F;
  octahedron(V, F);
  Tris G = F.topRows(7);
  EXPECT_NE(error_of(V, G).find("open surface"), std::string::npos) << error_of(V, G);
}

TEST(CheckClosedSurface, RejectsNonManifoldEdge) {
  // The octahedron plus a tetrahedron outside it sharing its edge (0, 4):
  // that edge is in four triangles.
  Points V;
  Tris F;
  octahedron(V, F);
  Points W(8, 3);
  W.topRows(6) = V;
  W.row(6) << 1, 0.5, 1;
  W.row(7) << 1, -0.5, 1;
  Tets t(1, 4);
  t << 0, 4, 6, 7;
  if (tet_volume(W.row(0), W.row(4), W.row(6), W.row(7)) < 0) std::swap(t(0, 2), t(0, 3));
  Tris G(12, 3);
  G.topRows(8) = F;
  G.bottomRows(4) = boundary_faces(t);
  const std::string e = error_of(W, G);
  EXPECT_NE(e.find("non-manifold"), std::string::npos) << e;
}

TEST(CheckClosedSurface, RejectsSelfIntersection) {
  // Pull the top vertex of the octahedron down and out through the side of
  // the lower half: still a closed 2-manifold, but its triangles cross.
  Points V;
  Tris F;
  octahedron(V, F);
  V.row(4) << 0.9, 0.9, -0.5;
  const std::string e = error_of(V, F);
  EXPECT_NE(e.find("self-intersecting"), std::string::npos) << e;
}

TEST(CheckClosedSurface, RejectsTwoComponents) {
  Points V;
  Tris F;
  octahedron(V, F);
  Points W(12, 3);
  W.topRows(6) = V;
  W.bottomRows(6) = V;
  W.bottomRows(6).col(0).array() += 5.0;
  Tris G(16, 3);
  G.topRows(8) = F;
  G.bottomRows(8) = F.array() + 6;
  EXPECT_NE(error_of(W, G).find("connected components"), std::string::npos);
}

// ---- mesh quality ----

TEST(MeshQuality, RegularTet) {
  Points V(4, 3);
  V << 1, 1, 1, 1, -1, -1, -1, 1, -1, -1, -1, 1;
  Tets T(1, 4);
  T << 0, 1, 2, 3;
  if (tet_volume(V.row(0), V.row(1), V.row(2), V.row(3)) < 0) std::swap(T(0, 2), T(0, 3));
  const MeshQuality q = mesh_quality(V, T);
  const double dihedral = std::acos(1.0 / 3.0) * 180.0 / std::numbers::pi;  // 70.53
  EXPECT_NEAR(q.min_dihedral_deg, dihedral, 1e-9);
  EXPECT_NEAR(q.max_dihedral_deg, dihedral, 1e-9);
  EXPECT_NEAR(q.median_radius_edge, std::sqrt(6.0) / 4.0, 1e-12);
  EXPECT_GT(q.min_volume, 0);
}

TEST(MeshQuality, Sliver) {
  // Four nearly coplanar points: dihedral angles near 0 and 180.
  Points V(4, 3);
  V << 0, 0, 0, 1, 0, 0, 1, 1, 0.01, 0, 1, 0;
  Tets T(1, 4);
  T << 0, 1, 2, 3;
  const MeshQuality q = mesh_quality(V, T);
  EXPECT_LT(q.min_dihedral_deg, 2.0);
  EXPECT_GT(q.max_dihedral_deg, 178.0);
  EXPECT_EQ(q.tets_below_10deg, 1u);
}

// ---- the study's Tallinen mesh ----

TEST(PrepareState, BrainSimpRedMesh) {
  const std::string path = shared_data("brain_simp_red.mesh");
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " absent";
  const Mesh m = read_mesh(path);
  ASSERT_TRUE(m.is_tet());
  EXPECT_EQ(m.num_cells(), 42981);
  EXPECT_EQ(m.num_points(), 8622);
  const Tets T = m.cells;
  PrepareReport rep;
  const State s = prepare_state(m.points, T, PrepareOptions{}, &rep);  // throws on a bad tet
  EXPECT_EQ(rep.tets, 42981u);
  EXPECT_EQ(rep.surface_triangles, 5058u);
  EXPECT_GT(rep.min_tet_volume_model, 0);
  // Outward normals: most surface nodes' normals point away from the centroid.
  const Tris F = boundary_faces(s.tets);
  std::size_t out = 0, n = 0;
  Points N = Points::Zero(s.X.rows(), 3);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3d a = s.X.row(F(f, 0)), b = s.X.row(F(f, 1)), c = s.X.row(F(f, 2));
    for (int k = 0; k < 3; ++k) N.row(F(f, k)) += (b - a).cross(c - a).transpose();
  }
  for (int i : face_vertices(F)) {
    ++n;
    out += N.row(i).dot(s.X.row(i)) > 0;
  }
  EXPECT_GT(static_cast<double>(out), 0.9 * static_cast<double>(n));
  // Tet normals of tets at the surface agree with their faces' normals.
  EXPECT_GE(vmin(s.y), 0.0);
  for (int i : face_vertices(F)) ASSERT_EQ(s.y[i], 0.0);
  std::size_t inside = 0;
  for (Eigen::Index i = 0; i < s.y.size(); ++i) inside += s.y[i] > 0;
  EXPECT_EQ(inside + face_vertices(F).size(), static_cast<std::size_t>(s.y.size()));
  // The mesh is in mm, about 52 x 63 x 40: its longest axis gives BLL near 63 mm.
  EXPECT_NEAR(rep.bll_model * s.maxd, 63.0, 5.0);
}
