// PNG encoder (RFC 2083 / ISO 15948): 8-bit RGB or RGBA, non-interlaced.
//
// The output bytes depend only on the pixels (no timestamps, no text chunks,
// fixed zlib level and a deterministic per-row filter choice), so renders are
// byte-identical across runs and thread counts.
#pragma once
#include <string>

#include "render/image.hpp"

namespace foldkit {

// Encodes `image` (channels 3 or 4) as a complete PNG file. Throws Error for
// an empty image or an unsupported channel count.
std::string png_encode(const Image& image);

// Encodes and writes atomically to `path` ("-" = stdout).
void png_write(const Image& image, const std::string& path);

}  // namespace foldkit
