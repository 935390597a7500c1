#include "render/colour_name.hpp"

#include "core/error.hpp"

namespace foldkit {

namespace {
bool is_hex(const std::string& h) {
  return h.find_first_not_of("0123456789abcdefABCDEF") == std::string::npos;
}
Rgb from_hex6(const std::string& h) {
  unsigned v = std::stoul(h, nullptr, 16);
  return {((v >> 16) & 255) / 255.0, ((v >> 8) & 255) / 255.0, (v & 255) / 255.0};
}
}  // namespace

Rgb parse_colour(const std::string& s, const std::string& option) {
  if (s == "white") return {1, 1, 1};
  if (s == "black") return {0, 0, 0};
  if (s == "grey" || s == "gray") return {0.5, 0.5, 0.5};
  std::string h = !s.empty() && s[0] == '#' ? s.substr(1) : s;
  if (h.size() == 3) h = {h[0], h[0], h[1], h[1], h[2], h[2]};
  if (h.size() != 6 || !is_hex(h))
    throw UsageError(option + ": '" + s + "' is not a colour (white, black, grey, #rgb, #rrggbb)");
  return from_hex6(h);
}

Rgb parse_hex_colour(const std::string& s, const std::string& option) {
  std::string h = !s.empty() && s[0] == '#' ? s.substr(1) : s;
  if (s == "white") h = "ffffff";
  if (s == "black") h = "000000";
  if (h.size() != 6 || !is_hex(h))
    throw UsageError(option + ": '" + s + "' is not a colour (white, black, #rrggbb)");
  return from_hex6(h);
}

Rgb ink_for(const Rgb& bg) {
  const double lum = 0.3 * bg.r + 0.59 * bg.g + 0.11 * bg.b;
  return lum > 0.5 ? Rgb{0.1, 0.1, 0.1} : Rgb{0.92, 0.92, 0.92};
}

}  // namespace foldkit
