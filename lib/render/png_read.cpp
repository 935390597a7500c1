#include "render/png_read.hpp"

#include <zlib.h>

#include <cstdlib>
#include <cstring>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "io/zlib_codec.hpp"

namespace foldkit {

namespace {

std::uint32_t get_u32(const std::string& s, std::size_t at) {
  auto b = [&](std::size_t i) {
    return static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + i]));
  };
  return b(0) << 24 | b(1) << 16 | b(2) << 8 | b(3);
}

int paeth(int a, int b, int c) {
  int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  if (pa <= pb && pa <= pc) return a;
  return pb <= pc ? b : c;
}

}  // namespace

Image png_decode(const std::string& s, const std::string& source) {
  return with_context("decoding PNG " + source, [&] {
    if (s.size() < 8 || std::memcmp(s.data(), "\x89PNG\r\n\x1a\n", 8) != 0)
      throw Error("not a PNG file (bad signature)");
    std::size_t pos = 8;
    int width = 0, height = 0, depth = 0, ctype = -1, interlace = 0;
    std::string idat, plte, trns;
    bool seen_end = false;
    while (pos + 12 <= s.size()) {
      std::uint32_t len = get_u32(s, pos);
      if (len > s.size() - pos - 12)
        throw Error("chunk at byte " + std::to_string(pos) + " runs past the end of the file");
      std::string type = s.substr(pos + 4, 4);
      uLong crc = crc32(0L, Z_NULL, 0);
      crc = crc32(crc, reinterpret_cast<const Bytef*>(s.data() + pos + 4), len + 4);
      if (static_cast<std::uint32_t>(crc) != get_u32(s, pos + 8 + len))
        throw Error("CRC mismatch in chunk '" + type + "'");
      std::string data = s.substr(pos + 8, len);
      pos += 12 + len;
      if (type == "IHDR") {
        if (len != 13) throw Error("IHDR has length " + std::to_string(len) + ", expected 13");
        std::uint32_t w = get_u32(data, 0), h = get_u32(data, 4);
        if (w == 0 || h == 0 || w > 1u << 15 || h > 1u << 15)
          throw Error("unsupported image size " + std::to_string(w) + " x " + std::to_string(h));
        width = static_cast<int>(w), height = static_cast<int>(h);
        depth = static_cast<unsigned char>(data[8]);
        ctype = static_cast<unsigned char>(data[9]);
        interlace = static_cast<unsigned char>(data[12]);
      } else if (type == "PLTE") {
        plte = data;
      } else if (type == "tRNS") {
        trns = data;
      } else if (type == "IDAT") {
        idat += data;
      } else if (type == "IEND") {
        seen_end = true;
        break;
      } else if (!(type[0] & 0x20)) {
        throw Error("unknown critical chunk '" + type + "'");
      }
    }
    if (ctype < 0) throw Error("no IHDR chunk");
    if (!seen_end) throw Error("file is truncated (no IEND chunk)");
    if (depth != 8)
      throw Error("bit depth " + std::to_string(depth) + " is not supported (only 8)");
    if (interlace != 0) throw Error("interlaced PNGs are not supported");
    int in_ch;
    switch (ctype) {
      case 0:
        in_ch = 1;
        break;
      case 2:
        in_ch = 3;
        break;
      case 3:
        in_ch = 1;
        break;
      case 4:
        in_ch = 2;
        break;
      case 6:
        in_ch = 4;
        break;
      default:
        throw Error("colour type " + std::to_string(ctype) + " is not valid");
    }
    if (ctype == 3 && (plte.empty() || plte.size() % 3 != 0))
      throw Error("palette image without a valid PLTE chunk");
    if (idat.empty()) throw Error("no IDAT chunk");
    const std::size_t stride = static_cast<std::size_t>(width) * in_ch;
    std::vector<std::uint8_t> raw =
        zlib_uncompress(idat.data(), idat.size(), (stride + 1) * static_cast<std::size_t>(height));

    // Unfilter in place, row by row.
    std::vector<std::uint8_t> px(stride * height);
    for (int y = 0; y < height; ++y) {
      int f = raw[y * (stride + 1)];
      if (f > 4)
        throw Error("row " + std::to_string(y) + " has invalid filter type " + std::to_string(f));
      const std::uint8_t* in = raw.data() + y * (stride + 1) + 1;
      std::uint8_t* row = px.data() + y * stride;
      const std::uint8_t* up = y > 0 ? row - stride : nullptr;
      for (std::size_t i = 0; i < stride; ++i) {
        int a = i >= static_cast<std::size_t>(in_ch) ? row[i - in_ch] : 0;
        int b = up ? up[i] : 0;
        int c = (up && i >= static_cast<std::size_t>(in_ch)) ? up[i - in_ch] : 0;
        int pred = f == 0 ? 0 : f == 1 ? a : f == 2 ? b : f == 3 ? (a + b) / 2 : paeth(a, b, c);
        row[i] = static_cast<std::uint8_t>(in[i] + pred);
      }
    }

    const bool alpha = ctype == 4 || ctype == 6 || (ctype == 3 && !trns.empty());
    Image im(width, height, alpha ? 4 : 3);
    for (std::size_t p = 0; p < static_cast<std::size_t>(width) * height; ++p) {
      std::uint8_t* o = im.pixels.data() + p * im.channels;
      const std::uint8_t* i = px.data() + p * in_ch;
      std::uint8_t r, g, b, a = 255;
      if (ctype == 0 || ctype == 4) {
        r = g = b = i[0];
        if (ctype == 4) a = i[1];
      } else if (ctype == 3) {
        std::size_t k = i[0];
        if (3 * k + 2 >= plte.size())
          throw Error("palette index " + std::to_string(k) + " out of range");
        r = plte[3 * k], g = plte[3 * k + 1], b = plte[3 * k + 2];
        if (k < trns.size()) a = trns[k];
      } else {
        r = i[0], g = i[1], b = i[2];
        if (ctype == 6) a = i[3];
      }
      o[0] = r, o[1] = g, o[2] = b;
      if (alpha) o[3] = a;
    }
    return im;
  });
}

Image png_read(const std::string& path) {
  return png_decode(read_file(path), path == "-" ? "stdin" : path);
}

}  // namespace foldkit
