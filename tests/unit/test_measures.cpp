// Area, enclosed volume, extent and convex-hull area against analytic values.
#include <gsl/gsl_integration.h>
#include <gsl/gsl_sf_ellint.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "core/error.hpp"
#include "measure/convex_hull_area.hpp"
#include "mesh/surface_measures.hpp"
#include "support/test_shapes.hpp"

using namespace foldkit;

namespace {
const double kPi = std::acos(-1.0);

Tris tris_of(const Mesh& m) {
  return m.cells;
}

// Surface area of the ellipsoid with semi-axes a >= b >= c (Legendre form).
double ellipsoid_area(double a, double b, double c) {
  const double phi = std::acos(c / a);
  const double k = std::sqrt(a * a * (b * b - c * c) / (b * b * (a * a - c * c)));
  const double s = std::sin(phi), co = std::cos(phi);
  return 2 * kPi * c * c + 2 * kPi * a * b / s *
                               (gsl_sf_ellint_E(phi, k, GSL_PREC_DOUBLE) * s * s +
                                gsl_sf_ellint_F(phi, k, GSL_PREC_DOUBLE) * co * co);
}

// Least-squares slope of log(err) against log(h).
double loglog_slope(const std::vector<double>& h, const std::vector<double>& err) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(h.size());
  for (std::size_t i = 0; i < h.size(); ++i) {
    const double x = std::log(h[i]), y = std::log(err[i]);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

// r = 1 + e sin^m(theta) cos(m phi): a sectoral spherical harmonic bump.
struct Bumpy {
  double e;
  int m;
  double r(double th, double ph) const {
    return 1 + e * std::pow(std::sin(th), m) * std::cos(m * ph);
  }
  // Area by Gauss-Legendre in theta and the periodic trapezoid rule in phi,
  // of the analytic surface element r sqrt(r_t^2 sin^2 t + r_p^2 + r^2 sin^2 t).
  double area() const {
    const int nt = 256, np = 512;
    gsl_integration_glfixed_table* tab = gsl_integration_glfixed_table_alloc(nt);
    double sum = 0;
    for (int i = 0; i < nt; ++i) {
      double th, wt;
      gsl_integration_glfixed_point(0, kPi, static_cast<std::size_t>(i), &th, &wt, tab);
      const double s = std::sin(th), c = std::cos(th);
      double row = 0;
      for (int j = 0; j < np; ++j) {
        const double ph = 2 * kPi * j / np;
        const double rr = r(th, ph);
        const double rt = e * m * std::pow(s, m - 1) * c * std::cos(m * ph);
        const double rp = -e * m * std::pow(s, m) * std::sin(m * ph);
        row += rr * std::sqrt(rt * rt * s * s + rp * rp + rr * rr * s * s);
      }
      sum += wt * row * (2 * kPi / np);
    }
    gsl_integration_glfixed_table_free(tab);
    return sum;
  }
};
}  // namespace

TEST(TestShapes, GeodesicSphereIsClosedAndOutward) {
  for (int level : {1, 3, 8}) {
    Mesh m = test_geodesic_sphere(level);
    EXPECT_EQ(m.num_points(), 10 * level * level + 2);
    EXPECT_EQ(m.num_cells(), 20 * level * level);
    EdgeCounts e = boundary_edge_count(tris_of(m));
    EXPECT_EQ(e.boundary, 0);
    EXPECT_EQ(e.nonmanifold, 0);
    EXPECT_GT(enclosed_volume(m.points, tris_of(m)), 0);
  }
  Mesh uv = test_uv_sphere(6, 9);
  EXPECT_EQ(boundary_edge_count(tris_of(uv)).boundary, 0);
  EXPECT_GT(enclosed_volume(uv.points, tris_of(uv)), 0);
}

TEST(SurfaceMeasures, SphereAreaAndVolumeConvergeAtSecondOrder) {
  std::vector<double> h, ea, ev;
  for (int level : {4, 8, 16, 32}) {
    Mesh m = test_geodesic_sphere(level);
    const double A = total_area(m.points, tris_of(m)), V = enclosed_volume(m.points, tris_of(m));
    h.push_back(1.0 / level);
    ea.push_back(std::fabs(A - 4 * kPi) / (4 * kPi));
    ev.push_back(std::fabs(V - 4 * kPi / 3) / (4 * kPi / 3));
    EXPECT_LT(A, 4 * kPi);  // inscribed polyhedron
  }
  EXPECT_NEAR(loglog_slope(h, ea), 2.0, 0.1);
  EXPECT_NEAR(loglog_slope(h, ev), 2.0, 0.1);
  EXPECT_LT(ea.back(), 2e-3);
  std::printf("sphere: area slope %.3f volume slope %.3f, level 32 rel. errors %.4e %.4e\n",
              loglog_slope(h, ea), loglog_slope(h, ev), ea.back(), ev.back());
}

TEST(SurfaceMeasures, EllipsoidAreaAndVolumeConvergeAtSecondOrder) {
  const double a = 1.6, b = 1.1, c = 0.7;
  const double A0 = ellipsoid_area(a, b, c), V0 = 4 * kPi * a * b * c / 3;
  // The Legendre form reduces to the sphere at a = b = c (limit): sanity of
  // the reference itself on a near-sphere and a prolate case.
  EXPECT_NEAR(ellipsoid_area(1.0 + 2e-6, 1.0 + 1e-6, 1.0), 4 * kPi, 1e-4);
  std::vector<double> h, ea, ev;
  for (int level : {4, 8, 16, 32}) {
    Mesh m = test_scaled(test_geodesic_sphere(level), a, b, c);
    h.push_back(1.0 / level);
    ea.push_back(std::fabs(total_area(m.points, tris_of(m)) - A0) / A0);
    ev.push_back(std::fabs(enclosed_volume(m.points, tris_of(m)) - V0) / V0);
  }
  EXPECT_NEAR(loglog_slope(h, ea), 2.0, 0.15);
  EXPECT_NEAR(loglog_slope(h, ev), 2.0, 0.15);
  EXPECT_LT(ea.back(), 2e-3);
  EXPECT_LT(ev.back(), 3e-3);
  std::printf("ellipsoid: area slope %.3f volume slope %.3f, level 32 rel. errors %.4e %.4e\n",
              loglog_slope(h, ea), loglog_slope(h, ev), ea.back(), ev.back());
}

TEST(SurfaceMeasures, VolumeIsTranslationInvariantAndSignFollowsOrientation) {
  Mesh m = test_scaled(test_geodesic_sphere(6), 2, 1, 1);
  const double V = enclosed_volume(m.points, tris_of(m));
  Mesh moved = m;
  moved.points.col(0).array() += 1e4;
  EXPECT_NEAR(enclosed_volume(moved.points, tris_of(moved)), V, 1e-9 * V);
  Tris flipped = m.cells;
  flipped.col(1).swap(flipped.col(2));
  EXPECT_NEAR(enclosed_volume(m.points, flipped), -V, 1e-12 * V);
}

TEST(SurfaceMeasures, ExtentAlongAxis) {
  Mesh m = test_scaled(test_uv_sphere(8, 12), 3, 2, 1);  // has vertices on the axes
  EXPECT_NEAR(extent_along(m.points, tris_of(m), {1, 0, 0}), 6.0, 1e-12);
  EXPECT_NEAR(extent_along(m.points, tris_of(m), {0, 0, -2}), 2.0, 1e-12);
  EXPECT_NEAR(extent_along(m.points, Tris(0, 3), {0, 1, 0}), 4.0, 1e-12);
  EXPECT_THROW(extent_along(m.points, tris_of(m), {0, 0, 0}), Error);
}

TEST(SurfaceMeasures, OpenSurfaceHasBoundaryEdges) {
  Mesh m = test_geodesic_sphere(3);
  Tris open = m.cells.topRows(m.num_cells() - 1);
  EXPECT_EQ(boundary_edge_count(open).boundary, 3);
}

TEST(ConvexHullArea, CubeWithInteriorPointsHasArea6) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.01, 0.99);
  Points p(8 + 500, 3);
  for (int i = 0; i < 8; ++i) p.row(i) << (i & 1), (i >> 1) & 1, (i >> 2) & 1;
  for (int i = 8; i < p.rows(); ++i) p.row(i) << u(rng), u(rng), u(rng);
  ConvexHullArea h = convex_hull_area(p);
  EXPECT_NEAR(h.area, 6.0, 1e-12);
  EXPECT_EQ(h.hull_vertices, 8);
}

TEST(ConvexHullArea, SphereHullIsTheInscribedPolyhedron) {
  Mesh m = test_geodesic_sphere(16);
  // All vertices are on the sphere, so the hull is the mesh itself.
  EXPECT_NEAR(convex_hull_area(m.points).area, total_area(m.points, tris_of(m)), 1e-9);
}

TEST(ConvexHullArea, DegenerateInputsThrow) {
  Points three(3, 3);
  three << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  EXPECT_THROW(convex_hull_area(three), Error);
  Points flat(50, 3);
  for (int i = 0; i < 50; ++i) flat.row(i) << std::cos(i), std::sin(i * 1.3), 0.0;
  try {
    convex_hull_area(flat);
    FAIL() << "coplanar points accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("coplanar"), std::string::npos) << e.what();
  }
  Points line(10, 3);
  for (int i = 0; i < 10; ++i) line.row(i) << i, 2 * i, 3 * i;
  EXPECT_THROW(convex_hull_area(line), Error);
  Points same = Points::Ones(10, 3);
  EXPECT_THROW(convex_hull_area(same), Error);
  Points bad = Points::Random(10, 3);
  bad(4, 1) = std::nan("");
  EXPECT_THROW(convex_hull_area(bad), Error);
}

TEST(Gi, SphereAndEllipsoidAreOneAtFineResolution) {
  for (auto [a, b, c] : {std::array<double, 3>{1, 1, 1}, {1.6, 1.1, 0.7}}) {
    Mesh m = test_scaled(test_geodesic_sphere(48), a, b, c);
    const double gi = total_area(m.points, tris_of(m)) / convex_hull_area(m.points).area;
    EXPECT_NEAR(gi, 1.0, 1e-3) << a << " " << b << " " << c;
    std::printf("GI of the (%g, %g, %g) ellipsoid at level 48: %.6f\n", a, b, c, gi);
  }
}

TEST(Gi, BumpySphereAreaMatchesQuadratureAndGiIsBounded) {
  // r = 1 + e sin^m(t) cos(m p). Independent reference: the area by
  // quadrature of the analytic surface element. The hull is not analytic; it
  // lies between the spheres of radius 1 - e and 1 + e (bounds independent of
  // our code), and its area is taken from a finer mesh of the same surface.
  const Bumpy s{0.12, 12};
  const double A = s.area();
  const double A_sphere = 4 * kPi;
  EXPECT_GT(A / A_sphere, 1.05);  // the test shape is really folded
  std::vector<double> h, err;
  for (int level : {12, 24, 48}) {
    Mesh m = test_radial_surface(test_geodesic_sphere(level),
                                 [&](double t, double p) { return s.r(t, p); });
    h.push_back(1.0 / level);
    err.push_back(std::fabs(total_area(m.points, tris_of(m)) - A) / A);
  }
  EXPECT_NEAR(loglog_slope(h, err), 2.0, 0.2);
  std::printf("bumpy: area slope %.3f, level 48 rel. error %.2e\n", loglog_slope(h, err),
              err.back());
  EXPECT_LT(err.back(), 1e-3);

  Mesh fine =
      test_radial_surface(test_geodesic_sphere(64), [&](double t, double p) { return s.r(t, p); });
  const double hull_fine = convex_hull_area(fine.points).area;
  EXPECT_GT(hull_fine, 4 * kPi * (1 - s.e) * (1 - s.e));
  EXPECT_LT(hull_fine, 4 * kPi * (1 + s.e) * (1 + s.e));
  Mesh m =
      test_radial_surface(test_geodesic_sphere(48), [&](double t, double p) { return s.r(t, p); });
  const double gi = total_area(m.points, tris_of(m)) / convex_hull_area(m.points).area;
  EXPECT_NEAR(gi, A / hull_fine, 2e-3);
  EXPECT_GT(gi, A / (4 * kPi * (1 + s.e) * (1 + s.e)));
  EXPECT_LT(gi, A / (4 * kPi * (1 - s.e) * (1 - s.e)));
  std::printf("bumpy e=%g m=%d: quadrature area %.6f, mesh GI %.6f, A/hull_fine %.6f\n", s.e, s.m,
              A, gi, A / hull_fine);
}
