#include "io/zlib_codec.hpp"

#include <zlib.h>

#include <cstring>
#include <string>

#include "core/error.hpp"

namespace foldkit {

std::vector<std::uint8_t> zlib_compress(const void* data, std::size_t n, int level) {
  uLongf cap = compressBound(static_cast<uLong>(n));
  std::vector<std::uint8_t> out(cap);
  int rc =
      compress2(out.data(), &cap, static_cast<const Bytef*>(data), static_cast<uLong>(n), level);
  if (rc != Z_OK) throw Error("zlib compression failed (code " + std::to_string(rc) + ")");
  out.resize(cap);
  return out;
}

std::vector<std::uint8_t> zlib_uncompress(const void* data, std::size_t n,
                                          std::size_t expected_size) {
  z_stream s;
  std::memset(&s, 0, sizeof s);
  // 15 + 32: maximum window, automatic zlib/gzip header detection.
  if (inflateInit2(&s, 15 + 32) != Z_OK) throw Error("zlib initialisation failed");
  // A header's expected size is only a claim: deflate inflates at most
  // 1032:1, so never allocate more than n bytes can give (a 69-byte PNG
  // announcing 32768 x 32768 RGBA asked for 4.3 GB; docs/design.md
  // section 6, fuzz findings). Grown below when a stream gives more.
  const std::size_t most = n * 1032 + 1024;
  std::vector<std::uint8_t> out(expected_size != kUnknownSize ? std::min(expected_size, most)
                                                              : std::max<std::size_t>(n * 4, 64));
  s.next_in = const_cast<Bytef*>(static_cast<const Bytef*>(data));
  s.avail_in = static_cast<uInt>(n);
  std::size_t produced = 0;
  int rc = Z_OK;
  for (;;) {
    if (produced == out.size()) {
      if (expected_size != kUnknownSize && out.size() == expected_size) {
        // Output full: the stream must end here.
        std::uint8_t extra;
        s.next_out = &extra;
        s.avail_out = 1;
        rc = inflate(&s, Z_FINISH);
        if (rc == Z_STREAM_END && s.avail_out == 1) break;
        inflateEnd(&s);
        if (rc == Z_STREAM_END || rc == Z_OK || rc == Z_BUF_ERROR)
          throw Error("zlib data inflates to more than the expected " +
                      std::to_string(expected_size) + " bytes");
        throw Error(std::string("zlib error: ") + (s.msg ? s.msg : "corrupt data"));
      }
      out.resize(expected_size != kUnknownSize ? std::min(out.size() * 2, expected_size)
                                               : out.size() * 2);
    }
    s.next_out = out.data() + produced;
    s.avail_out = static_cast<uInt>(out.size() - produced);
    rc = inflate(&s, Z_NO_FLUSH);
    produced = out.size() - s.avail_out;
    if (rc == Z_STREAM_END) break;
    if (rc == Z_OK) continue;
    if (rc == Z_BUF_ERROR && s.avail_out > 0) {
      inflateEnd(&s);
      throw Error("zlib data truncated (stream ends after " + std::to_string(produced) + " bytes)");
    }
    if (rc == Z_BUF_ERROR) continue;  // output full: grow or check above
    std::string msg = s.msg ? s.msg : ("code " + std::to_string(rc));
    inflateEnd(&s);
    throw Error("zlib error: " + msg);
  }
  inflateEnd(&s);
  if (expected_size != kUnknownSize && produced != expected_size)
    throw Error("zlib data inflates to " + std::to_string(produced) + " bytes, expected " +
                std::to_string(expected_size));
  out.resize(produced);
  return out;
}

}  // namespace foldkit
