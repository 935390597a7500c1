// Orthographic camera of the software rasteriser: presets on fixed
// anatomical axes, turned by azimuth and elevation, and framing of a point set.
//
// Anatomical axes of foldkit states and surfaces (the presets are fixed to
// them; see docs/design.md section 5): +x anterior (x is the longitudinal axis), +y left,
// +z superior. Lateral views the left side (anterior on the image's left),
// medial the right side (the medial wall of a left hemisphere), dorsal from
// above (anterior up), ventral from below, frontal from the front, occipital
// from behind (superior up in those four side views).
#pragma once
#include <Eigen/Core>
#include <string>

#include "mesh/mesh.hpp"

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

}  // namespace foldkit
