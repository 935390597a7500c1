#include "render/png_write.hpp"

#include <zlib.h>

#include <cstdlib>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "io/zlib_codec.hpp"

namespace foldkit {

namespace {

void put_u32(std::string& s, std::uint32_t v) {
  s.push_back(static_cast<char>(v >> 24));
  s.push_back(static_cast<char>(v >> 16));
  s.push_back(static_cast<char>(v >> 8));
  s.push_back(static_cast<char>(v));
}

void put_chunk(std::string& out, const char type[4], const std::string& data) {
  put_u32(out, static_cast<std::uint32_t>(data.size()));
  std::string body(type, 4);
  body += data;
  out += body;
  uLong crc = crc32(0L, Z_NULL, 0);
  crc = crc32(crc, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size()));
  put_u32(out, static_cast<std::uint32_t>(crc));
}

int paeth(int a, int b, int c) {
  int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  if (pa <= pb && pa <= pc) return a;
  return pb <= pc ? b : c;
}

}  // namespace

std::string png_encode(const Image& im) {
  if (im.width <= 0 || im.height <= 0) throw Error("cannot encode an empty image as PNG");
  if (im.channels != 3 && im.channels != 4)
    throw Error("PNG encoder supports 3 (RGB) or 4 (RGBA) channels, not " +
                std::to_string(im.channels));
  if (im.pixels.size() != static_cast<std::size_t>(im.width) * im.height * im.channels)
    throw Error("image pixel buffer has the wrong size");
  const int bpp = im.channels;
  const std::size_t stride = static_cast<std::size_t>(im.width) * bpp;

  // Filtered scanlines: each row gets the filter with the smallest sum of
  // absolute (signed) residuals, the heuristic the PNG specification suggests.
  std::vector<std::uint8_t> raw;
  raw.reserve((stride + 1) * im.height);
  std::vector<std::uint8_t> cand[5];
  for (auto& c : cand) c.resize(stride);
  const std::vector<std::uint8_t> zero(stride, 0);
  for (int y = 0; y < im.height; ++y) {
    const std::uint8_t* row = im.pixels.data() + y * stride;
    const std::uint8_t* up = y > 0 ? row - stride : zero.data();
    long best_cost = -1;
    int best = 0;
    for (int f = 0; f < 5; ++f) {
      long cost = 0;
      for (std::size_t i = 0; i < stride; ++i) {
        int a = i >= static_cast<std::size_t>(bpp) ? row[i - bpp] : 0;
        int b = up[i];
        int c = i >= static_cast<std::size_t>(bpp) ? up[i - bpp] : 0;
        int pred = f == 0 ? 0 : f == 1 ? a : f == 2 ? b : f == 3 ? (a + b) / 2 : paeth(a, b, c);
        std::uint8_t r = static_cast<std::uint8_t>(row[i] - pred);
        cand[f][i] = r;
        cost += r < 128 ? r : 256 - r;
      }
      if (best_cost < 0 || cost < best_cost) best_cost = cost, best = f;
    }
    raw.push_back(static_cast<std::uint8_t>(best));
    raw.insert(raw.end(), cand[best].begin(), cand[best].end());
  }

  std::string out("\x89PNG\r\n\x1a\n", 8);
  std::string ihdr;
  put_u32(ihdr, static_cast<std::uint32_t>(im.width));
  put_u32(ihdr, static_cast<std::uint32_t>(im.height));
  ihdr.push_back(8);                                        // bit depth
  ihdr.push_back(im.channels == 3 ? 2 : 6);                 // colour type: truecolour (+ alpha)
  ihdr.push_back(0), ihdr.push_back(0), ihdr.push_back(0);  // deflate, adaptive, no interlace
  put_chunk(out, "IHDR", ihdr);
  std::vector<std::uint8_t> z = zlib_compress(raw.data(), raw.size(), 6);
  put_chunk(out, "IDAT", std::string(z.begin(), z.end()));
  put_chunk(out, "IEND", "");
  return out;
}

void png_write(const Image& image, const std::string& path) {
  with_context("writing " + path, [&] { write_file_atomic(path, png_encode(image)); });
}

}  // namespace foldkit
