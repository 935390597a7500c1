#include "render/overlays.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "render/bitmap_font.hpp"

namespace foldkit {

void fill_rect(Image& im, int x0, int y0, int x1, int y1, Rgb c) {
  for (int y = std::max(0, y0); y < std::min(im.height, y1); ++y)
    for (int x = std::max(0, x0); x < std::min(im.width, x1); ++x) {
      std::uint8_t* p = im.at(x, y);
      p[0] = static_cast<std::uint8_t>(std::lround(c.r * 255));
      p[1] = static_cast<std::uint8_t>(std::lround(c.g * 255));
      p[2] = static_cast<std::uint8_t>(std::lround(c.b * 255));
    }
}

std::string short_number(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

void draw_title(Image& im, const FigureLayout& l, const std::string& title, Rgb ink) {
  const int fs = l.font_scale;
  draw_text(im, title, 2 * fs, 2 * fs, fs, ink);
}

void draw_colour_bar(Image& im, const FigureLayout& l, ColorMapKind kind, double lo, double hi,
                     const std::string& name, Rgb ink) {
  const int fs = l.font_scale, text_h = l.text_h, width = l.width;
  const int bw = std::min(width - 4 * fs, std::max(60, width / 2));
  const int x0 = (width - bw) / 2, y0 = l.height - l.reserved_bottom + 2 * fs;
  if (kind == ColorMapKind::Categorical) {
    // One swatch per label from -6 to 6.
    const int nlab = 13, sw = bw / nlab;
    for (int k = 0; k < nlab; ++k) {
      int label = k - 6;
      fill_rect(im, x0 + k * sw, y0, x0 + (k + 1) * sw - fs, y0 + text_h, categorical_color(label));
      std::string s = std::to_string(label);
      draw_text(im, s, x0 + k * sw + (sw - fs - text_width(s, fs)) / 2, y0 + text_h + fs, fs, ink);
    }
    return;
  }
  for (int x = 0; x < bw; ++x) {
    double v = lo + (hi - lo) * (x + 0.5) / bw;
    Rgb c =
        kind == ColorMapKind::Diverging ? diverging_color(v, lo, hi) : sequential_color(v, lo, hi);
    fill_rect(im, x0 + x, y0, x0 + x + 1, y0 + text_h, c);
  }
  const std::string a = short_number(lo), b = short_number(hi);
  draw_text(im, a, x0, y0 + text_h + fs, fs, ink);
  draw_text(im, b, x0 + bw - text_width(b, fs), y0 + text_h + fs, fs, ink);
  draw_text(im, name, x0 + (bw - text_width(name, fs)) / 2, y0 + text_h + fs, fs, ink);
}

void draw_scale_bar(Image& im, const FigureLayout& l, double mm, double mm_per_pixel, Rgb ink) {
  const int fs = l.font_scale;
  const int len = static_cast<int>(std::lround(mm / mm_per_pixel));
  const std::string s = short_number(mm) + " mm";
  const int x1 = l.width - 3 * fs, x0 = x1 - len, y1 = l.height - 3 * fs - l.reserved_bottom;
  fill_rect(im, x0, y1 - fs, x1, y1 + fs, ink);
  draw_text(im, s, x1 - std::max(len, text_width(s, fs)), y1 - fs - l.text_h, fs, ink);
}

}  // namespace foldkit
