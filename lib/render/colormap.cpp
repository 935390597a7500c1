#include "render/colormap.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace foldkit {

namespace {

Rgb hex(unsigned v) {
  return {((v >> 16) & 255) / 255.0, ((v >> 8) & 255) / 255.0, (v & 255) / 255.0};
}

// Piecewise-linear interpolation (in sRGB) through equally spaced stops.
Rgb ramp(const std::vector<unsigned>& stops, double s) {
  s = std::clamp(s, 0.0, 1.0) * (stops.size() - 1);
  std::size_t i = std::min(static_cast<std::size_t>(s), stops.size() - 2);
  double f = s - i;
  Rgb a = hex(stops[i]), b = hex(stops[i + 1]);
  return {a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b)};
}

double unit(double v, double lo, double hi) {
  if (!(lo < hi))
    throw Error("colour range [" + std::to_string(lo) + ", " + std::to_string(hi) + "] is empty");
  if (std::isnan(v)) throw Error("cannot colour a NaN value");
  return (v - lo) / (hi - lo);
}

}  // namespace

ColorMapKind parse_colormap(const std::string& name) {
  if (name == "diverging") return ColorMapKind::Diverging;
  if (name == "sequential") return ColorMapKind::Sequential;
  if (name == "categorical") return ColorMapKind::Categorical;
  throw UsageError("unknown colour map '" + name + "' (diverging, sequential, categorical)");
}

Rgb diverging_color(double v, double lo, double hi) {
  // ColorBrewer RdBu (11 classes), reversed so that negative is blue.
  static const std::vector<unsigned> stops = {0x053061, 0x2166ac, 0x4393c3, 0x92c5de,
                                              0xd1e5f0, 0xf7f7f7, 0xfddbc7, 0xf4a582,
                                              0xd6604d, 0xb2182b, 0x67001f};
  return ramp(stops, unit(v, lo, hi));
}

Rgb sequential_color(double v, double lo, double hi) {
  static const std::vector<unsigned> stops = {0x440154, 0x482878, 0x3e4989, 0x31688e, 0x26828e,
                                              0x1f9e89, 0x35b779, 0x6ece58, 0xb5de2b, 0xfde725};
  return ramp(stops, unit(v, lo, hi));
}

Rgb categorical_color(double label) {
  if (std::isnan(label)) throw Error("cannot colour a NaN label");
  // ColorBrewer Paired: {light, dark} per |k| = 1..7.
  static const unsigned light[] = {0xd9d9d9, 0xcab2d6, 0xa6cee3, 0xb2df8a,
                                   0xfdbf6f, 0xfb9a99, 0xe6c9a8};
  static const unsigned dark[] = {0x737373, 0x6a3d9a, 0x1f78b4, 0x33a02c,
                                  0xff7f00, 0xe31a1c, 0x8c510a};
  long k = std::lround(label);
  if (k == 0) return hex(0xf4f4f4);
  long i = std::min<long>(std::labs(k), 7) - 1;
  return hex(k > 0 ? light[i] : dark[i]);
}

double symmetric_clip_range(const std::vector<double>& values, double quantile) {
  if (!(quantile > 0 && quantile <= 1)) throw Error("clip quantile must be in (0, 1]");
  std::vector<double> a;
  a.reserve(values.size());
  for (double v : values) {
    if (std::isnan(v)) throw Error("cannot choose a colour range: data contain NaN");
    a.push_back(std::fabs(v));
  }
  if (a.empty()) return 1.0;
  std::size_t k = static_cast<std::size_t>(std::ceil(quantile * a.size())) - 1;
  k = std::min(k, a.size() - 1);
  std::nth_element(a.begin(), a.begin() + k, a.end());
  double c = a[k];
  if (!(c > 0)) c = *std::max_element(a.begin(), a.end());
  return c > 0 ? c : 1.0;
}

bool looks_categorical(const std::vector<double>& values) {
  if (values.empty()) return false;
  for (double v : values)
    if (!(std::fabs(v) <= 32) || v != std::round(v)) return false;
  return true;
}

double srgb_to_linear(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

double linear_to_srgb(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055;
}

}  // namespace foldkit
