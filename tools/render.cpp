// render: draws a triangle surface to PNG with the built-in software
// rasteriser (no display, no external renderer).
#include <cmath>
#include <sstream>

#include "core/cli.hpp"
#include "core/error.hpp"
#include "io/mesh_io.hpp"
#include "mesh/boundary.hpp"
#include "render/bitmap_font.hpp"
#include "render/colormap.hpp"
#include "render/png_write.hpp"
#include "render/rasterise.hpp"

namespace foldkit::cli {

namespace {
std::string input, output, view_name = "lateral", axes_name = "foldkit", color_by,
                           colormap_name = "auto", title;
std::string background = "white", surface_color = "#ccc4b8";
std::vector<double> range;
int width = 800, height = 600, supersample = 3, font_scale = 0;
double zoom = 1, fixed_scale = 0, azimuth = 0, elevation = 0, ao = 0.7, clip_quantile = 0.95;
double scale_bar_mm = 0;
bool colorbar = false;

Rgb parse_color(const std::string& s, const std::string& option) {
  if (s == "white") return {1, 1, 1};
  if (s == "black") return {0, 0, 0};
  if (s == "grey" || s == "gray") return {0.5, 0.5, 0.5};
  std::string h = s[0] == '#' ? s.substr(1) : s;
  if (h.size() == 3) h = {h[0], h[0], h[1], h[1], h[2], h[2]};
  if (h.size() != 6 || h.find_first_not_of("0123456789abcdefABCDEF") != std::string::npos)
    throw UsageError(option + ": '" + s + "' is not a colour (white, black, grey, #rgb, #rrggbb)");
  unsigned v = std::stoul(h, nullptr, 16);
  return {((v >> 16) & 255) / 255.0, ((v >> 8) & 255) / 255.0, (v & 255) / 255.0};
}

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

void fill_rect(Image& im, int x0, int y0, int x1, int y1, Rgb c) {
  for (int y = std::max(0, y0); y < std::min(im.height, y1); ++y)
    for (int x = std::max(0, x0); x < std::min(im.width, x1); ++x) {
      std::uint8_t* p = im.at(x, y);
      p[0] = static_cast<std::uint8_t>(std::lround(c.r * 255));
      p[1] = static_cast<std::uint8_t>(std::lround(c.g * 255));
      p[2] = static_cast<std::uint8_t>(std::lround(c.b * 255));
    }
}
}  // namespace

ToolSpec spec() {
  return {"render", "draw a triangle surface to PNG (software rasteriser, no display)",
          "Reads a surface (.vtu .vtk .gii .stl .off; a tet mesh is drawn by its boundary) and "
          "writes an RGB PNG. Orthographic camera presets on fixed anatomical axes: +x anterior "
          "(the longitudinal axis), +y left, +z superior (--axes ras for RAS inputs). lateral = "
          "seen from the left (anterior "
          "on the left of the image), medial = from the right, dorsal = from above (anterior up), "
          "ventral = from below, frontal = from the front, occipital = from behind.\n"
          "The surface fills the frame by default; --fixed-scale draws a series (e.g. a growing "
          "brain) at one scale. --color-by colours by a point array: signed data with a "
          "blue-white-red map and a symmetric range clipping the top 5% of |values|, integer "
          "labels (SPANGY dominant_band) with a categorical map (light = positive/gyral, dark = "
          "negative/sulcal, hue = |band|). Output bytes do not depend on --threads."};
}

void usage(CLI::App& app) {
  app.add_option("input", input, "surface or tet mesh to draw ('-' = stdin)")->required();
  add_output(app, "-o,--output", output, "output PNG ('-' = stdout)")->required();
  app.add_option("--view", view_name,
                 "camera preset: lateral medial dorsal ventral frontal occipital")
      ->capture_default_str();
  app.add_option("--axes", axes_name,
                 "anatomical frame of the input: foldkit (+x anterior, +y "
                 "left, +z superior) or ras (+x right, +y anterior, +z superior)")
      ->capture_default_str();
  app.add_option("--azimuth", azimuth, "turn the camera about the image's vertical axis, degrees")
      ->capture_default_str();
  app.add_option("--elevation", elevation, "raise the camera, degrees")->capture_default_str();
  app.add_option("--width", width, "image width, pixels")
      ->check(CLI::Range(1, 8192))
      ->capture_default_str();
  app.add_option("--height", height, "image height, pixels")
      ->check(CLI::Range(1, 8192))
      ->capture_default_str();
  app.add_option("--supersample", supersample, "anti-aliasing samples per pixel along each axis")
      ->check(CLI::Range(1, 8))
      ->capture_default_str();
  app.add_option("--zoom", zoom,
                 "magnification relative to fitting the frame (or to --fixed-scale)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--fixed-scale", fixed_scale,
                 "MM_PER_PIXEL: draw at this scale, centred, instead of fitting")
      ->check(CLI::PositiveNumber);
  app.add_option("--color-by", color_by, "point array to colour by (1 component)");
  app.add_option("--colormap", colormap_name,
                 "auto, diverging, sequential or categorical (auto: "
                 "categorical for integer labels, diverging for signed data, else sequential)")
      ->capture_default_str();
  app.add_option("--range", range,
                 "MIN MAX of the colour map (default: symmetric clipped range "
                 "for diverging, data range for sequential)")
      ->expected(2);
  app.add_option("--clip-quantile", clip_quantile,
                 "quantile of |values| at which the default "
                 "symmetric range clips")
      ->check(CLI::Range(0.5, 1.0))
      ->capture_default_str();
  app.add_option("--background", background, "background colour (white, black, grey, #rrggbb)")
      ->capture_default_str();
  app.add_option("--surface-color", surface_color, "surface colour without --color-by")
      ->capture_default_str();
  app.add_option("--ao", ao, "strength of crease darkening (ambient occlusion), 0 = off")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--title", title, "text drawn at the top left (built-in 5x7 font, ASCII)");
  app.add_option("--font-scale", font_scale, "text magnification (0: from the image height)")
      ->check(CLI::Range(0, 16))
      ->capture_default_str();
  app.add_flag("--colorbar", colorbar, "draw a colour bar with its range under the surface");
  app.add_option("--scale-bar", scale_bar_mm, "draw a scale bar of this length, mm, bottom right")
      ->check(CLI::PositiveNumber);
}

void run() {
  const View view = parse_view(view_name);
  const Axes axes = parse_axes(axes_name);
  const Rgb bg = parse_color(background, "--background");
  RenderOptions opts;
  opts.width = width, opts.height = height, opts.supersample = supersample;
  opts.background = bg;
  opts.surface = parse_color(surface_color, "--surface-color");
  opts.ambient_occlusion = ao;
  if (range.size() == 2 && !(range[0] < range[1]))
    throw UsageError("--range: MIN must be below MAX");
  if (!color_by.empty() && colormap_name != "auto") parse_colormap(colormap_name);

  Mesh m = read_mesh(input);
  Tris F;
  if (m.is_tet()) {
    F = boundary_faces(Tets(m.cells));
  } else if (m.is_surface()) {
    F = Tris(m.cells);
  } else {
    throw Error(input + ": no triangles or tetrahedra to draw");
  }
  if (F.rows() == 0) throw Error(input + ": the surface has no triangles");

  std::vector<Rgb> colors;
  bool nearest = false;
  ColorMapKind kind = ColorMapKind::Diverging;
  double lo = 0, hi = 1;
  if (!color_by.empty()) {
    if (!m.point_data.count(color_by) && m.cell_data.count(color_by))
      throw Error(input + ": '" + color_by +
                  "' is a cell array; --color-by draws point arrays only");
    const DataArray& a =
        with_context(input, [&]() -> const DataArray& { return m.point_array(color_by, 1); });
    if (colormap_name == "auto") {
      bool signed_data = false, positive = false;
      for (double v : a.values) signed_data |= v<0, positive |= v> 0;
      kind = looks_categorical(a.values) ? ColorMapKind::Categorical
             : (signed_data && positive) ? ColorMapKind::Diverging
                                         : ColorMapKind::Sequential;
    } else {
      kind = parse_colormap(colormap_name);
    }
    if (range.size() == 2) {
      lo = range[0], hi = range[1];
    } else if (kind == ColorMapKind::Diverging) {
      hi = symmetric_clip_range(a.values, clip_quantile), lo = -hi;
    } else if (kind == ColorMapKind::Sequential) {
      lo = *std::min_element(a.values.begin(), a.values.end());
      hi = *std::max_element(a.values.begin(), a.values.end());
      if (!(lo < hi)) hi = lo + 1;
    }
    colors.resize(a.values.size());
    for (std::size_t i = 0; i < colors.size(); ++i)
      colors[i] = kind == ColorMapKind::Categorical ? categorical_color(a.values[i])
                  : kind == ColorMapKind::Diverging ? diverging_color(a.values[i], lo, hi)
                                                    : sequential_color(a.values[i], lo, hi);
    nearest = kind == ColorMapKind::Categorical;
  }

  const int fs = font_scale > 0 ? font_scale : std::max(1, height / 300);
  const int text_h = 10 * fs;
  Camera cam = view_camera(view, azimuth, elevation, axes);
  // Leave room for the title and the colour bar when fitting.
  const int reserved_top = title.empty() ? 0 : text_h + 2 * fs;
  const int reserved_bottom = colorbar && !color_by.empty() ? 2 * text_h + 4 * fs : 0;
  if (fixed_scale > 0) {
    centre_camera(cam, m.points);
    cam.mm_per_pixel = fixed_scale / zoom;
  } else {
    fit_camera(cam, m.points, width, std::max(1, height - reserved_top - reserved_bottom), 0.04,
               zoom);
  }
  // Shift the picture to the middle of the free area.
  cam.centre_up += 0.5 * (reserved_bottom - reserved_top) * cam.mm_per_pixel;

  Image im = rasterise(m.points, F, cam, opts, colors, nearest);

  const double lum = 0.3 * bg.r + 0.59 * bg.g + 0.11 * bg.b;
  const Rgb ink = lum > 0.5 ? Rgb{0.1, 0.1, 0.1} : Rgb{0.92, 0.92, 0.92};
  if (!title.empty()) draw_text(im, title, 2 * fs, 2 * fs, fs, ink);
  if (reserved_bottom > 0) {
    const int bw = std::min(width - 4 * fs, std::max(60, width / 2));
    const int x0 = (width - bw) / 2, y0 = height - reserved_bottom + 2 * fs;
    if (kind == ColorMapKind::Categorical) {
      // One swatch per label from -6 to 6.
      const int nlab = 13, sw = bw / nlab;
      for (int k = 0; k < nlab; ++k) {
        int label = k - 6;
        fill_rect(im, x0 + k * sw, y0, x0 + (k + 1) * sw - fs, y0 + text_h,
                  categorical_color(label));
        std::string s = std::to_string(label);
        draw_text(im, s, x0 + k * sw + (sw - fs - text_width(s, fs)) / 2, y0 + text_h + fs, fs,
                  ink);
      }
    } else {
      for (int x = 0; x < bw; ++x) {
        double v = lo + (hi - lo) * (x + 0.5) / bw;
        Rgb c = kind == ColorMapKind::Diverging ? diverging_color(v, lo, hi)
                                                : sequential_color(v, lo, hi);
        fill_rect(im, x0 + x, y0, x0 + x + 1, y0 + text_h, c);
      }
      std::string l = fmt(lo), h = fmt(hi), name = color_by;
      draw_text(im, l, x0, y0 + text_h + fs, fs, ink);
      draw_text(im, h, x0 + bw - text_width(h, fs), y0 + text_h + fs, fs, ink);
      draw_text(im, name, x0 + (bw - text_width(name, fs)) / 2, y0 + text_h + fs, fs, ink);
    }
  }
  if (scale_bar_mm > 0) {
    int len = static_cast<int>(std::lround(scale_bar_mm / cam.mm_per_pixel));
    std::string s = fmt(scale_bar_mm) + " mm";
    int x1 = width - 3 * fs, x0 = x1 - len, y1 = height - 3 * fs - reserved_bottom;
    fill_rect(im, x0, y1 - fs, x1, y1 + fs, ink);
    draw_text(im, s, x1 - std::max(len, text_width(s, fs)), y1 - fs - text_h, fs, ink);
  }
  png_write(im, output);
  info("drew " + std::to_string(F.rows()) + " triangles, " + view_name + " view, " +
       fmt(cam.mm_per_pixel) + " mm per pixel -> " + output);
}

}  // namespace foldkit::cli
