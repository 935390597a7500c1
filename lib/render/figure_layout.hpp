// Layout of a rendered figure (render): the surface in the middle, a title
// band on top and a colour-bar band at the bottom when asked for, and the
// camera that frames the surface in the free area. Lengths in pixels.
#pragma once
#include "mesh/mesh.hpp"
#include "render/camera.hpp"

namespace foldkit {

struct FigureLayout {
  int width = 0, height = 0;  // the whole image
  int font_scale = 1;         // text magnification
  int text_h = 10;            // height of one line of text: 10 font_scale
  int reserved_top = 0;       // title band: text_h + 2 font_scale, or 0
  int reserved_bottom = 0;    // colour-bar band: 2 text_h + 4 font_scale, or 0
};

// font_scale 0 picks max(1, height / 300).
FigureLayout figure_layout(int width, int height, int font_scale, bool title, bool colour_bar);

// The preset camera (view_camera) framing V (#V by 3, mm): with fixed_scale
// > 0 centred at fixed_scale / zoom mm per pixel, else fitted (fit_camera,
// 4% margin, zoom) to the height left free by the bands; then shifted so the
// surface sits in the middle of the free area.
Camera figure_camera(View view, double azimuth_deg, double elevation_deg, Axes axes,
                     const Points& V, const FigureLayout& layout, double fixed_scale, double zoom);

}  // namespace foldkit
