// libFuzzer target: the PNG decoder (png_decode). The custom mutator keeps
// inputs past the CRC and zlib checks: half of the time it mutates the
// inflated image data (filter bytes and pixels) and deflates it back into one
// IDAT chunk; then it rewrites every chunk's CRC.
// Invariant: foldkit::Error, or an image of positive size, 3 or 4 channels
// and exactly width x height x channels bytes, that our encoder writes and
// the decoder reads back identically.
#include <zlib.h>

#include <cstddef>
#include <cstdint>
#include <random>
#include <string>

#include "fuzz/fuzz_check.hpp"
#include "fuzz/fuzz_mutate.hpp"
#include "io/zlib_codec.hpp"
#include "render/png_read.hpp"
#include "render/png_write.hpp"

namespace {

std::uint32_t be32(const std::string& s, std::size_t at) {
  return (std::uint32_t(std::uint8_t(s[at])) << 24) |
         (std::uint32_t(std::uint8_t(s[at + 1])) << 16) |
         (std::uint32_t(std::uint8_t(s[at + 2])) << 8) | std::uint32_t(std::uint8_t(s[at + 3]));
}
void put_be32(std::string& s, std::size_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) s[at + i] = static_cast<char>(v >> (24 - 8 * i));
}

struct Chunk {
  std::string type, data;
};

// The chunks after the signature; false when they do not tile the file.
bool split(const std::string& s, std::vector<Chunk>& out) {
  if (s.size() < 8) return false;
  std::size_t pos = 8;
  while (pos + 12 <= s.size()) {
    const std::uint32_t len = be32(s, pos);
    if (len > s.size() - pos - 12) return false;
    out.push_back({s.substr(pos + 4, 4), s.substr(pos + 8, len)});
    pos += 12 + len;
  }
  return pos == s.size();
}

std::string join(const std::string& signature, const std::vector<Chunk>& chunks) {
  std::string s = signature;
  for (const Chunk& c : chunks) {
    std::string rec(4, '\0');
    put_be32(rec, 0, static_cast<std::uint32_t>(c.data.size()));
    rec += c.type + c.data + std::string(4, '\0');
    s += rec;
  }
  return s;
}

// Rewrites the CRC of every whole chunk (a chunk running past the end stays).
void fix_crcs(std::string& s) {
  std::size_t pos = 8;
  while (pos + 12 <= s.size()) {
    const std::uint32_t len = be32(s, pos);
    if (len > s.size() - pos - 12) return;
    const uLong crc =
        crc32(crc32(0L, Z_NULL, 0), reinterpret_cast<const Bytef*>(s.data() + pos + 4), len + 4);
    put_be32(s, pos + 8 + len, static_cast<std::uint32_t>(crc));
    pos += 12 + len;
  }
}

}  // namespace

extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size,
                                               std::size_t max, unsigned int seed) {
  std::minstd_rand rng(seed);
  std::string s(reinterpret_cast<const char*>(data), size);
  std::vector<Chunk> chunks;
  if (rng() % 2 && split(s, chunks)) {
    std::string idat;
    for (const Chunk& c : chunks)
      if (c.type == "IDAT") idat += c.data;
    try {
      const auto raw = foldkit::zlib_uncompress(idat.data(), idat.size());
      const std::string mutated = foldkit::fuzz::mutate(std::string(raw.begin(), raw.end()));
      const auto z = foldkit::zlib_compress(mutated.data(), mutated.size());
      std::vector<Chunk> out;
      bool placed = false;
      for (const Chunk& c : chunks) {
        if (c.type != "IDAT")
          out.push_back(c);
        else if (!placed)
          out.push_back({"IDAT", std::string(z.begin(), z.end())}), placed = true;
      }
      s = join(s.substr(0, 8), out);
    } catch (...) {
      s = foldkit::fuzz::mutate(s);
    }
  } else {
    s = foldkit::fuzz::mutate(s);
  }
  fix_crcs(s);
  return foldkit::fuzz::emit(s, data, size, max);
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using foldkit::fuzz::require;
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  foldkit::Image im;
  if (!foldkit::fuzz::returns([&] { im = foldkit::png_decode(bytes, "fuzz"); })) return 0;
  require(im.width > 0 && im.height > 0, "image of non-positive size");
  require(im.channels == 3 || im.channels == 4, "image neither RGB nor RGBA");
  require(im.pixels.size() == static_cast<std::size_t>(im.width) * im.height * im.channels,
          "pixel buffer does not match the size");
  foldkit::Image again;
  require(
      foldkit::fuzz::returns([&] { again = foldkit::png_decode(foldkit::png_encode(im), "re"); }),
      "our own encoding of a decoded image does not decode");
  require(again.width == im.width && again.height == im.height && again.channels == im.channels &&
              again.pixels == im.pixels,
          "decode(encode(image)) differs from the image");
  return 0;
}
