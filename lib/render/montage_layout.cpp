#include "render/montage_layout.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "render/bitmap_font.hpp"
#include "render/colour_name.hpp"

namespace foldkit {

namespace {
void check_count(std::size_t given, int want, const char* option, const char* what) {
  if (given != 0 && static_cast<int>(given) != want)
    throw UsageError(std::to_string(given) + " " + option + " given for " + std::to_string(want) +
                     " " + what);
}
}  // namespace

MontageGrid montage_grid(int n, int cols, const MontageText& t) {
  MontageGrid g;
  g.cols = cols > 0 ? cols : (!t.col_labels.empty() ? static_cast<int>(t.col_labels.size()) : n);
  g.rows = (n + g.cols - 1) / g.cols;
  check_count(t.labels.size(), n, "--label", "images");
  check_count(t.row_labels.size(), g.rows, "--row-label", "rows");
  check_count(t.col_labels.size(), g.cols, "--col-label", "columns");
  return g;
}

MontageLayout montage_layout(const MontageGrid& grid, const std::vector<Image>& images,
                             const MontageText& t, int padding, int font_scale) {
  MontageLayout l;
  l.grid = grid;
  l.padding = padding, l.font_scale = font_scale, l.text_h = 10 * font_scale;
  for (const Image& im : images)
    l.cell_w = std::max(l.cell_w, im.width), l.cell_h = std::max(l.cell_h, im.height);
  int widest = 0;
  for (const auto& s : t.row_labels) widest = std::max(widest, text_width(s, font_scale));
  const int th = l.text_h;
  l.left = t.row_labels.empty() ? 0 : widest + 2 * padding;
  l.top = (t.title.empty() ? 0 : th + padding) + (t.col_labels.empty() ? 0 : th + padding / 2);
  l.under = t.labels.empty() ? 0 : th + padding / 2;
  l.grid_top = padding + l.top;
  l.width = padding + l.left + static_cast<long>(grid.cols) * (l.cell_w + padding);
  l.height = padding + l.top + static_cast<long>(grid.rows) * (l.cell_h + l.under + padding);
  if (l.width > 32768 || l.height > 32768)
    throw Error("montage would be " + std::to_string(l.width) + " x " + std::to_string(l.height) +
                " pixels (limit 32768)");
  return l;
}

void blit(Image& dst, const Image& src, int ox, int oy) {
  for (int yy = 0; yy < src.height; ++yy)
    for (int xx = 0; xx < src.width; ++xx) {
      const std::uint8_t* s = src.at(xx, yy);
      std::uint8_t* d = dst.at(ox + xx, oy + yy);
      if (src.channels == 4) {
        // Integer compositing: deterministic, exact for alpha 0 and 255.
        const int a = s[3];
        for (int k = 0; k < 3; ++k)
          d[k] = static_cast<std::uint8_t>((s[k] * a + d[k] * (255 - a) + 127) / 255);
      } else {
        d[0] = s[0], d[1] = s[1], d[2] = s[2];
      }
    }
}

Image compose_montage(const std::vector<Image>& images, const MontageLayout& l,
                      const MontageText& t, Rgb bg) {
  Image out(static_cast<int>(l.width), static_cast<int>(l.height), 3);
  auto to8 = [](double c) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(c, 0.0, 1.0) * 255));
  };
  out.fill(to8(bg.r), to8(bg.g), to8(bg.b));
  const Rgb ink = ink_for(bg);
  const int fs = l.font_scale, th = l.text_h, pad = l.padding, cw = l.cell_w, ch = l.cell_h;

  int y = pad;
  if (!t.title.empty()) {
    draw_text(out, t.title, (static_cast<int>(l.width) - text_width(t.title, fs)) / 2, y, fs, ink);
    y += th + pad;
  }
  for (int c = 0; c < static_cast<int>(t.col_labels.size()); ++c)
    draw_text(out, t.col_labels[c], l.cell_x(c) + (cw - text_width(t.col_labels[c], fs)) / 2, y, fs,
              ink);
  for (std::size_t i = 0; i < images.size(); ++i) {
    const int r = static_cast<int>(i) / l.grid.cols, c = static_cast<int>(i) % l.grid.cols;
    const int cx = l.cell_x(c), cy = l.cell_y(r);
    const Image& im = images[i];
    blit(out, im, cx + (cw - im.width) / 2, cy + (ch - im.height) / 2);
    if (!t.labels.empty())
      draw_text(out, t.labels[i], cx + (cw - text_width(t.labels[i], fs)) / 2, cy + ch + pad / 4,
                fs, ink);
  }
  for (int r = 0; r < static_cast<int>(t.row_labels.size()); ++r)
    draw_text(out, t.row_labels[r], l.left - text_width(t.row_labels[r], fs),
              l.cell_y(r) + (ch - th) / 2, fs, ink);
  return out;
}

}  // namespace foldkit
