#include "render/figure_layout.hpp"

#include <algorithm>

namespace foldkit {

FigureLayout figure_layout(int width, int height, int font_scale, bool title, bool colour_bar) {
  FigureLayout l;
  l.width = width, l.height = height;
  l.font_scale = font_scale > 0 ? font_scale : std::max(1, height / 300);
  const int fs = l.font_scale;
  l.text_h = 10 * fs;
  l.reserved_top = title ? l.text_h + 2 * fs : 0;
  l.reserved_bottom = colour_bar ? 2 * l.text_h + 4 * fs : 0;
  return l;
}

Camera figure_camera(View view, double azimuth_deg, double elevation_deg, Axes axes,
                     const Points& V, const FigureLayout& l, double fixed_scale, double zoom) {
  Camera cam = view_camera(view, azimuth_deg, elevation_deg, axes);
  if (fixed_scale > 0) {
    centre_camera(cam, V);
    cam.mm_per_pixel = fixed_scale / zoom;
  } else {
    fit_camera(cam, V, l.width, std::max(1, l.height - l.reserved_top - l.reserved_bottom), 0.04,
               zoom);
  }
  // Shift the picture to the middle of the free area.
  cam.centre_up += 0.5 * (l.reserved_bottom - l.reserved_top) * cam.mm_per_pixel;
  return cam;
}

}  // namespace foldkit
