// Overlays drawn on a rendered figure after rasterisation: title, colour bar
// with its range, scale bar (built-in 5x7 font). Positions follow the
// FigureLayout; everything is clipped to the image.
#pragma once
#include <string>

#include "render/colormap.hpp"
#include "render/figure_layout.hpp"
#include "render/image.hpp"

namespace foldkit {

// Fills the pixels x0 <= x < x1, y0 <= y < y1 (clipped) with c (sRGB in
// [0, 1], rounded to 8 bits). Channels beyond the third are left alone.
void fill_rect(Image& image, int x0, int y0, int x1, int y1, Rgb c);

// A number with 3 significant digits, as iostream's default format prints
// it ("0.25", "1.23e+03").
std::string short_number(double v);

// The title at the top left, 2 font_scale from both edges.
void draw_title(Image& image, const FigureLayout& layout, const std::string& title, Rgb ink);

// The colour bar, centred in the bottom band (layout.reserved_bottom > 0):
// bar width min(width - 4 fs, max(60, width / 2)), text_h high. Categorical:
// 13 swatches for the labels -6..6, each with its label under it. Else a
// ramp of `kind` over [lo, hi] with lo at the left, hi at the right and
// `name` in the middle under it.
void draw_colour_bar(Image& image, const FigureLayout& layout, ColorMapKind kind, double lo,
                     double hi, const std::string& name, Rgb ink);

// A scale bar of `mm` (lround(mm / mm_per_pixel) pixels long, 2 fs thick)
// ending 3 fs from the right edge, 3 fs above the bottom band, with its
// length "<mm> mm" above it.
void draw_scale_bar(Image& image, const FigureLayout& layout, double mm, double mm_per_pixel,
                    Rgb ink);

}  // namespace foldkit
