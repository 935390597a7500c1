// render: draws a triangle surface to PNG with the built-in software
// rasteriser (no display, no external renderer).
#include "core/cli.hpp"
#include "core/error.hpp"
#include "io/mesh_io.hpp"
#include "render/colour_name.hpp"
#include "render/drawable_surface.hpp"
#include "render/figure_layout.hpp"
#include "render/overlays.hpp"
#include "render/png_write.hpp"
#include "render/rasterise.hpp"
#include "render/vertex_colouring.hpp"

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

void usage(App& app) {
  app.add_option("MESH", input, "surface or tet mesh to draw ('-' = stdin)")->required();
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
      ->check(Range(1, 8192))
      ->capture_default_str();
  app.add_option("--height", height, "image height, pixels")
      ->check(Range(1, 8192))
      ->capture_default_str();
  app.add_option("--supersample", supersample, "anti-aliasing samples per pixel along each axis")
      ->check(Range(1, 8))
      ->capture_default_str();
  app.add_option("--zoom", zoom,
                 "magnification relative to fitting the frame (or to --fixed-scale)")
      ->check(PositiveNumber)
      ->capture_default_str();
  app.add_option("--fixed-scale", fixed_scale,
                 "MM_PER_PIXEL: draw at this scale, centred, instead of fitting")
      ->check(PositiveNumber);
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
      ->check(Range(0.5, 1.0))
      ->capture_default_str();
  app.add_option("--background", background, "background colour (white, black, grey, #rrggbb)")
      ->capture_default_str();
  app.add_option("--surface-color", surface_color, "surface colour without --color-by")
      ->capture_default_str();
  app.add_option("--ao", ao, "strength of crease darkening (ambient occlusion), 0 = off")
      ->check(Range(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--title", title, "text drawn at the top left (built-in 5x7 font, ASCII)");
  app.add_option("--font-scale", font_scale, "text magnification (0: from the image height)")
      ->check(Range(0, 16))
      ->capture_default_str();
  app.add_flag("--colorbar", colorbar, "draw a colour bar with its range under the surface");
  app.add_option("--scale-bar", scale_bar_mm, "draw a scale bar of this length, mm, bottom right")
      ->check(PositiveNumber);
}

void run() {
  const View view = parse_view(view_name);
  const Axes axes = parse_axes(axes_name);
  RenderOptions opts;
  opts.width = width, opts.height = height, opts.supersample = supersample;
  opts.background = parse_colour(background, "--background");
  opts.surface = parse_colour(surface_color, "--surface-color");
  opts.ambient_occlusion = ao;
  if (range.size() == 2 && !(range[0] < range[1]))
    throw UsageError("--range: MIN must be below MAX");
  if (!color_by.empty() && colormap_name != "auto") parse_colormap(colormap_name);

  const Mesh m = read_mesh(input);
  const Tris F = drawable_triangles(m, input);
  VertexColouring col;
  if (!color_by.empty())
    col = colour_vertices(colour_array(m, color_by, input).values, colormap_name, range,
                          clip_quantile);

  const FigureLayout layout =
      figure_layout(width, height, font_scale, !title.empty(), colorbar && !color_by.empty());
  const Camera cam =
      figure_camera(view, azimuth, elevation, axes, m.points, layout, fixed_scale, zoom);
  Image im = rasterise(m.points, F, cam, opts, col.colours, col.nearest);

  const Rgb ink = ink_for(opts.background);
  if (!title.empty()) draw_title(im, layout, title, ink);
  if (layout.reserved_bottom > 0)
    draw_colour_bar(im, layout, col.kind, col.lo, col.hi, color_by, ink);
  if (scale_bar_mm > 0) draw_scale_bar(im, layout, scale_bar_mm, cam.mm_per_pixel, ink);
  png_write(im, output);
  info("drew " + std::to_string(F.rows()) + " triangles, " + view_name + " view, " +
       short_number(cam.mm_per_pixel) + " mm per pixel -> " + output);
}

}  // namespace foldkit::cli
