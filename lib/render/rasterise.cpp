// The rasteriser in named steps, in the order rasterise() runs them:
//   1. check_inputs       sizes, limits, indices
//   2. project_vertices   camera: screen position (samples, y down) and depth
//   3. bin_triangles      triangles per band of sample rows, in triangle order
//   4. setup_triangle     per triangle: winding, edge ownership, bounding box
//   5. scan_triangle      scan conversion into the z-buffer (one band)
//   6. shading            normals, lights, surface colour, crease darkening
//   7. resolve            box filter of the shaded samples to output pixels
// (Overlays, text and bars drawn on the image, are in render/overlays.hpp.)
// Every step is a function of this file so the compiler inlines the hot
// loops as before the split; the arithmetic and its order are unchanged, so
// the pixels are too.
#include "render/rasterise.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace foldkit {

namespace {

constexpr int kBand = 32;  // sample rows per work item

// The z-buffer at sample resolution.
struct Frame {
  int w = 0, h = 0;
  std::vector<float> depth;  // mm along forward; +inf where nothing is drawn
  std::vector<int> tri;      // -1 where nothing is drawn
  std::vector<float> bary;   // 3 per sample, for F(t, 0..2)
};

// ---- 1. inputs -------------------------------------------------------------

void check_inputs(const Points& V, const Tris& F, const Camera& cam, const RenderOptions& o,
                  const std::vector<Rgb>& colors) {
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
}

// ---- 2. projection -----------------------------------------------------------

// Screen positions of the vertices: sx, sy in samples (y down, origin at the
// top-left corner of the frame), sz depth in mm along the camera's forward.
struct Screen {
  std::vector<double> sx, sy, sz;
};

Screen project_vertices(const Points& V, const Camera& cam, double mm_per_sample, int w, int h) {
  const Eigen::Index nv = V.rows();
  Screen s;
  s.sx.resize(nv), s.sy.resize(nv), s.sz.resize(nv);
  for (Eigen::Index i = 0; i < nv; ++i) {
    Eigen::Vector3d p = V.row(i).transpose();
    if (!p.allFinite()) throw Error("point " + std::to_string(i) + " has a non-finite coordinate");
    s.sx[i] = (p.dot(cam.right) - cam.centre_right) / mm_per_sample + 0.5 * w;
    s.sy[i] = 0.5 * h - (p.dot(cam.up) - cam.centre_up) / mm_per_sample;
    s.sz[i] = p.dot(cam.forward);
  }
  return s;
}

// ---- 3. binning --------------------------------------------------------------

// Triangles whose screen bounding box meets each band of kBand sample rows,
// in triangle order (which fixes the z-buffer's tie rule).
std::vector<std::vector<int>> bin_triangles(const Tris& F, const Screen& s, int w, int h) {
  const int nbands = (h + kBand - 1) / kBand;
  std::vector<std::vector<int>> bins(nbands);
  for (Eigen::Index t = 0; t < F.rows(); ++t) {
    int a = F(t, 0), b = F(t, 1), c = F(t, 2);
    double y0 = std::min({s.sy[a], s.sy[b], s.sy[c]}), y1 = std::max({s.sy[a], s.sy[b], s.sy[c]});
    double x0 = std::min({s.sx[a], s.sx[b], s.sx[c]}), x1 = std::max({s.sx[a], s.sx[b], s.sx[c]});
    if (y1 < 0 || y0 > h || x1 < 0 || x0 > w) continue;
    int b0 = std::max(0, static_cast<int>(std::floor(y0)) / kBand);
    int b1 = std::min(nbands - 1, static_cast<int>(std::floor(y1)) / kBand);
    for (int k = b0; k <= b1; ++k) bins[k].push_back(static_cast<int>(t));
  }
  return bins;
}

// ---- 4. triangle setup -------------------------------------------------------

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

// One triangle ready for scan conversion within the rows [ylo, yhi).
struct TriangleSetup {
  int id[3];    // vertex indices, ordered for positive area
  int slot[3];  // column of F each id came from (barycentrics are stored by column)
  double area;  // twice the screen area, samples^2, > 0
  double ax, ay, bx, by, cx, cy;
  bool own0, own1, own2;  // edges b-c, c-a, a-b owned by this triangle
  int x0, x1, y0, y1;     // inclusive sample box, clipped to the frame and band
};

// False for triangles with zero or non-finite screen area (edge-on, nothing
// to draw).
inline bool setup_triangle(const Tris& F, int t, const Screen& s, int w, int ylo, int yhi,
                           TriangleSetup& q) {
  q.id[0] = F(t, 0), q.id[1] = F(t, 1), q.id[2] = F(t, 2);
  q.slot[0] = 0, q.slot[1] = 1, q.slot[2] = 2;
  const auto& sx = s.sx;
  const auto& sy = s.sy;
  int* id = q.id;
  double area = edge(sx[id[0]], sy[id[0]], sx[id[1]], sy[id[1]], sx[id[2]], sy[id[2]]);
  if (area == 0 || !std::isfinite(area)) return false;
  if (area < 0) std::swap(id[1], id[2]), std::swap(q.slot[1], q.slot[2]), area = -area;
  q.area = area;
  q.ax = sx[id[0]], q.ay = sy[id[0]], q.bx = sx[id[1]], q.by = sy[id[1]], q.cx = sx[id[2]],
  q.cy = sy[id[2]];
  q.own0 = owns(q.bx, q.by, q.cx, q.cy), q.own1 = owns(q.cx, q.cy, q.ax, q.ay),
  q.own2 = owns(q.ax, q.ay, q.bx, q.by);
  q.x0 = std::max(0, static_cast<int>(std::floor(std::min({q.ax, q.bx, q.cx}) - 0.5)));
  q.x1 = std::min(w - 1, static_cast<int>(std::ceil(std::max({q.ax, q.bx, q.cx}) - 0.5)));
  q.y0 = std::max(ylo, static_cast<int>(std::floor(std::min({q.ay, q.by, q.cy}) - 0.5)));
  q.y1 = std::min(yhi - 1, static_cast<int>(std::ceil(std::max({q.ay, q.by, q.cy}) - 0.5)));
  return true;
}

// ---- 5. scan conversion with the z-buffer -------------------------------------

// Writes triangle t into the samples of its box whose centres it covers and
// where it is strictly nearer than what the frame holds.
inline void scan_triangle(const TriangleSetup& q, int t, const std::vector<double>& sz, Frame& fr) {
  // Locals, not loads through q and fr: the int and float stores below could
  // otherwise alias them and force reloads in the inner loop.
  const double ax = q.ax, ay = q.ay, bx = q.bx, by = q.by, cx = q.cx, cy = q.cy;
  const double area = q.area;
  const double z0 = sz[q.id[0]], z1 = sz[q.id[1]], z2 = sz[q.id[2]];
  const int s0 = q.slot[0], s1 = q.slot[1], s2 = q.slot[2];
  const bool own0 = q.own0, own1 = q.own1, own2 = q.own2;
  const int x0 = q.x0, x1 = q.x1, y0 = q.y0, y1 = q.y1;
  const std::size_t w = static_cast<std::size_t>(fr.w);
  float* const depth = fr.depth.data();
  int* const tri = fr.tri.data();
  float* const bary = fr.bary.data();
  for (int y = y0; y <= y1; ++y) {
    const double py = y + 0.5;
    for (int x = x0; x <= x1; ++x) {
      const double px = x + 0.5;
      double w0 = edge(bx, by, cx, cy, px, py);
      double w1 = edge(cx, cy, ax, ay, px, py);
      double w2 = edge(ax, ay, bx, by, px, py);
      if (w0 < 0 || w1 < 0 || w2 < 0) continue;
      if ((w0 == 0 && !own0) || (w1 == 0 && !own1) || (w2 == 0 && !own2)) continue;
      const double b0 = w0 / area, b1 = w1 / area, b2 = w2 / area;
      const double z = b0 * z0 + b1 * z1 + b2 * z2;
      const std::size_t s = static_cast<std::size_t>(y) * w + x;
      // Strict test: among equal depths the earlier triangle stays.
      if (!(z < depth[s])) continue;
      depth[s] = static_cast<float>(z);
      tri[s] = t;
      bary[3 * s + s0] = static_cast<float>(b0);
      bary[3 * s + s1] = static_cast<float>(b1);
      bary[3 * s + s2] = static_cast<float>(b2);
    }
  }
}

// Steps 3 to 5: the z-buffer of the whole frame, bands in parallel (each
// sample is written by the one thread that owns its band).
void fill_frame(const Tris& F, const Screen& s, Frame& fr) {
  const std::vector<std::vector<int>> bins = bin_triangles(F, s, fr.w, fr.h);
  const int nbands = static_cast<int>(bins.size());
#pragma omp parallel for schedule(dynamic, 1)
  for (int band = 0; band < nbands; ++band) {
    const int ylo = band * kBand, yhi = std::min(fr.h, ylo + kBand);
    TriangleSetup q;
    for (int t : bins[band])
      if (setup_triangle(F, t, s, fr.w, ylo, yhi, q)) scan_triangle(q, t, s.sz, fr);
  }
}

// ---- 6. shading --------------------------------------------------------------

// Area-weighted unit vertex normals (accumulated in triangle order) and unit
// face normals; zero vectors stay zero.
struct Normals {
  std::vector<Eigen::Vector3d> vertex, face;
};

Normals surface_normals(const Points& V, const Tris& F) {
  const Eigen::Index nv = V.rows(), nf = F.rows();
  Normals n;
  n.vertex.assign(nv, Eigen::Vector3d::Zero());
  n.face.resize(nf);
  for (Eigen::Index t = 0; t < nf; ++t) {
    Eigen::Vector3d a = V.row(F(t, 0)).transpose(), b = V.row(F(t, 1)).transpose(),
                    c = V.row(F(t, 2)).transpose();
    Eigen::Vector3d fn = (b - a).cross(c - a);
    n.face[t] = fn;
    for (int k = 0; k < 3; ++k) n.vertex[F(t, k)] += fn;
  }
  for (auto* list : {&n.vertex, &n.face})
    for (auto& v : *list) {
      double l = v.norm();
      if (l > 0) v /= l;
    }
  return n;
}

// Lights, as directions towards them: a headlight slightly above and left
// of the viewer (key, with a highlight) and a weaker fill from the right
// and below, so that no face turned from the key is flat black.
struct Lighting {
  Eigen::Vector3d toward_viewer, key, fill, half;
  static constexpr double k_amb = 0.10, k_key = 0.85, k_fill = 0.18, k_spec = 0.10, shininess = 24;

  explicit Lighting(const Camera& cam)
      : toward_viewer(-cam.forward),
        key((toward_viewer + 0.85 * cam.up - 0.6 * cam.right).normalized()),
        fill((0.6 * toward_viewer + 0.8 * cam.right - 0.25 * cam.up).normalized()),
        half((key + toward_viewer).normalized()) {}

  // Linear-light colour of a surface of colour c with unit normal n, under
  // visibility vis (1 - occlusion).
  Rgb apply(const Rgb& c, const Eigen::Vector3d& n, double vis) const {
    const double dk = std::max(0.0, n.dot(key)), df = std::max(0.0, n.dot(fill));
    const double diffuse = k_amb * vis + (k_key * dk + k_fill * df) * (0.3 + 0.7 * vis);
    const double spec = k_spec * std::pow(std::max(0.0, n.dot(half)), shininess) * vis;
    return {c.r * diffuse + spec, c.g * diffuse + spec, c.b * diffuse + spec};
  }
};

Rgb linear(const Rgb& c) {
  return {srgb_to_linear(c.r), srgb_to_linear(c.g), srgb_to_linear(c.b)};
}

// Surface colour in linear light: uniform, interpolated per vertex, or taken
// from the vertex of largest barycentric weight (labels must not blend).
struct SurfaceColour {
  Rgb base;
  std::vector<Rgb> vertex;
  bool nearest = false;

  SurfaceColour(const Rgb& surface, const std::vector<Rgb>& colors, bool nearest_vertex)
      : base(linear(surface)), vertex(colors.size()), nearest(nearest_vertex) {
    for (std::size_t i = 0; i < colors.size(); ++i) vertex[i] = linear(colors[i]);
  }

  Rgb at(const Tris& F, int t, const float* b) const {
    if (vertex.empty()) return base;
    if (nearest) {
      int k = (b[0] >= b[1] && b[0] >= b[2]) ? 0 : (b[1] >= b[2] ? 1 : 2);
      return vertex[F(t, k)];
    }
    const Rgb &c0 = vertex[F(t, 0)], &c1 = vertex[F(t, 1)], &c2 = vertex[F(t, 2)];
    return {b[0] * c0.r + b[1] * c1.r + b[2] * c2.r, b[0] * c0.g + b[1] * c1.g + b[2] * c2.g,
            b[0] * c0.b + b[1] * c1.b + b[2] * c2.b};
  }
};

// Crease darkening: a sample deeper than both partners of an opposite pair
// of neighbours sits in a valley. Pairs cancel on planes at any slope.
struct CreaseDarkening {
  static constexpr int kDirs = 8;
  double strength;       // in [0, 1], 0 = off
  double radius_mm;      // neighbour distance at the largest radius
  double radius_sample;  // the same in samples
  double dir_x[kDirs], dir_y[kDirs];
  static constexpr double radii[3] = {0.33, 0.66, 1.0};

  CreaseDarkening(const RenderOptions& o, const Camera& cam, double mm_per_sample)
      : strength(o.ambient_occlusion),
        radius_mm(o.ao_radius_mm > 0 ? o.ao_radius_mm
                                     : 0.03 * std::max(o.width, o.height) * cam.mm_per_pixel),
        radius_sample(radius_mm / mm_per_sample) {
    for (int k = 0; k < kDirs; ++k)
      dir_x[k] = std::cos(M_PI * k / kDirs), dir_y[k] = std::sin(M_PI * k / kDirs);
  }

  // Occlusion in [0, strength] of the drawn sample (x, y).
  double at(const Frame& fr, int x, int y) const {
    if (!(strength > 0)) return 0;
    const double z = fr.depth[static_cast<std::size_t>(y) * fr.w + x];
    double sum = 0;
    int cnt = 0;
    for (double rf : radii) {
      const double r = rf * radius_sample, r_mm = rf * radius_mm;
      for (int k = 0; k < kDirs; ++k) {
        // A per-sample turn of the pattern (a fixed function of x, y)
        // trades banding for fine noise that the box filter averages.
        const double jitter = (M_PI / kDirs) * ((x * 7 + y * 13) % 9) / 9.0;
        const double ca = std::cos(jitter), sa = std::sin(jitter);
        const double ux = dir_x[k] * ca - dir_y[k] * sa, uy = dir_x[k] * sa + dir_y[k] * ca;
        int dx = static_cast<int>(std::lround(ux * r)), dy = static_cast<int>(std::lround(uy * r));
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
    return cnt ? strength * std::min(1.0, 2.0 * sum / cnt) : 0;
  }
};

// Shading of one sample (linear light); called from the box filter so no
// full-resolution colour buffer is needed.
struct Shader {
  const Frame& fr;
  const Tris& F;
  Normals normals;
  Lighting light;
  SurfaceColour colour;
  CreaseDarkening crease;
  Rgb background;

  Rgb operator()(int x, int y) const {
    const std::size_t s = static_cast<std::size_t>(y) * fr.w + x;
    const int t = fr.tri[s];
    if (t < 0) return background;
    const float* b = &fr.bary[3 * s];
    const auto& vn = normals.vertex;
    Eigen::Vector3d n = b[0] * vn[F(t, 0)] + b[1] * vn[F(t, 1)] + b[2] * vn[F(t, 2)];
    Eigen::Vector3d nf = normals.face[t];
    if (nf.dot(light.toward_viewer) < 0) n = -n, nf = -nf;  // back side seen
    double l = n.norm();
    n = l > 0 ? Eigen::Vector3d(n / l) : nf;
    const Rgb c = colour.at(F, t, b);
    return light.apply(c, n, 1 - crease.at(fr, x, y));
  }
};

// ---- 7. resolve ----------------------------------------------------------------

// Box filter of ss x ss shaded samples per output pixel, in linear light, to
// 8-bit sRGB.
template <class Shade>
Image resolve(const Shade& shade, int width, int height, int ss) {
  Image im(width, height, 3);
  const double inv = 1.0 / (ss * ss);
#pragma omp parallel for schedule(dynamic, 4)
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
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

}  // namespace

Image rasterise(const Points& V, const Tris& F, const Camera& cam, const RenderOptions& o,
                const std::vector<Rgb>& colors, bool nearest) {
  check_inputs(V, F, cam, o, colors);
  const int ss = o.supersample;
  Frame fr;
  fr.w = o.width * ss, fr.h = o.height * ss;
  const std::size_t ns = static_cast<std::size_t>(fr.w) * fr.h;
  fr.depth.assign(ns, std::numeric_limits<float>::infinity());
  fr.tri.assign(ns, -1);
  fr.bary.assign(3 * ns, 0.f);
  const double spp = cam.mm_per_pixel / ss;  // mm per sample

  const Screen screen = project_vertices(V, cam, spp, fr.w, fr.h);
  fill_frame(F, screen, fr);
  const Shader shade{fr,
                     F,
                     surface_normals(V, F),
                     Lighting(cam),
                     SurfaceColour(o.surface, colors, nearest),
                     CreaseDarkening(o, cam, spp),
                     linear(o.background)};
  return resolve(shade, o.width, o.height, ss);
}

}  // namespace foldkit
