// Montage grid, layout and composition, with sizes worked out by hand.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "render/montage_layout.hpp"

using namespace foldkit;

namespace {
Image solid(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  Image im(w, h, 3);
  im.fill(r, g, b);
  return im;
}
std::string px(const Image& im, int x, int y) {
  const std::uint8_t* p = im.at(x, y);
  return std::to_string(p[0]) + " " + std::to_string(p[1]) + " " + std::to_string(p[2]);
}
}  // namespace

TEST(MontageGrid, ColumnsFromTheOptionTheColumnLabelsOrTheCount) {
  MontageText none;
  MontageGrid g = montage_grid(6, 3, none);
  EXPECT_EQ(g.cols, 3);
  EXPECT_EQ(g.rows, 2);
  g = montage_grid(7, 3, none);  // a partial last row
  EXPECT_EQ(g.rows, 3);
  g = montage_grid(4, 0, none);  // all in one row
  EXPECT_EQ(g.cols, 4);
  EXPECT_EQ(g.rows, 1);
  MontageText cols;
  cols.col_labels = {"a", "b"};
  g = montage_grid(5, 0, cols);
  EXPECT_EQ(g.cols, 2);
  EXPECT_EQ(g.rows, 3);
}

TEST(MontageGrid, LabelCountsAreChecked) {
  MontageText t;
  t.labels = {"x", "y"};
  try {
    montage_grid(1, 0, t);
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(), "2 --label given for 1 images");
  }
  MontageText r;
  r.row_labels = {"a", "b"};
  try {
    montage_grid(2, 0, r);  // one row
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(), "2 --row-label given for 1 rows");
  }
  MontageText c;
  c.col_labels = {"a"};
  try {
    montage_grid(2, 2, c);
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(), "1 --col-label given for 2 columns");
  }
}

TEST(MontageLayout, SizesWithoutAndWithText) {
  const std::vector<Image> ims = {Image(20, 10), Image(16, 8), Image(12, 10)};
  MontageText none;
  // 3 columns of 20 + 4 padding, plus 4: 76; 2 rows of 10 + 4, plus 4: 32.
  MontageLayout l = montage_layout({3, 2}, ims, none, 4, 1);
  EXPECT_EQ(l.cell_w, 20);
  EXPECT_EQ(l.cell_h, 10);
  EXPECT_EQ(l.width, 76);
  EXPECT_EQ(l.height, 32);
  EXPECT_EQ(l.cell_x(2), 4 + 2 * 24);
  EXPECT_EQ(l.cell_y(1), 4 + 14);
  // Row label "ab": 2 glyphs of 6 minus the trailing column, 11 px, + 2 x 4.
  // Title 10 + 4, column labels 10 + 2, labels under the cells 10 + 2.
  MontageText t{{"1", "2", "3"}, {"ab"}, {"a", "b", "c"}, "T"};
  MontageLayout m = montage_layout({3, 1}, ims, t, 4, 1);
  EXPECT_EQ(m.left, 19);
  EXPECT_EQ(m.top, 14 + 12);
  EXPECT_EQ(m.under, 12);
  EXPECT_EQ(m.grid_top, 4 + 26);
  EXPECT_EQ(m.width, 4 + 19 + 3 * 24);
  EXPECT_EQ(m.height, 4 + 26 + (10 + 12 + 4));
  EXPECT_EQ(m.cell_x(0), 4 + 19);
  // Font scale 2 doubles the text heights.
  EXPECT_EQ(montage_layout({3, 1}, ims, t, 4, 2).under, 22);
}

TEST(MontageLayout, TooLargeIsAnError) {
  const std::vector<Image> ims = {Image(20000, 1)};
  EXPECT_THROW(montage_layout({2, 1}, ims, MontageText{}, 0, 1), Error);
  EXPECT_NO_THROW(montage_layout({1, 1}, ims, MontageText{}, 0, 1));
}

TEST(MontageLayout, BlitCopiesRgbAndCompositesAlpha) {
  Image dst = solid(3, 1, 100, 100, 100);
  Image src(3, 1, 4);
  const std::uint8_t a[3] = {0, 128, 255};
  for (int x = 0; x < 3; ++x) {
    std::uint8_t* p = src.at(x, 0);
    p[0] = p[1] = p[2] = 200, p[3] = a[x];
  }
  blit(dst, src, 0, 0);
  EXPECT_EQ(px(dst, 0, 0), "100 100 100");  // transparent
  // (200 * 128 + 100 * 127 + 127) / 255 = 38427 / 255 = 150 (integer).
  EXPECT_EQ(px(dst, 1, 0), "150 150 150");
  EXPECT_EQ(px(dst, 2, 0), "200 200 200");  // opaque
  Image big = solid(4, 4, 0, 0, 0);
  blit(big, solid(2, 2, 9, 8, 7), 1, 2);
  EXPECT_EQ(px(big, 1, 2), "9 8 7");
  EXPECT_EQ(px(big, 2, 3), "9 8 7");
  EXPECT_EQ(px(big, 0, 2), "0 0 0");
  EXPECT_EQ(px(big, 1, 1), "0 0 0");
}

TEST(MontageLayout, ComposedImagesSitCentredInTheirCells) {
  // Two cells of 2 x 2 with padding 1: 1 + 2 * 3 = 7 wide, 1 + 3 = 4 high.
  const std::vector<Image> ims = {solid(2, 2, 255, 0, 0), solid(1, 1, 0, 0, 255)};
  MontageText none;
  MontageLayout l = montage_layout(montage_grid(2, 0, none), ims, none, 1, 1);
  Image out = compose_montage(ims, l, none, {1, 1, 1});
  ASSERT_EQ(out.width, 7);
  ASSERT_EQ(out.height, 4);
  EXPECT_EQ(px(out, 0, 0), "255 255 255");
  EXPECT_EQ(px(out, 1, 1), "255 0 0");
  EXPECT_EQ(px(out, 2, 2), "255 0 0");
  EXPECT_EQ(px(out, 3, 1), "255 255 255");
  // The 1 x 1 image at cell (4, 1) + ((2 - 1) / 2 = 0, 0).
  EXPECT_EQ(px(out, 4, 1), "0 0 255");
  EXPECT_EQ(px(out, 5, 1), "255 255 255");
  EXPECT_EQ(px(out, 4, 2), "255 255 255");
}
