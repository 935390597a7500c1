// shape-gen: analytic test surfaces with a known Laplace-Beltrami spectrum and
// known curvature, for accuracy studies of spangy (issue 7,
// pipelines/spangy_accuracy.mk). Thin adapter over lib/icosphere.
#include <cmath>
#include <string>

#include "core/cli.hpp"
#include "core/error.hpp"
#include "io/mesh_io.hpp"
#include "mesh/icosphere.hpp"

namespace foldkit::cli {

namespace {

struct Options {
  std::string shape, output;
  int subdivisions = 4;
  double radius = 1.0;
  int bump_l = 0, bump_m = 0;
  double bump_amplitude = 0.0;
} opt;

// Real spherical harmonic of degree l, order m (|m| <= l), orthonormal on the
// unit sphere: integral of Y^2 over the sphere = 1. theta from +z, phi from +x.
double real_harmonic(int l, int m, double theta, double phi) {
  const unsigned ul = static_cast<unsigned>(l), um = static_cast<unsigned>(std::abs(m));
  const double p = std::sph_legendre(ul, um, theta);  // includes the normalisation
  if (m == 0) return p;
  return std::sqrt(2.0) * p * (m > 0 ? std::cos(m * phi) : std::sin(-m * phi));
}

}  // namespace

ToolSpec spec() {
  return {"shape-gen", "analytic test surfaces (icospheres, optionally with a harmonic bump)",
          "icosphere: the icosahedron subdivided --subdivisions times (10 4^n + 2 vertices, "
          "20 4^n triangles, outward), every vertex on the sphere of --radius (mm). With "
          "--bump-l L (> 0) every vertex is moved radially to r = R (1 + E Y_LM(theta, phi)), "
          "Y_LM the real spherical harmonic orthonormal on the unit sphere (max |Y_L0| = "
          "sqrt((2L+1)/(4 pi))), E = --bump-amplitude (dimensionless). To first order in E the "
          "mean curvature gains E (L(L+1) - 2) / (2R) Y_LM, so the spangy band holding "
          "L(L+1)/R^2 gets the power E^2 (L(L+1) - 2)^2 / 4 and B0 keeps 4 pi. Field data: "
          "radius, subdivisions, bump_l, bump_m, bump_amplitude."};
}

void usage(App& app) {
  app.add_option("SHAPE", opt.shape, "shape to make")->required()->check(IsMember({"icosphere"}));
  add_output(app, "-o,--output", opt.output, "surface file (.vtu .vtk .gii .stl .off)")->required();
  app.add_option("--subdivisions", opt.subdivisions, "icosahedron subdivisions (0..9)")
      ->check(Range(0, 9))
      ->capture_default_str();
  app.add_option("--radius", opt.radius, "sphere radius R (mm)")
      ->check(PositiveNumber)
      ->capture_default_str();
  app.add_option("--bump-l", opt.bump_l, "degree L of the radial harmonic bump (0 = none)")
      ->check(Range(0, 1000))
      ->capture_default_str();
  app.add_option("--bump-m", opt.bump_m, "order M of the bump, -L..L")->capture_default_str();
  app.add_option("--bump-amplitude", opt.bump_amplitude,
                 "coefficient E of the orthonormal harmonic in r = R (1 + E Y) (dimensionless)")
      ->capture_default_str();
}

void run() {
  if (std::abs(opt.bump_m) > opt.bump_l)
    throw UsageError("--bump-m " + std::to_string(opt.bump_m) +
                     " outside -L..L (L = " + std::to_string(opt.bump_l) + ")");
  if (opt.bump_amplitude != 0.0 && opt.bump_l == 0)
    throw UsageError("--bump-amplitude needs --bump-l L > 0");
  Mesh m = icosphere(opt.subdivisions, opt.radius);
  if (opt.bump_l > 0 && opt.bump_amplitude != 0.0) {
    for (Eigen::Index i = 0; i < m.num_points(); ++i) {
      const Eigen::Vector3d p = m.points.row(i).transpose();
      const double theta = std::acos(std::clamp(p.z() / p.norm(), -1.0, 1.0));
      const double phi = std::atan2(p.y(), p.x());
      const double s = 1.0 + opt.bump_amplitude * real_harmonic(opt.bump_l, opt.bump_m, theta, phi);
      if (!(s > 0) || !std::isfinite(s))
        throw Error("--bump-amplitude " + std::to_string(opt.bump_amplitude) +
                    " turns the surface inside out (1 + E Y <= 0 at vertex " + std::to_string(i) +
                    ")");
      m.points.row(i) = (p * s).transpose();
    }
  }
  m.set_field("radius", opt.radius);
  m.set_field("subdivisions", opt.subdivisions);
  m.set_field("bump_l", opt.bump_l);
  m.set_field("bump_m", opt.bump_m);
  m.set_field("bump_amplitude", opt.bump_amplitude);
  write_mesh(m, opt.output);
  info(opt.output + ": " + std::to_string(m.num_points()) + " vertices, " +
       std::to_string(m.num_cells()) + " triangles");
}

}  // namespace foldkit::cli
