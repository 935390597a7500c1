#include "render/rasterise.hpp"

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

namespace {

constexpr int kBand = 32;  // sample rows per work item

struct Frame {
  int w = 0, h = 0;
  std::vector<float> depth;  // mm along forward; +inf where nothing is drawn
  std::vector<int> tri;      // -1 where nothing is drawn
  std::vector<float> bary;   // 3 per sample, for F(t, 0..2)
};

// Edge function of p against the directed edge a -> b (screen coordinates,
// y down): positive on the same side for all three edges of a triangle whose
// vertices were ordered to give positive area.
inline double edge(double ax, double ay, double bx, double by, double px, double py) {
  return (bx - ax) * (py - ay) - (by - ay) * (px - ax);
}
// Tie rule for samples exactly on an edge: an edge shared by two triangles is
// traversed in opposite directions by them, so exactly one of them owns it.
inline bool owns(double ax, double ay, double bx, double by) {
  double dy = by - ay, dx = bx - ax;
  return dy < 0 || (dy == 0 && dx > 0);
}

}  // namespace

Image rasterise(const Points& V, const Tris& F, const Camera& cam, const RenderOptions& o,
                const std::vector<Rgb>& colors, bool nearest) {
  if (o.width <= 0 || o.height <= 0 || o.width > 16384 || o.height > 16384)
    throw Error("image size " + std::to_string(o.width) + " x " + std::to_string(o.height) +
                " is out of range (1 to 16384)");
  if (o.supersample < 1 || o.supersample > 8) throw Error("supersample must be 1 to 8");
  // About 20 bytes per sample: keep a render under ~0.7 GB.
  const double samples = double(o.width) * o.height * o.supersample * o.supersample;
  if (samples > 36e6)
    throw Error("image " + std::to_string(o.width) + " x " + std::to_string(o.height) +
                " with supersample " + std::to_string(o.supersample) + " needs " +
                std::to_string(static_cast<long>(samples / 1e6)) +
                " million samples (limit 36); lower the supersampling or the size");
  if (!(cam.mm_per_pixel > 0) || !std::isfinite(cam.mm_per_pixel))
    throw Error("camera scale (mm per pixel) must be positive");
  if (!colors.empty() && colors.size() != static_cast<std::size_t>(V.rows()))
    throw Error("vertex colours: " + std::to_string(colors.size()) + " given for " +
                std::to_string(V.rows()) + " vertices");
  const Eigen::Index nv = V.rows(), nf = F.rows();
  for (Eigen::Index t = 0; t < nf; ++t)
    for (int k = 0; k < 3; ++k)
      if (F(t, k) < 0 || F(t, k) >= nv)
        throw Error("triangle " + std::to_string(t) + " refers to vertex " +
                    std::to_string(F(t, k)) + ", out of range");

  const int ss = o.supersample;
  Frame fr;
  fr.w = o.width * ss, fr.h = o.height * ss;
  const std::size_t ns = static_cast<std::size_t>(fr.w) * fr.h;
  fr.depth.assign(ns, std::numeric_limits<float>::infinity());
  fr.tri.assign(ns, -1);
  fr.bary.assign(3 * ns, 0.f);
  const double spp = cam.mm_per_pixel / ss;  // mm per sample

  // Screen positions (samples, y down) and depths of every vertex.
  std::vector<double> sx(nv), sy(nv), sz(nv);
  for (Eigen::Index i = 0; i < nv; ++i) {
    Eigen::Vector3d p = V.row(i).transpose();
    if (!p.allFinite()) throw Error("point " + std::to_string(i) + " has a non-finite coordinate");
    sx[i] = (p.dot(cam.right) - cam.centre_right) / spp + 0.5 * fr.w;
    sy[i] = 0.5 * fr.h - (p.dot(cam.up) - cam.centre_up) / spp;
    sz[i] = p.dot(cam.forward);
  }

  // Bin triangles into bands of sample rows, in triangle order.
  const int nbands = (fr.h + kBand - 1) / kBand;
  std::vector<std::vector<int>> bins(nbands);
  for (Eigen::Index t = 0; t < nf; ++t) {
    int a = F(t, 0), b = F(t, 1), c = F(t, 2);
    double y0 = std::min({sy[a], sy[b], sy[c]}), y1 = std::max({sy[a], sy[b], sy[c]});
    double x0 = std::min({sx[a], sx[b], sx[c]}), x1 = std::max({sx[a], sx[b], sx[c]});
    if (y1 < 0 || y0 > fr.h || x1 < 0 || x0 > fr.w) continue;
    int b0 = std::max(0, static_cast<int>(std::floor(y0)) / kBand);
    int b1 = std::min(nbands - 1, static_cast<int>(std::floor(y1)) / kBand);
    for (int k = b0; k <= b1; ++k) bins[k].push_back(static_cast<int>(t));
  }

#pragma omp parallel for schedule(dynamic, 1)
  for (int band = 0; band < nbands; ++band) {
    const int ylo = band * kBand, yhi = std::min(fr.h, ylo + kBand);
    for (int t : bins[band]) {
      int id[3] = {F(t, 0), F(t, 1), F(t, 2)};
      int slot[3] = {0, 1, 2};
      double area = edge(sx[id[0]], sy[id[0]], sx[id[1]], sy[id[1]], sx[id[2]], sy[id[2]]);
      if (area == 0 || !std::isfinite(area)) continue;
      if (area < 0) std::swap(id[1], id[2]), std::swap(slot[1], slot[2]), area = -area;
      const double ax = sx[id[0]], ay = sy[id[0]], bx = sx[id[1]], by = sy[id[1]], cx = sx[id[2]],
                   cy = sy[id[2]];
      const bool own0 = owns(bx, by, cx, cy), own1 = owns(cx, cy, ax, ay),
                 own2 = owns(ax, ay, bx, by);
      int x0 = std::max(0, static_cast<int>(std::floor(std::min({ax, bx, cx}) - 0.5)));
      int x1 = std::min(fr.w - 1, static_cast<int>(std::ceil(std::max({ax, bx, cx}) - 0.5)));
      int y0 = std::max(ylo, static_cast<int>(std::floor(std::min({ay, by, cy}) - 0.5)));
      int y1 = std::min(yhi - 1, static_cast<int>(std::ceil(std::max({ay, by, cy}) - 0.5)));
      for (int y = y0; y <= y1; ++y) {
        const double py = y + 0.5;
        for (int x = x0; x <= x1; ++x) {
          const double px = x + 0.5;
          double w0 = edge(bx, by, cx, cy, px, py);
          double w1 = edge(cx, cy, ax, ay, px, py);
          double w2 = edge(ax, ay, bx, by, px, py);
          if (w0 < 0 || w1 < 0 || w2 < 0) continue;
          if ((w0 == 0 && !own0) || (w1 == 0 && !own1) || (w2 == 0 && !own2)) continue;
          double b[3] = {w0 / area, w1 / area, w2 / area};
          double z = b[0] * sz[id[0]] + b[1] * sz[id[1]] + b[2] * sz[id[2]];
          std::size_t s = static_cast<std::size_t>(y) * fr.w + x;
          // Strict test: among equal depths the earlier triangle stays.
          if (!(z < fr.depth[s])) continue;
          fr.depth[s] = static_cast<float>(z);
          fr.tri[s] = t;
          for (int k = 0; k < 3; ++k) fr.bary[3 * s + slot[k]] = static_cast<float>(b[k]);
        }
      }
    }
  }

  // Area-weighted vertex normals, accumulated in triangle order.
  std::vector<Eigen::Vector3d> vn(nv, Eigen::Vector3d::Zero());
  std::vector<Eigen::Vector3d> fn(nf);
  for (Eigen::Index t = 0; t < nf; ++t) {
    Eigen::Vector3d a = V.row(F(t, 0)).transpose(), b = V.row(F(t, 1)).transpose(),
                    c = V.row(F(t, 2)).transpose();
    Eigen::Vector3d n = (b - a).cross(c - a);
    fn[t] = n;
    for (int k = 0; k < 3; ++k) vn[F(t, k)] += n;
  }
  for (auto& n : vn) {
    double l = n.norm();
    if (l > 0) n /= l;
  }
  for (auto& n : fn) {
    double l = n.norm();
    if (l > 0) n /= l;
  }

  // Lights, as directions towards them: a headlight slightly above and left
  // of the viewer (key, with a highlight) and a weaker fill from the right
  // and below, so that no face turned from the key is flat black.
  const Eigen::Vector3d toward_viewer = -cam.forward;
  const Eigen::Vector3d key = (toward_viewer + 0.85 * cam.up - 0.6 * cam.right).normalized();
  const Eigen::Vector3d fill = (0.6 * toward_viewer + 0.8 * cam.right - 0.25 * cam.up).normalized();
  const Eigen::Vector3d half = (key + toward_viewer).normalized();
  const double k_amb = 0.10, k_key = 0.85, k_fill = 0.18, k_spec = 0.10, shininess = 24;

  // Crease darkening: a sample deeper than both partners of an opposite pair
  // of neighbours sits in a valley. Pairs cancel on planes at any slope.
  const double ao_mm =
      o.ao_radius_mm > 0 ? o.ao_radius_mm : 0.03 * std::max(o.width, o.height) * cam.mm_per_pixel;
  const double ao_px = ao_mm / spp;
  static const int kDirs = 8;
  double dir_x[kDirs], dir_y[kDirs];
  for (int k = 0; k < kDirs; ++k)
    dir_x[k] = std::cos(M_PI * k / kDirs), dir_y[k] = std::sin(M_PI * k / kDirs);
  const double radii[3] = {0.33, 0.66, 1.0};

  const Rgb bg{srgb_to_linear(o.background.r), srgb_to_linear(o.background.g),
               srgb_to_linear(o.background.b)};
  const Rgb base{srgb_to_linear(o.surface.r), srgb_to_linear(o.surface.g),
                 srgb_to_linear(o.surface.b)};
  std::vector<Rgb> lin_colors(colors.size());
  for (std::size_t i = 0; i < colors.size(); ++i)
    lin_colors[i] = {srgb_to_linear(colors[i].r), srgb_to_linear(colors[i].g),
                     srgb_to_linear(colors[i].b)};

  // Shading of one sample (linear light); called from the box filter so no
  // full-resolution colour buffer is needed.
  auto shade = [&](int x, int y) -> Rgb {
    const std::size_t s = static_cast<std::size_t>(y) * fr.w + x;
    const int t = fr.tri[s];
    Rgb out = bg;
    if (t >= 0) {
      const float* b = &fr.bary[3 * s];
      Eigen::Vector3d n = b[0] * vn[F(t, 0)] + b[1] * vn[F(t, 1)] + b[2] * vn[F(t, 2)];
      Eigen::Vector3d nf_ = fn[t];
      if (nf_.dot(toward_viewer) < 0) n = -n, nf_ = -nf_;  // back side seen
      double l = n.norm();
      n = l > 0 ? Eigen::Vector3d(n / l) : nf_;
      Rgb c = base;
      if (!lin_colors.empty()) {
        if (nearest) {
          int k = (b[0] >= b[1] && b[0] >= b[2]) ? 0 : (b[1] >= b[2] ? 1 : 2);
          c = lin_colors[F(t, k)];
        } else {
          const Rgb &c0 = lin_colors[F(t, 0)], &c1 = lin_colors[F(t, 1)], &c2 = lin_colors[F(t, 2)];
          c = {b[0] * c0.r + b[1] * c1.r + b[2] * c2.r, b[0] * c0.g + b[1] * c1.g + b[2] * c2.g,
               b[0] * c0.b + b[1] * c1.b + b[2] * c2.b};
        }
      }
      double occ = 0;
      if (o.ambient_occlusion > 0) {
        const double z = fr.depth[s];
        double sum = 0;
        int cnt = 0;
        for (double rf : radii) {
          const double r = rf * ao_px, r_mm = rf * ao_mm;
          for (int k = 0; k < kDirs; ++k) {
            // A per-sample turn of the pattern (a fixed function of x, y)
            // trades banding for fine noise that the box filter averages.
            const double jitter = (M_PI / kDirs) * ((x * 7 + y * 13) % 9) / 9.0;
            const double ca = std::cos(jitter), sa = std::sin(jitter);
            const double ux = dir_x[k] * ca - dir_y[k] * sa, uy = dir_x[k] * sa + dir_y[k] * ca;
            int dx = static_cast<int>(std::lround(ux * r)),
                dy = static_cast<int>(std::lround(uy * r));
            int xa = x + dx, ya = y + dy, xb = x - dx, yb = y - dy;
            if (xa < 0 || ya < 0 || xa >= fr.w || ya >= fr.h || xb < 0 || yb < 0 || xb >= fr.w ||
                yb >= fr.h)
              continue;
            double za = fr.depth[static_cast<std::size_t>(ya) * fr.w + xa];
            double zb = fr.depth[static_cast<std::size_t>(yb) * fr.w + xb];
            ++cnt;
            if (!std::isfinite(za) || !std::isfinite(zb)) continue;
            double da = z - za, db = z - zb;  // > 0: neighbour nearer
            // Far-apart depths are different surfaces (silhouettes), not a valley.
            if (std::fabs(da) > 3 * r_mm || std::fabs(db) > 3 * r_mm) continue;
            // Concavity as a slope (depth over distance): facet kinks of a
            // coarse mesh stay below the threshold, sulci (slopes near 1) do not.
            const double slope = 0.5 * (da + db) / std::max(r_mm, 1e-12);
            const double u = std::clamp((slope - 0.05) / (0.45 - 0.05), 0.0, 1.0);
            sum += u * u * (3 - 2 * u);
          }
        }
        occ = cnt ? o.ambient_occlusion * std::min(1.0, 2.0 * sum / cnt) : 0;
      }
      const double vis = 1 - occ;
      const double dk = std::max(0.0, n.dot(key)), df = std::max(0.0, n.dot(fill));
      const double diffuse = k_amb * vis + (k_key * dk + k_fill * df) * (0.3 + 0.7 * vis);
      const double spec = k_spec * std::pow(std::max(0.0, n.dot(half)), shininess) * vis;
      out = {c.r * diffuse + spec, c.g * diffuse + spec, c.b * diffuse + spec};
    }
    return out;
  };

  // Box filter down to the output size, in linear light.
  Image im(o.width, o.height, 3);
  const double inv = 1.0 / (ss * ss);
#pragma omp parallel for schedule(dynamic, 4)
  for (int y = 0; y < o.height; ++y)
    for (int x = 0; x < o.width; ++x) {
      double acc[3] = {0, 0, 0};
      for (int j = 0; j < ss; ++j)
        for (int i = 0; i < ss; ++i) {
          const Rgb c = shade(x * ss + i, y * ss + j);
          acc[0] += c.r, acc[1] += c.g, acc[2] += c.b;
        }
      std::uint8_t* px = im.at(x, y);
      for (int k = 0; k < 3; ++k)
        px[k] = static_cast<std::uint8_t>(std::lround(linear_to_srgb(acc[k] * inv) * 255));
    }
  return im;
}

}  // namespace foldkit
