// Software rasteriser: exact coverage, occlusion, view conventions,
// determinism across thread counts; colour maps; bitmap font.
#include <gtest/gtest.h>
#include <omp.h>

#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <map>

#include "core/error.hpp"
#include "render/bitmap_font.hpp"
#include "render/colormap.hpp"
#include "render/rasterise.hpp"

using namespace foldkit;

namespace {

RenderOptions flat_options(int w, int h, int ss = 1) {
  RenderOptions o;
  o.width = w, o.height = h, o.supersample = ss;
  o.background = {0, 0, 0};
  o.surface = {1, 1, 1};
  o.ambient_occlusion = 0;
  return o;
}

long covered(const Image& im) {
  long n = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      const std::uint8_t* p = im.at(x, y);
      n += (p[0] | p[1] | p[2]) != 0;
    }
  return n;
}

// Square of side `side` mm in the plane y = 0 (facing the lateral camera),
// centred at (cx, 0, cz), as two triangles.
void square(Points& V, Tris& F, double side, double cx = 0, double cz = 0) {
  const double h = side / 2;
  V.resize(4, 3);
  V << cx - h, 0, cz - h, cx + h, 0, cz - h, cx + h, 0, cz + h, cx - h, 0, cz + h;
  F.resize(2, 3);
  F << 0, 1, 2, 0, 2, 3;
}

Camera fixed(View v, double mm_per_pixel) {
  Camera c = view_camera(v);
  c.mm_per_pixel = mm_per_pixel;
  return c;
}

// Unit icosphere-like sphere by subdividing an octahedron (no shared code).
void sphere(Points& V, Tris& F, int levels, double radius) {
  std::vector<Eigen::Vector3d> P = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                    {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
  std::vector<std::array<int, 3>> T = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                                       {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto m = [&](int a, int b) {
      auto k = std::minmax(a, b);
      auto it = mid.find(k);
      if (it != mid.end()) return it->second;
      P.push_back((P[a] + P[b]).normalized());
      return mid[k] = static_cast<int>(P.size()) - 1;
    };
    std::vector<std::array<int, 3>> N;
    for (auto [a, b, c] : T) {
      int ab = m(a, b), bc = m(b, c), ca = m(c, a);
      N.push_back({a, ab, ca}), N.push_back({b, bc, ab}), N.push_back({c, ca, bc});
      N.push_back({ab, bc, ca});
    }
    T = N;
  }
  V.resize(P.size(), 3);
  for (std::size_t i = 0; i < P.size(); ++i) V.row(i) = radius * P[i].transpose();
  F.resize(T.size(), 3);
  for (std::size_t i = 0; i < T.size(); ++i) F.row(i) << T[i][0], T[i][1], T[i][2];
}

}  // namespace

TEST(Rasterise, SquareFacingTheCameraCoversExactlyItsPixels) {
  Points V;
  Tris F;
  square(V, F, 10);  // 10 mm at 0.1 mm/pixel: 100 x 100 of 200 x 200 pixels
  Image im = rasterise(V, F, fixed(View::Lateral, 0.1), flat_options(200, 200));
  EXPECT_EQ(covered(im), 100 * 100);
  // Fraction with supersampling: a square of 10.5 mm covers 105^2 pixels'
  // worth of samples; count by brightness.
  square(V, F, 10.5);
  Image ss = rasterise(V, F, fixed(View::Lateral, 0.1), flat_options(200, 200, 4));
  EXPECT_GT(covered(ss), 105 * 105 - 1);  // partially covered border pixels included
  EXPECT_LT(covered(ss), 107 * 107);
}

TEST(Rasterise, EdgesThroughSampleCentresAreOwnedByExactlyOneSide) {
  Points V;
  Tris F;
  // Edges at pixel centres: 10.1 mm square at 0.1 mm/pixel spans 101 pixel
  // widths with both edges on centres; the tie rule keeps one of each pair.
  square(V, F, 10.1);
  Image im = rasterise(V, F, fixed(View::Lateral, 0.1), flat_options(201, 201));
  EXPECT_EQ(covered(im), 101 * 101);
}

TEST(Rasterise, NearTriangleOccludesFarOneInAnyOrder) {
  // Lateral camera looks along -y: larger y is nearer.
  Points V(6, 3);
  V << -5, 1, -5, 5, 1, -5, 0, 1, 5,    // near (y = 1)
      -5, -1, -5, 5, -1, -5, 0, -1, 5;  // far (y = -1)
  std::vector<Rgb> colors = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {1, 0, 0}, {1, 0, 0}, {1, 0, 0}};
  for (int order = 0; order < 2; ++order) {
    Tris F(2, 3);
    if (order == 0)
      F << 0, 1, 2, 3, 4, 5;
    else
      F << 3, 4, 5, 0, 1, 2;
    Image im = rasterise(V, F, fixed(View::Lateral, 0.1), flat_options(160, 160), colors);
    const std::uint8_t* p = im.at(80, 80);
    EXPECT_GT(p[2], 100) << "order " << order;
    EXPECT_GT(p[2], p[0] + 100) << "order " << order;  // red only from the white highlight
  }
}

TEST(Rasterise, ViewPresetsFollowTheAnatomicalAxes) {
  // A small square at +x (anterior) and +z (superior).
  Points V;
  Tris F;
  square(V, F, 2, 10, 10);
  Image lat = rasterise(V, F, fixed(View::Lateral, 0.2), flat_options(200, 200));
  EXPECT_GT(covered(lat), 0);
  // Lateral: anterior on the left, superior up.
  EXPECT_NE(lat.at(50, 50)[0], 0);
  // Medial: anterior on the right.
  Image med = rasterise(V, F, fixed(View::Medial, 0.2), flat_options(200, 200));
  EXPECT_NE(med.at(150, 50)[0], 0);
  // Dorsal: anterior up; a square in the z = 0 plane at +x, +y (left).
  Points H(4, 3);
  H << 9, 9, 0, 11, 9, 0, 11, 11, 0, 9, 11, 0;
  Image dor = rasterise(H, F, fixed(View::Dorsal, 0.2), flat_options(200, 200));
  EXPECT_NE(dor.at(50, 50)[0], 0);  // anterior up, left hemisphere on the image's left
  Image ven = rasterise(H, F, fixed(View::Ventral, 0.2), flat_options(200, 200));
  EXPECT_NE(ven.at(150, 50)[0], 0);
}

TEST(Rasterise, RasAxesPutAnteriorOnY) {
  // RAS: left is -x, so the lateral (left) camera looks along +x; anterior
  // (+y) is on the image's left, i.e. right = -y.
  Camera c = view_camera(View::Lateral, 0, 0, Axes::Ras);
  EXPECT_NEAR(c.forward.x(), 1, 1e-12);
  EXPECT_NEAR(c.right.y(), -1, 1e-12);
  EXPECT_NEAR(c.up.z(), 1, 1e-12);
  Camera d = view_camera(View::Dorsal, 0, 0, Axes::Ras);
  EXPECT_NEAR(d.up.y(), 1, 1e-12);
  EXPECT_NEAR(d.right.x(), 1, 1e-12);  // subject's right on the image's right
  // Orbiting keeps the frame orthonormal and right-handed.
  Camera e = view_camera(View::Frontal, 30, 20);
  EXPECT_NEAR(e.right.cross(e.up).dot(-e.forward), 1, 1e-12);
  EXPECT_NEAR(e.right.dot(e.up), 0, 1e-12);
  EXPECT_THROW(parse_axes("lps"), UsageError);
}

TEST(Rasterise, FitCameraFramesTheSurfaceWithTheMargin) {
  Points V;
  Tris F;
  sphere(V, F, 3, 30);
  Camera c = view_camera(View::Lateral);
  fit_camera(c, V, 400, 300, 0.05, 1);
  // Height limits: 60 mm over 300 * 0.9 pixels.
  EXPECT_NEAR(c.mm_per_pixel, 60.0 / 270, 1e-12);
  Image im = rasterise(V, F, c, flat_options(400, 300));
  const double disk = M_PI * 135 * 135;  // radius 135 pixels
  EXPECT_NEAR(covered(im) / disk, 1.0, 0.02);
}

TEST(Rasterise, SameBytesForAnyThreadCount) {
  Points V;
  Tris F;
  sphere(V, F, 4, 25);
  for (Eigen::Index i = 0; i < V.rows(); ++i) V(i, 0) *= 1.4 + 0.05 * std::sin(7 * V(i, 2));
  std::vector<Rgb> colors(V.rows());
  for (Eigen::Index i = 0; i < V.rows(); ++i) colors[i] = diverging_color(V(i, 2), -25, 25);
  Camera c = view_camera(View::Lateral, 20, 15);
  RenderOptions o;
  o.width = 300, o.height = 200;
  fit_camera(c, V, o.width, o.height);
  int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  Image a = rasterise(V, F, c, o, colors);
  omp_set_num_threads(2);
  Image b = rasterise(V, F, c, o, colors);
  omp_set_num_threads(3);
  Image d = rasterise(V, F, c, o, colors, true);
  omp_set_num_threads(1);
  Image e = rasterise(V, F, c, o, colors, true);
  omp_set_num_threads(saved);
  EXPECT_EQ(a.pixels, b.pixels);
  EXPECT_EQ(d.pixels, e.pixels);
}

TEST(Rasterise, ShadingIsBrighterFacingTheLight) {
  // Sphere under the headlight: the centre (facing the viewer) is brighter
  // than a point near the silhouette.
  Points V;
  Tris F;
  sphere(V, F, 4, 30);
  Camera c = view_camera(View::Lateral);
  RenderOptions o = flat_options(200, 200, 2);
  fit_camera(c, V, 200, 200, 0.05);
  Image im = rasterise(V, F, c, o);
  EXPECT_GT(im.at(95, 95)[0], im.at(185, 100)[0] + 40);
}

TEST(Rasterise, BadInputsAreErrors) {
  Points V;
  Tris F;
  square(V, F, 1);
  F(1, 2) = 9;
  EXPECT_THROW(rasterise(V, F, fixed(View::Lateral, 0.1), flat_options(10, 10)), Error);
  square(V, F, 1);
  V(0, 0) = std::nan("");
  EXPECT_THROW(rasterise(V, F, fixed(View::Lateral, 0.1), flat_options(10, 10)), Error);
  EXPECT_THROW(parse_view("sideways"), UsageError);
  square(V, F, 1);
  RenderOptions huge = flat_options(8000, 8000, 8);
  EXPECT_THROW(rasterise(V, F, fixed(View::Lateral, 0.1), huge), Error);
}

TEST(ColorMap, DivergingIsCentredAndClipped) {
  Rgb mid = diverging_color(0, -2, 2), lo = diverging_color(-2, -2, 2),
      hi = diverging_color(2, -2, 2);
  EXPECT_NEAR(mid.r, 0xf7 / 255.0, 1e-12);
  EXPECT_NEAR(mid.b, 0xf7 / 255.0, 1e-12);
  EXPECT_GT(lo.b, lo.r);  // negative is blue
  EXPECT_GT(hi.r, hi.b);  // positive is red
  Rgb beyond = diverging_color(50, -2, 2);
  EXPECT_EQ(beyond.r, hi.r);
  EXPECT_THROW(diverging_color(0, 1, 1), Error);
}

TEST(ColorMap, SymmetricClipRange) {
  std::vector<double> v;
  for (int i = 1; i <= 100; ++i) v.push_back(i % 2 ? i : -i);
  EXPECT_DOUBLE_EQ(symmetric_clip_range(v, 0.98), 98);
  EXPECT_DOUBLE_EQ(symmetric_clip_range(v, 1.0), 100);
  EXPECT_DOUBLE_EQ(symmetric_clip_range({0, 0}, 0.98), 1);
}

TEST(ColorMap, CategoricalLabelsAreDistinct) {
  std::vector<Rgb> seen;
  for (int k = -7; k <= 7; ++k) {
    Rgb c = categorical_color(k);
    for (const Rgb& s : seen)
      EXPECT_GT(std::fabs(s.r - c.r) + std::fabs(s.g - c.g) + std::fabs(s.b - c.b), 0.05) << k;
    seen.push_back(c);
  }
  EXPECT_TRUE(looks_categorical({-6, 0, 3, 6}));
  EXPECT_FALSE(looks_categorical({0.5, 1}));
  for (double c : {0.0, 0.01, 0.2, 0.5, 1.0})
    EXPECT_NEAR(linear_to_srgb(srgb_to_linear(c)), c, 1e-12);
}

TEST(BitmapFont, MeasuresAndDraws) {
  EXPECT_EQ(text_width("AB", 1), 11);
  EXPECT_EQ(text_width("AB", 2), 22);
  EXPECT_EQ(text_height("A\nB", 1), 20);
  Image im(40, 20, 3);
  draw_text(im, "H", 0, 0, 1, {1, 1, 1});
  // H: full left and right columns over rows 1..7 (one blank row on top).
  for (int y = 1; y <= 7; ++y) {
    EXPECT_EQ(im.at(0, y)[0], 255) << y;
    EXPECT_EQ(im.at(4, y)[0], 255) << y;
  }
  EXPECT_EQ(im.at(2, 1)[0], 0);
  EXPECT_EQ(im.at(2, 4)[0], 255);  // the bar
}
