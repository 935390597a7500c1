// A grid of images with labels (montage): the grid, the pixel layout and the
// composed picture. Lengths in pixels; text in the built-in 5x7 font.
//
//   padding | row labels | padding | cell | padding | cell | padding ...
// vertically: padding, title (text + padding), column labels (text +
// padding / 2), then per row: cell, label under it (text + padding / 2),
// padding. A cell is as large as the largest image; images are centred in it.
#pragma once
#include <string>
#include <vector>

#include "render/colormap.hpp"
#include "render/image.hpp"

namespace foldkit {

struct MontageText {
  std::vector<std::string> labels;      // empty or one per image (under it)
  std::vector<std::string> row_labels;  // empty or one per row (left)
  std::vector<std::string> col_labels;  // empty or one per column (top)
  std::string title;                    // empty: none
};

struct MontageGrid {
  int cols = 1, rows = 1;
};

// n images in `cols` columns (0: one per column label, else all n in one
// row), row by row. Throws UsageError "<k> --label given for <n> images"
// (and the same for --row-label / rows, --col-label / columns) when a label
// list is neither empty nor of the right length.
MontageGrid montage_grid(int n, int cols, const MontageText& text);

struct MontageLayout {
  MontageGrid grid;
  int padding = 0, font_scale = 1, text_h = 10;  // text_h = 10 font_scale
  int cell_w = 0, cell_h = 0;                    // the largest input's size
  int left = 0;      // row-label column: widest row label + 2 padding, or 0
  int top = 0;       // title and column-label bands above the grid
  int under = 0;     // label band under each cell: text_h + padding / 2, or 0
  int grid_top = 0;  // y of the first row of cells
  long width = 0, height = 0;

  int cell_x(int col) const { return padding + left + col * (cell_w + padding); }
  int cell_y(int row) const { return grid_top + row * (cell_h + under + padding); }
};

// Throws Error when the result would exceed 32768 pixels on a side.
MontageLayout montage_layout(const MontageGrid& grid, const std::vector<Image>& images,
                             const MontageText& text, int padding, int font_scale);

// Copies src (RGB, or RGBA composited on what dst holds: (s a + d (255 - a)
// + 127) / 255 per channel, exact for alpha 0 and 255) with its top-left
// corner at (x, y). src must fit inside dst.
void blit(Image& dst, const Image& src, int x, int y);

// The RGB montage on background `background` (sRGB), text in ink_for it.
Image compose_montage(const std::vector<Image>& images, const MontageLayout& layout,
                      const MontageText& text, Rgb background);

}  // namespace foldkit
