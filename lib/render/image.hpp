// An 8-bit raster image in memory: what the renderer draws, what PNG files
// hold and what the montage tiles.
#pragma once
#include <cstdint>
#include <vector>

namespace foldkit {

// width by height pixels, `channels` bytes each (3 = RGB, 4 = RGBA), rows top
// to bottom, pixels left to right, no padding between rows.
struct Image {
  int width = 0, height = 0, channels = 3;
  std::vector<std::uint8_t> pixels;

  Image() = default;
  Image(int w, int h, int c = 3)
      : width(w),
        height(h),
        channels(c),
        pixels(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * c, 0) {}

  std::uint8_t* at(int x, int y) {
    return pixels.data() + (static_cast<std::size_t>(y) * width + x) * channels;
  }
  const std::uint8_t* at(int x, int y) const {
    return pixels.data() + (static_cast<std::size_t>(y) * width + x) * channels;
  }
  // Fills every pixel with r g b (and alpha 255 when the image has 4 channels).
  void fill(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    for (std::size_t i = 0; i + channels <= pixels.size(); i += channels) {
      pixels[i] = r, pixels[i + 1] = g, pixels[i + 2] = b;
      if (channels == 4) pixels[i + 3] = 255;
    }
  }
};

}  // namespace foldkit
