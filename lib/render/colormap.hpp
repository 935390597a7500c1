// Colour maps for per-vertex data drawn on surfaces. Colours are sRGB
// components in [0, 1].
//
// - diverging: blue (negative) - white (0) - red (positive), ColorBrewer RdBu,
//   for signed data centred on 0 such as mean curvature (gyral crowns red,
//   sulcal fundi blue for outward normals).
// - sequential: viridis-like, for one-signed data.
// - categorical: signed band labels (SPANGY dominant_band, -K..K): the hue
//   names |k| (ColorBrewer Paired pairs), light for k > 0 (gyral), dark for
//   k < 0 (sulcal); 0 is light grey.
#pragma once
#include <string>
#include <vector>

namespace foldkit {

struct Rgb {
  double r = 0, g = 0, b = 0;
};

enum class ColorMapKind { Diverging, Sequential, Categorical };

// Parses "diverging", "sequential", "categorical"; throws UsageError otherwise.
ColorMapKind parse_colormap(const std::string& name);

// Value v mapped linearly from [lo, hi] to the map, clipped at both ends.
// lo < hi is required (throws Error otherwise).
Rgb diverging_color(double v, double lo, double hi);
Rgb sequential_color(double v, double lo, double hi);
// Label rounded to the nearest integer; |labels| above 7 share the last hue.
Rgb categorical_color(double label);

// Half-width c of a symmetric range [-c, c] that clips the largest
// (1 - quantile) share of |values| (quantile in (0, 1], 1 = max |v|), so a few
// extreme curvature spikes do not wash out the map. Returns 1 for empty or
// all-zero input. Deterministic (sorts a copy).
double symmetric_clip_range(const std::vector<double>& values, double quantile = 0.98);

// True when every value is an integer of magnitude <= 32: label data, drawn
// with the categorical map by default.
bool looks_categorical(const std::vector<double>& values);

// sRGB <-> linear light, per component.
double srgb_to_linear(double c);
double linear_to_srgb(double c);

}  // namespace foldkit
