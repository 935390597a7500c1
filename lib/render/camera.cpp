#include "render/camera.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace foldkit {

View parse_view(const std::string& name) {
  if (name == "lateral") return View::Lateral;
  if (name == "medial") return View::Medial;
  if (name == "dorsal") return View::Dorsal;
  if (name == "ventral") return View::Ventral;
  if (name == "frontal") return View::Frontal;
  if (name == "occipital") return View::Occipital;
  throw UsageError("unknown view '" + name +
                   "' (lateral, medial, dorsal, ventral, frontal, occipital)");
}

Axes parse_axes(const std::string& name) {
  if (name == "foldkit") return Axes::Foldkit;
  if (name == "ras") return Axes::Ras;
  throw UsageError("unknown axes '" + name + "' (foldkit, ras)");
}

Camera view_camera(View view, double azimuth_deg, double elevation_deg, Axes axes) {
  using V3 = Eigen::Vector3d;
  // X anterior, Y left, Z superior, in the input's coordinates.
  const V3 X = axes == Axes::Ras ? V3(0, 1, 0) : V3(1, 0, 0);
  const V3 Y = axes == Axes::Ras ? V3(-1, 0, 0) : V3(0, 1, 0);
  const V3 Z(0, 0, 1);
  V3 f = -Y, u = Z;
  switch (view) {
    case View::Lateral:
      break;  // from the left
    case View::Medial:
      f = Y, u = Z;
      break;  // from the right
    case View::Dorsal:
      f = -Z, u = X;
      break;  // from above, anterior up
    case View::Ventral:
      f = Z, u = X;
      break;  // from below, anterior up
    case View::Frontal:
      f = -X, u = Z;
      break;  // from the front
    case View::Occipital:
      f = X, u = Z;
      break;  // from behind
  }
  const double deg = M_PI / 180;
  // Azimuth: the camera orbits about the up axis; elevation: about right.
  Eigen::AngleAxisd az(azimuth_deg * deg, u);
  f = az * f;
  V3 r = f.cross(u).normalized();
  Eigen::AngleAxisd el(-elevation_deg * deg, r);
  f = (el * f).normalized();
  u = (el * u).normalized();
  Camera c;
  c.forward = f;
  c.up = u;
  c.right = f.cross(u).normalized();
  return c;
}

namespace {
struct Box {
  double r0 = std::numeric_limits<double>::infinity(), r1 = -r0, u0 = r0, u1 = -r0;
};
Box projected_box(const Camera& c, const Points& V) {
  if (V.rows() == 0) throw Error("cannot frame an empty surface (no points)");
  Box b;
  for (Eigen::Index i = 0; i < V.rows(); ++i) {
    Eigen::Vector3d p = V.row(i).transpose();
    if (!p.allFinite()) throw Error("point " + std::to_string(i) + " has a non-finite coordinate");
    double r = p.dot(c.right), u = p.dot(c.up);
    b.r0 = std::min(b.r0, r), b.r1 = std::max(b.r1, r);
    b.u0 = std::min(b.u0, u), b.u1 = std::max(b.u1, u);
  }
  return b;
}
}  // namespace

void centre_camera(Camera& c, const Points& V) {
  Box b = projected_box(c, V);
  c.centre_right = 0.5 * (b.r0 + b.r1);
  c.centre_up = 0.5 * (b.u0 + b.u1);
}

void fit_camera(Camera& c, const Points& V, int width, int height, double margin, double zoom) {
  if (width <= 0 || height <= 0) throw Error("image size must be positive");
  if (!(zoom > 0)) throw Error("zoom must be positive");
  if (!(margin >= 0 && margin < 0.5)) throw Error("margin must be in [0, 0.5)");
  Box b = projected_box(c, V);
  c.centre_right = 0.5 * (b.r0 + b.r1);
  c.centre_up = 0.5 * (b.u0 + b.u1);
  double sw = (b.r1 - b.r0) / (width * (1 - 2 * margin));
  double sh = (b.u1 - b.u0) / (height * (1 - 2 * margin));
  double s = std::max(sw, sh);
  if (!(s > 0)) throw Error("cannot frame the surface: it projects to a single point");
  c.mm_per_pixel = s / zoom;
}

}  // namespace foldkit
