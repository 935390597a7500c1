// zlib compression for VTK XML (vtkZLibDataCompressor) and GIFTI
// (GZipBase64Binary) data.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace foldkit {

// zlib stream (RFC 1950) of `n` bytes at a fixed level, so output bytes are
// deterministic for a given zlib build.
std::vector<std::uint8_t> zlib_compress(const void* data, std::size_t n, int level = 6);

// Inflates a zlib or gzip stream (detected from its header). With
// expected_size != npos, throws Error when the output has another size.
// Throws Error naming zlib's message on corrupt data.
constexpr std::size_t kUnknownSize = static_cast<std::size_t>(-1);
std::vector<std::uint8_t> zlib_uncompress(const void* data, std::size_t n,
                                          std::size_t expected_size = kUnknownSize);

}  // namespace foldkit
