// Software rasteriser for triangle surfaces: orthographic camera presets, a
// z-buffer, per-pixel (Phong) shading with a headlight and a fill light,
// screen-space crease darkening (ambient occlusion) so sulci read as dark
// valleys, and supersampling for anti-aliasing. No display, no GPU.
//
// The camera (presets, framing) is in render/camera.hpp.
//
// Determinism: every sample is computed by exactly one thread from inputs
// processed in a fixed order, so the image bytes do not depend on the thread
// count.
#pragma once
#include <vector>

#include "mesh/mesh.hpp"
#include "render/camera.hpp"
#include "render/colormap.hpp"
#include "render/image.hpp"

namespace foldkit {

struct RenderOptions {
  int width = 800, height = 600;  // output pixels
  int supersample = 3;            // samples per pixel along each axis (1 = none)
  Rgb background{1, 1, 1};
  Rgb surface{0.80, 0.77, 0.72};   // colour without per-vertex colours (sRGB)
  double ambient_occlusion = 0.7;  // strength of crease darkening in [0, 1] (0 = off)
  double ao_radius_mm = 0;         // 0: 3% of the larger image side, in mm
};

// Draws the triangles F (#F by 3, indices into V) of the surface V (#V by 3,
// mm) seen by `camera`. vertex_colors: empty (uniform opts.surface) or #V
// sRGB colours, interpolated across triangles, or with nearest_vertex taken
// from the vertex with the largest barycentric weight (for labels, which must
// not blend). Returns an RGB image opts.width by opts.height. Throws Error for
// bad sizes, out-of-range indices or non-finite coordinates.
Image rasterise(const Points& V, const Tris& F, const Camera& camera, const RenderOptions& opts,
                const std::vector<Rgb>& vertex_colors = {}, bool nearest_vertex = false);

}  // namespace foldkit
