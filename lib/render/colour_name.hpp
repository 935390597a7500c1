// Colours named on the command line, and the ink that reads on a background.
// Colours are sRGB components in [0, 1].
#pragma once
#include <string>

#include "render/colormap.hpp"

namespace foldkit {

// "white", "black", "grey"/"gray" (0.5), "#rgb", "rgb", "#rrggbb" or "rrggbb"
// (hex digits of either case). Throws UsageError "<option>: '<s>' is not a
// colour (white, black, grey, #rgb, #rrggbb)" otherwise.
Rgb parse_colour(const std::string& s, const std::string& option);

// The narrower syntax of montage: "white", "black", "#rrggbb" or "rrggbb".
// Throws UsageError "<option>: '<s>' is not a colour (white, black, #rrggbb)".
Rgb parse_hex_colour(const std::string& s, const std::string& option);

// Text colour for a background: near-black (0.1) on light backgrounds
// (luma 0.3 r + 0.59 g + 0.11 b above 0.5), near-white (0.92) otherwise.
Rgb ink_for(const Rgb& background);

}  // namespace foldkit
