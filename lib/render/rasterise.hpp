// Software rasteriser for triangle surfaces: orthographic camera presets, a
// z-buffer, per-pixel (Phong) shading with a headlight and a fill light,
// screen-space crease darkening (ambient occlusion) so sulci read as dark
// valleys, and supersampling for anti-aliasing. No display, no GPU.
//
// Anatomical axes of foldkit states and surfaces (the presets are fixed to
// them; see docs/design.md section 5): +x anterior (x is the longitudinal axis), +y left,
// +z superior. Lateral views the left side (anterior on the image's left),
// medial the right side (the medial wall of a left hemisphere), dorsal from
// above (anterior up), ventral from below, frontal from the front, occipital
// from behind (superior up in those four side views).
//
// Determinism: every sample is computed by exactly one thread from inputs
// processed in a fixed order, so the image bytes do not depend on the thread
// count.
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "mesh/mesh.hpp"
#include "render/colormap.hpp"
#include "render/image.hpp"

namespace foldkit {

enum class View { Lateral, Medial, Dorsal, Ventral, Frontal, Occipital };

// Parses a preset name; throws UsageError listing the presets otherwise.
View parse_view(const std::string& name);

// Orthographic camera. right, up, forward: orthonormal, right-handed
// (right x up = -forward), forward pointing from the viewer into the scene.
// (centre_right, centre_up): the world position (mm along right and up)
// drawn at the image centre. mm_per_pixel: size of one output pixel.
struct Camera {
  Eigen::Vector3d right{0, 1, 0}, up{0, 0, 1}, forward{-1, 0, 0};
  double centre_right = 0, centre_up = 0;
  double mm_per_pixel = 1;
};

// Axes of a preset, then turned by azimuth (degrees, about the image's up
// axis, positive turns the object to the viewer's right... i.e. the camera
// moves left) and elevation (degrees, camera moves up). Centre and scale are
// left at their defaults: call fit_camera or centre_camera next.
// Anatomical frame of the input: Foldkit = +x anterior, +y left, +z superior
// (states and surfaces); Ras = +x right, +y anterior, +z superior (NIfTI /
// GIFTI / FreeSurfer / dHCP world coordinates).
enum class Axes { Foldkit, Ras };
Axes parse_axes(const std::string& name);  // "foldkit" or "ras"; UsageError otherwise

Camera view_camera(View view, double azimuth_deg = 0, double elevation_deg = 0,
                   Axes axes = Axes::Foldkit);

// Centres the projected bounding box of V (#V by 3, mm) in the image and
// chooses mm_per_pixel so it fills the image minus `margin` (fraction of the
// width and height on each side), divided by `zoom`. Throws Error for an empty
// or degenerate point set.
void fit_camera(Camera& camera, const Points& V, int width, int height, double margin = 0.04,
                double zoom = 1);
// Centres the projected bounding box of V only (for a fixed mm_per_pixel).
void centre_camera(Camera& camera, const Points& V);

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
