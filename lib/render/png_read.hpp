// PNG decoder for the images foldkit writes and most others: bit depth 8,
// colour types grey (0), RGB (2), palette (3), grey+alpha (4), RGBA (6),
// non-interlaced, all five scanline filters. CRCs are checked.
#pragma once
#include <string>

#include "render/image.hpp"

namespace foldkit {

// Decodes a whole PNG file held in memory into RGB (opaque inputs) or RGBA
// (inputs with alpha). `source` names the file in error messages. Throws Error
// for corrupt data or an unsupported variant (16-bit, interlaced), naming it.
Image png_decode(const std::string& bytes, const std::string& source);

// Reads and decodes `path` ("-" = stdin).
Image png_read(const std::string& path);

}  // namespace foldkit
