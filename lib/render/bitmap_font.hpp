// A tiny built-in 5x7 bitmap font (ASCII 32-126, descenders for g j p q y),
// so tools can label pictures without a font library or system fonts.
#pragma once
#include <string>

#include "render/colormap.hpp"
#include "render/image.hpp"

namespace foldkit {

// Size of `text` in pixels at integer magnification `scale` (>= 1): each
// glyph cell is 6 x 10 font pixels (5 x 7 glyph, 1 column spacing, room for
// descenders). Lines are not wrapped; '\n' starts a new line.
int text_width(const std::string& text, int scale);
int text_height(const std::string& text, int scale);

// Draws `text` with its top-left corner at (x, y), clipped to the image.
// Characters outside ASCII 32-126 are drawn as a hollow box.
void draw_text(Image& image, const std::string& text, int x, int y, int scale, Rgb color);

}  // namespace foldkit
