// montage: tiles PNG images into a labelled grid (figure panels).
#include <algorithm>
#include <cmath>

#include "core/cli.hpp"
#include "core/error.hpp"
#include "render/bitmap_font.hpp"
#include "render/png_read.hpp"
#include "render/png_write.hpp"

namespace foldkit::cli {

namespace {
std::vector<std::string> inputs, labels, row_labels, col_labels;
std::string output, title, background = "#ffffff";
int cols = 0, padding = 8, font_scale = 2;

Rgb parse_hex(const std::string& s) {
  std::string h = s[0] == '#' ? s.substr(1) : s;
  if (s == "white") h = "ffffff";
  if (s == "black") h = "000000";
  if (h.size() != 6 || h.find_first_not_of("0123456789abcdefABCDEF") != std::string::npos)
    throw UsageError("--background: '" + s + "' is not a colour (white, black, #rrggbb)");
  unsigned v = std::stoul(h, nullptr, 16);
  return {((v >> 16) & 255) / 255.0, ((v >> 8) & 255) / 255.0, (v & 255) / 255.0};
}
}  // namespace

ToolSpec spec() {
  return {"montage", "tile PNG images into a labelled grid",
          "Places the inputs row by row into a grid of --cols columns; every cell has the size "
          "of the largest input and each image is centred in its cell (alpha is composited on "
          "the background). Optional labels: one per image (under it), one per row (left), one "
          "per column (top), and a title, in the built-in 5x7 font. Writes an RGB PNG."};
}

void usage(CLI::App& app) {
  app.add_option("inputs", inputs, "PNG images, row by row")->required();
  add_output(app, "-o,--output", output, "output PNG ('-' = stdout)")->required();
  app.add_option("--cols,--columns", cols,
                 "columns of the grid (default: number of --col-label, else all in one row)")
      ->check(CLI::Range(1, 1000));
  app.add_option("--label", labels, "label under each image, in input order (repeatable)")
      ->take_all();
  app.add_option("--row-label", row_labels, "label left of each row (repeatable)")->take_all();
  app.add_option("--col-label", col_labels, "label above each column (repeatable)")->take_all();
  app.add_option("--title", title, "title above the grid");
  app.add_option("--padding", padding, "space between cells, pixels")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
  app.add_option("--font-scale", font_scale, "text magnification")
      ->check(CLI::Range(1, 16))
      ->capture_default_str();
  app.add_option("--background", background, "background colour (#rrggbb, white, black)")
      ->capture_default_str();
}

void run() {
  const Rgb bg = parse_hex(background);
  const int n = static_cast<int>(inputs.size());
  const int nc = cols > 0 ? cols : (!col_labels.empty() ? static_cast<int>(col_labels.size()) : n);
  const int nr = (n + nc - 1) / nc;
  if (!labels.empty() && static_cast<int>(labels.size()) != n)
    throw UsageError(std::to_string(labels.size()) + " --label given for " + std::to_string(n) +
                     " images");
  if (!row_labels.empty() && static_cast<int>(row_labels.size()) != nr)
    throw UsageError(std::to_string(row_labels.size()) + " --row-label given for " +
                     std::to_string(nr) + " rows");
  if (!col_labels.empty() && static_cast<int>(col_labels.size()) != nc)
    throw UsageError(std::to_string(col_labels.size()) + " --col-label given for " +
                     std::to_string(nc) + " columns");

  std::vector<Image> images;
  int cw = 0, ch = 0;
  for (const auto& p : inputs) {
    images.push_back(png_read(p));
    cw = std::max(cw, images.back().width), ch = std::max(ch, images.back().height);
  }
  const int fs = font_scale, th = 10 * fs;
  auto widest = [&](const std::vector<std::string>& v) {
    int w = 0;
    for (const auto& s : v) w = std::max(w, text_width(s, fs));
    return w;
  };
  const int left = row_labels.empty() ? 0 : widest(row_labels) + 2 * padding;
  const int top = (title.empty() ? 0 : th + padding) + (col_labels.empty() ? 0 : th + padding / 2);
  const int under = labels.empty() ? 0 : th + padding / 2;
  const long W = padding + left + static_cast<long>(nc) * (cw + padding);
  const long H = padding + top + static_cast<long>(nr) * (ch + under + padding);
  if (W > 32768 || H > 32768)
    throw Error("montage would be " + std::to_string(W) + " x " + std::to_string(H) +
                " pixels (limit 32768)");

  Image out(static_cast<int>(W), static_cast<int>(H), 3);
  auto to8 = [](double c) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(c, 0.0, 1.0) * 255));
  };
  out.fill(to8(bg.r), to8(bg.g), to8(bg.b));
  const double lum = 0.3 * bg.r + 0.59 * bg.g + 0.11 * bg.b;
  const Rgb ink = lum > 0.5 ? Rgb{0.1, 0.1, 0.1} : Rgb{0.92, 0.92, 0.92};

  int y = padding;
  if (!title.empty()) {
    draw_text(out, title, (static_cast<int>(W) - text_width(title, fs)) / 2, y, fs, ink);
    y += th + padding;
  }
  const int x0 = padding + left;
  if (!col_labels.empty()) {
    for (int c = 0; c < nc; ++c)
      draw_text(out, col_labels[c],
                x0 + c * (cw + padding) + (cw - text_width(col_labels[c], fs)) / 2, y, fs, ink);
    y += th + padding / 2;
  }
  const int grid_top = y;
  for (int i = 0; i < n; ++i) {
    const int r = i / nc, c = i % nc;
    const int cx = x0 + c * (cw + padding), cy = grid_top + r * (ch + under + padding);
    const Image& im = images[i];
    const int ox = cx + (cw - im.width) / 2, oy = cy + (ch - im.height) / 2;
    for (int yy = 0; yy < im.height; ++yy)
      for (int xx = 0; xx < im.width; ++xx) {
        const std::uint8_t* s = im.at(xx, yy);
        std::uint8_t* d = out.at(ox + xx, oy + yy);
        if (im.channels == 4) {
          // Integer compositing: deterministic, exact for alpha 0 and 255.
          const int a = s[3];
          for (int k = 0; k < 3; ++k)
            d[k] = static_cast<std::uint8_t>((s[k] * a + d[k] * (255 - a) + 127) / 255);
        } else {
          d[0] = s[0], d[1] = s[1], d[2] = s[2];
        }
      }
    if (!labels.empty())
      draw_text(out, labels[i], cx + (cw - text_width(labels[i], fs)) / 2, cy + ch + padding / 4,
                fs, ink);
  }
  for (int r = 0; r < static_cast<int>(row_labels.size()); ++r) {
    const int cy = grid_top + r * (ch + under + padding) + (ch - th) / 2;
    draw_text(out, row_labels[r], padding + left - padding - text_width(row_labels[r], fs), cy, fs,
              ink);
  }
  png_write(out, output);
  info("tiled " + std::to_string(n) + " images into " + std::to_string(nr) + " x " +
       std::to_string(nc) + " (" + std::to_string(W) + " x " + std::to_string(H) + " pixels) -> " +
       output);
}

}  // namespace foldkit::cli
