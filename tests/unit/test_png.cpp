// PNG encoder/decoder: fixed bytes from the PNG specification and round trips.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "core/error.hpp"
#include "render/png_read.hpp"
#include "render/png_write.hpp"

using namespace foldkit;

namespace {
std::uint32_t u32(const std::string& s, std::size_t at) {
  auto b = [&](int i) { return static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + i])); };
  return b(0) << 24 | b(1) << 16 | b(2) << 8 | b(3);
}
Image random_image(int w, int h, int c, unsigned seed) {
  Image im(w, h, c);
  std::mt19937 rng(seed);
  // Smooth ramps plus noise so that every filter type wins on some row.
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int k = 0; k < c; ++k)
        im.at(x, y)[k] = static_cast<std::uint8_t>((y % 3 == 0) ? rng() : (x * 3 + y * 5 + k * 40));
  return im;
}
}  // namespace

TEST(Png, SignatureHeaderAndEndChunkAreAsSpecified) {
  Image im(7, 3, 3);
  im.fill(10, 20, 30);
  std::string s = png_encode(im);
  ASSERT_GT(s.size(), 8u + 25 + 12 + 12);
  EXPECT_EQ(0, std::memcmp(s.data(), "\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(u32(s, 8), 13u);  // IHDR length
  EXPECT_EQ(s.substr(12, 4), "IHDR");
  EXPECT_EQ(u32(s, 16), 7u);
  EXPECT_EQ(u32(s, 20), 3u);
  EXPECT_EQ(s[24], 8);  // bit depth
  EXPECT_EQ(s[25], 2);  // truecolour
  // The IEND chunk is always the same 12 bytes; its CRC is 0xAE426082.
  EXPECT_EQ(s.substr(s.size() - 12), std::string("\0\0\0\0IEND\xae\x42\x60\x82", 12));
  EXPECT_EQ(png_encode(random_image(5, 4, 4, 1))[25], 6);  // RGBA
}

TEST(Png, RoundTripRgbAndRgba) {
  for (int c : {3, 4}) {
    Image im = random_image(37, 23, c, 7 + c);
    Image back = png_decode(png_encode(im), "test");
    EXPECT_EQ(back.width, im.width);
    EXPECT_EQ(back.height, im.height);
    EXPECT_EQ(back.channels, c);
    EXPECT_EQ(back.pixels, im.pixels);
  }
}

TEST(Png, EncodingIsDeterministic) {
  Image im = random_image(64, 64, 3, 3);
  EXPECT_EQ(png_encode(im), png_encode(im));
}

TEST(Png, CorruptDataIsAClearError) {
  Image im(4, 4, 3);
  im.fill(1, 2, 3);
  std::string s = png_encode(im);
  std::string bad = s;
  bad[30] ^= 0x55;  // inside IHDR: CRC no longer matches
  EXPECT_THROW(png_decode(bad, "bad.png"), Error);
  try {
    png_decode(bad, "bad.png");
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.png"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("CRC"), std::string::npos) << e.what();
  }
  EXPECT_THROW(png_decode(s.substr(0, s.size() - 12), "cut.png"), Error);
  EXPECT_THROW(png_decode("hello", "text"), Error);
  EXPECT_THROW(png_encode(Image()), Error);
}
