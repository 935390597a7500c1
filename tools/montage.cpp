// montage: tiles PNG images into a labelled grid (figure panels).
#include "core/cli.hpp"
#include "core/error.hpp"
#include "render/colour_name.hpp"
#include "render/montage_layout.hpp"
#include "render/png_read.hpp"
#include "render/png_write.hpp"

namespace foldkit::cli {

namespace {
std::vector<std::string> inputs, labels, row_labels, col_labels;
std::string output, title, background = "#ffffff";
int cols = 0, padding = 8, font_scale = 2;

}  // namespace

ToolSpec spec() {
  return {"montage", "tile PNG images into a labelled grid",
          "Places the inputs row by row into a grid of --cols columns; every cell has the size "
          "of the largest input and each image is centred in its cell (alpha is composited on "
          "the background). Optional labels: one per image (under it), one per row (left), one "
          "per column (top), and a title, in the built-in 5x7 font. Writes an RGB PNG."};
}

void usage(App& app) {
  app.add_option("IMAGE", inputs, "PNG images, row by row")->required();
  add_output(app, "-o,--output", output, "output PNG ('-' = stdout)")->required();
  app.add_option("--cols,--columns", cols,
                 "columns of the grid (default: number of --col-label, else all in one row)")
      ->check(Range(1, 1000));
  app.add_option("--label", labels, "label under each image, in input order (repeatable)")
      ->take_all();
  app.add_option("--row-label", row_labels, "label left of each row (repeatable)")->take_all();
  app.add_option("--col-label", col_labels, "label above each column (repeatable)")->take_all();
  app.add_option("--title", title, "title above the grid");
  app.add_option("--padding", padding, "space between cells, pixels")
      ->check(Range(0, 1000))
      ->capture_default_str();
  app.add_option("--font-scale", font_scale, "text magnification")
      ->check(Range(1, 16))
      ->capture_default_str();
  app.add_option("--background", background, "background colour (#rrggbb, white, black)")
      ->capture_default_str();
}

void run() {
  const Rgb bg = parse_hex_colour(background, "--background");
  const MontageText text{labels, row_labels, col_labels, title};
  const int n = static_cast<int>(inputs.size());
  const MontageGrid grid = montage_grid(n, cols, text);
  std::vector<Image> images;
  for (const auto& p : inputs) images.push_back(png_read(p));
  const MontageLayout layout = montage_layout(grid, images, text, padding, font_scale);
  png_write(compose_montage(images, layout, text, bg), output);
  info("tiled " + std::to_string(n) + " images into " + std::to_string(grid.rows) + " x " +
       std::to_string(grid.cols) + " (" + std::to_string(layout.width) + " x " +
       std::to_string(layout.height) + " pixels) -> " + output);
}

}  // namespace foldkit::cli
