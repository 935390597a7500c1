// The figure around a rendered surface (render): colour names, colouring by
// a point array, layout and camera framing, overlays, drawable triangles.
// Expected values are worked out by hand in the comments.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "core/error.hpp"
#include "render/colour_name.hpp"
#include "render/drawable_surface.hpp"
#include "render/figure_layout.hpp"
#include "render/overlays.hpp"
#include "render/vertex_colouring.hpp"

using namespace foldkit;

namespace {
void expect_rgb(const Rgb& c, double r, double g, double b) {
  EXPECT_DOUBLE_EQ(c.r, r);
  EXPECT_DOUBLE_EQ(c.g, g);
  EXPECT_DOUBLE_EQ(c.b, b);
}
std::string usage_message(const std::function<void()>& f) {
  try {
    f();
  } catch (const UsageError& e) {
    return e.what();
  }
  return "(no UsageError)";
}
// A pixel as "r g b".
std::string px(const Image& im, int x, int y) {
  const std::uint8_t* p = im.at(x, y);
  return std::to_string(p[0]) + " " + std::to_string(p[1]) + " " + std::to_string(p[2]);
}
std::string px(const Rgb& c) {
  auto b = [](double v) { return std::to_string(std::lround(v * 255)); };
  return b(c.r) + " " + b(c.g) + " " + b(c.b);
}
}  // namespace

TEST(ColourName, NamesShortAndLongHex) {
  expect_rgb(parse_colour("white", "--x"), 1, 1, 1);
  expect_rgb(parse_colour("gray", "--x"), 0.5, 0.5, 0.5);
  // #abc doubles each digit: aa bb cc = 170 187 204.
  expect_rgb(parse_colour("#abc", "--x"), 170 / 255.0, 187 / 255.0, 204 / 255.0);
  expect_rgb(parse_colour("FF8000", "--x"), 1, 128 / 255.0, 0);
  EXPECT_EQ(usage_message([] { parse_colour("#ggg", "--background"); }),
            "--background: '#ggg' is not a colour (white, black, grey, #rgb, #rrggbb)");
  EXPECT_EQ(usage_message([] { parse_colour("", "--x"); }),
            "--x: '' is not a colour (white, black, grey, #rgb, #rrggbb)");
}

TEST(ColourName, MontageSyntaxHasNoGreyNorShortHex) {
  expect_rgb(parse_hex_colour("black", "--background"), 0, 0, 0);
  expect_rgb(parse_hex_colour("#102030", "--background"), 16 / 255.0, 32 / 255.0, 48 / 255.0);
  EXPECT_EQ(usage_message([] { parse_hex_colour("grey", "--background"); }),
            "--background: 'grey' is not a colour (white, black, #rrggbb)");
  EXPECT_EQ(usage_message([] { parse_hex_colour("#abc", "--background"); }),
            "--background: '#abc' is not a colour (white, black, #rrggbb)");
}

TEST(ColourName, InkContrastsWithTheBackground) {
  expect_rgb(ink_for({1, 1, 1}), 0.1, 0.1, 0.1);
  expect_rgb(ink_for({0, 0, 0}), 0.92, 0.92, 0.92);
  // Luma of mid grey is exactly 0.5, not above it: light ink.
  expect_rgb(ink_for({0.5, 0.5, 0.5}), 0.92, 0.92, 0.92);
  // Pure green: luma 0.59, dark ink.
  expect_rgb(ink_for({0, 1, 0}), 0.1, 0.1, 0.1);
}

TEST(VertexColouring, AutoPicksTheMapFromTheValues) {
  EXPECT_EQ(auto_colormap({-2, 0, 3}), ColorMapKind::Categorical);  // integers
  EXPECT_EQ(auto_colormap({-0.5, 0.25}), ColorMapKind::Diverging);
  EXPECT_EQ(auto_colormap({0, 0.5}), ColorMapKind::Sequential);  // no negative value
  EXPECT_EQ(auto_colormap({-0.5, -0.25}), ColorMapKind::Sequential);
}

TEST(VertexColouring, RangesPerMap) {
  // Diverging, quantile 1: the largest |value|, 4, on both sides.
  VertexColouring d = colour_vertices({-4, -1, 0.5, 2}, "auto", {}, 1.0);
  EXPECT_EQ(d.kind, ColorMapKind::Diverging);
  EXPECT_EQ(d.lo, -4);
  EXPECT_EQ(d.hi, 4);
  EXPECT_FALSE(d.nearest);
  ASSERT_EQ(d.colours.size(), 4u);
  // -4 is the map's lower end: the same colour as anything clipped below it.
  EXPECT_EQ(px(d.colours[0]), px(diverging_color(-100, -4, 4)));
  // Sequential: data range; all equal values get a range of width 1.
  VertexColouring s = colour_vertices({1.5, 3.5, 2.5}, "sequential", {}, 0.95);
  EXPECT_EQ(s.lo, 1.5);
  EXPECT_EQ(s.hi, 3.5);
  VertexColouring c = colour_vertices({2, 2}, "sequential", {}, 0.95);
  EXPECT_EQ(c.lo, 2);
  EXPECT_EQ(c.hi, 3);
  // A given range is used as is.
  VertexColouring r = colour_vertices({0.1, 0.2}, "diverging", {-1, 3}, 0.95);
  EXPECT_EQ(r.lo, -1);
  EXPECT_EQ(r.hi, 3);
  // Categorical: labels drawn unblended, range untouched.
  VertexColouring k = colour_vertices({-1, 0, 2}, "auto", {}, 0.95);
  EXPECT_EQ(k.kind, ColorMapKind::Categorical);
  EXPECT_TRUE(k.nearest);
  EXPECT_EQ(k.lo, 0);
  EXPECT_EQ(k.hi, 1);
  EXPECT_EQ(px(k.colours[2]), px(categorical_color(2)));
}

TEST(VertexColouring, ArrayLookupNamesTheProblem) {
  Mesh m;
  m.points = Points::Zero(3, 3);
  m.cells.resize(1, 3);
  m.cells << 0, 1, 2;
  m.cell_data["c"] = DataArray{1, {7}, ScalarType::Float64};
  m.point_data["p"] = DataArray{1, {1, 2, 3}, ScalarType::Float64};
  EXPECT_EQ(colour_array(m, "p", "s.vtk").values.size(), 3u);
  try {
    colour_array(m, "c", "s.vtk");
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "s.vtk: 'c' is a cell array; --color-by draws point arrays only");
  }
  try {
    colour_array(m, "nope", "s.vtk");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("s.vtk: point array 'nope' is missing"), std::string::npos)
        << e.what();
  }
}

TEST(FigureLayout, BandsAndFontScale) {
  // Height 600: font scale 600 / 300 = 2, text 20 px, title band 20 + 4,
  // colour-bar band 40 + 8.
  FigureLayout l = figure_layout(800, 600, 0, true, true);
  EXPECT_EQ(l.font_scale, 2);
  EXPECT_EQ(l.text_h, 20);
  EXPECT_EQ(l.reserved_top, 24);
  EXPECT_EQ(l.reserved_bottom, 48);
  FigureLayout s = figure_layout(100, 299, 0, false, false);
  EXPECT_EQ(s.font_scale, 1);  // at least 1
  EXPECT_EQ(s.reserved_top, 0);
  EXPECT_EQ(s.reserved_bottom, 0);
  EXPECT_EQ(figure_layout(100, 100, 5, true, false).reserved_top, 60);
}

TEST(FigureLayout, CameraFixedScaleAndFit) {
  // x in [0, 20], z in [0, 10] at y = 0. Lateral: right = -x, up = +z, so
  // the box centre is right -10, up 5.
  Points V(4, 3);
  V << 0, 0, 0, 20, 0, 0, 20, 0, 10, 0, 0, 10;
  FigureLayout l = figure_layout(800, 600, 0, true, true);  // bands 24 top, 48 bottom
  // Fixed scale 0.5 at zoom 2: 0.25 mm per pixel; shifted up by half of
  // (48 - 24) pixels: 3 mm.
  Camera c = figure_camera(View::Lateral, 0, 0, Axes::Foldkit, V, l, 0.5, 2);
  EXPECT_DOUBLE_EQ(c.mm_per_pixel, 0.25);
  EXPECT_NEAR(c.centre_right, -10, 1e-12);
  EXPECT_NEAR(c.centre_up, 5 + 3, 1e-12);
  // Fitted without bands: 20 mm across 800 (1 - 0.08) = 736 px is wider
  // than 10 mm across 552 px, so 20 / 736 mm per pixel.
  FigureLayout n = figure_layout(800, 600, 0, false, false);
  Camera f = figure_camera(View::Lateral, 0, 0, Axes::Foldkit, V, n, 0, 1);
  EXPECT_NEAR(f.mm_per_pixel, 20.0 / 736, 1e-15);
  EXPECT_NEAR(f.centre_up, 5, 1e-12);
  // With the bands, height 600 - 72 = 528 leaves the width the limit still.
  Camera b = figure_camera(View::Lateral, 0, 0, Axes::Foldkit, V, l, 0, 1);
  EXPECT_NEAR(b.mm_per_pixel, 20.0 / 736, 1e-15);
  EXPECT_NEAR(b.centre_up, 5 + 12 * 20.0 / 736, 1e-12);
}

TEST(Overlays, FillRectIsClipped) {
  Image im(4, 3, 3);
  fill_rect(im, -1, -1, 2, 2, {1, 0, 0});
  EXPECT_EQ(px(im, 0, 0), "255 0 0");
  EXPECT_EQ(px(im, 1, 1), "255 0 0");
  EXPECT_EQ(px(im, 2, 0), "0 0 0");
  EXPECT_EQ(px(im, 0, 2), "0 0 0");
  fill_rect(im, 3, 2, 10, 10, {0, 0.5, 1});  // 0.5 * 255 = 127.5 rounds to 128
  EXPECT_EQ(px(im, 3, 2), "0 128 255");
}

TEST(Overlays, ShortNumbers) {
  EXPECT_EQ(short_number(0.123456), "0.123");
  EXPECT_EQ(short_number(2), "2");
  EXPECT_EQ(short_number(1234.5), "1.23e+03");
  EXPECT_EQ(short_number(-0.5), "-0.5");
}

TEST(Overlays, ScaleBarPlacement) {
  // 100 x 50, font scale 1, no bands: 10 mm at 0.5 mm/px is 20 px, ending at
  // x = 100 - 3 = 97, centred on y = 50 - 3 = 47, 2 px thick (rows 46, 47).
  Image im(100, 50, 3);
  FigureLayout l = figure_layout(100, 50, 1, false, false);
  draw_scale_bar(im, l, 10, 0.5, {1, 1, 1});
  EXPECT_EQ(px(im, 77, 46), "255 255 255");
  EXPECT_EQ(px(im, 96, 47), "255 255 255");
  EXPECT_EQ(px(im, 76, 46), "0 0 0");
  EXPECT_EQ(px(im, 97, 46), "0 0 0");
  EXPECT_EQ(px(im, 80, 48), "0 0 0");  // below the bar
}

TEST(Overlays, ColourBarPlacement) {
  // 200 x 100, font 1, bottom band 2 * 10 + 4 = 24: bar width min(196,
  // max(60, 100)) = 100 from x = 50, top row 100 - 24 + 2 = 78, 10 rows.
  FigureLayout l = figure_layout(200, 100, 1, false, true);
  Image im(200, 100, 3);
  draw_colour_bar(im, l, ColorMapKind::Sequential, 0, 1, "v", {1, 1, 1});
  EXPECT_EQ(px(im, 50, 78), px(sequential_color(0.005, 0, 1)));  // first column's centre
  EXPECT_EQ(px(im, 149, 87), px(sequential_color(0.995, 0, 1)));
  EXPECT_EQ(px(im, 49, 78), "0 0 0");
  EXPECT_EQ(px(im, 150, 78), "0 0 0");
  EXPECT_EQ(px(im, 50, 77), "0 0 0");
  EXPECT_EQ(px(im, 50, 88), "0 0 0");
  // Categorical: 13 swatches of 100 / 13 = 7 px, each 1 px narrower (gap).
  Image k(200, 100, 3);
  draw_colour_bar(k, l, ColorMapKind::Categorical, 0, 1, "band", {1, 1, 1});
  EXPECT_EQ(px(k, 50, 78), px(categorical_color(-6)));
  EXPECT_EQ(px(k, 55, 78), px(categorical_color(-6)));
  EXPECT_EQ(px(k, 56, 78), "0 0 0");
  EXPECT_EQ(px(k, 57, 78), px(categorical_color(-5)));
  EXPECT_EQ(px(k, 50 + 12 * 7, 87), px(categorical_color(6)));
}

TEST(DrawableSurface, TrianglesOfSurfacesAndTetMeshes) {
  Mesh tet;
  tet.points.resize(4, 3);
  tet.points << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  tet.cells.resize(1, 4);
  tet.cells << 0, 1, 2, 3;
  EXPECT_EQ(drawable_triangles(tet, "t").rows(), 4);  // a tet's four faces
  Mesh tri = tet;
  tri.cells.resize(2, 3);
  tri.cells << 0, 1, 2, 0, 2, 3;
  Tris F = drawable_triangles(tri, "s");
  ASSERT_EQ(F.rows(), 2);
  EXPECT_EQ(F(1, 2), 3);
  Mesh empty = tri;
  empty.cells.resize(0, 3);
  EXPECT_THROW(
      {
        try {
          drawable_triangles(empty, "e.vtk");
        } catch (const Error& e) {
          EXPECT_STREQ(e.what(), "e.vtk: the surface has no triangles");
          throw;
        }
      },
      Error);
  Mesh lines = tri;
  lines.cells.resize(1, 2);
  lines.cells << 0, 1;
  EXPECT_THROW(drawable_triangles(lines, "l"), Error);
}
