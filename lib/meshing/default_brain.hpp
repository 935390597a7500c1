// The built-in default 22-week brain: a smooth lissencephalic shape defined
// analytically by an implicit function (negative inside), meshed by mesh-prep.
//
// Coordinates (the foldkit frame, as render draws it): x is the longitudinal
// (anterior-posterior) axis, anterior = +x; y is right-left, left = +y, the
// midplane is y = 0; z is inferior-superior, up = +z. Units are model units of the published
// convention (Tallinen et al. 2016, Wang et al.): the mesh is normalised by its largest
// half-extent, so the brain spans about [-1, 1] along x; mesh-prep renormalises anyway.
//
// Shape (p = (x, y, z)):
//   one hemisphere, the left (y > 0), in local y' = y - s:
//     w(x)  = ay (1 - taper x)                 narrower frontal pole
//     h(z)  = (z / az_top)^2            z >= 0 (dome)
//           = |z / az_bottom|^bottom_exponent  z < 0 (flattened base)
//     G(p)  = |x|^pole_exponent + (y' / w(x))^2 + h(z)
//                                           (2: ellipsoidal; > 2 blunter
//                                           frontal and occipital poles)
//     F_l(p) = (sqrt(G) - 1) r              r = distance_scale, so F ~ the
//                                           signed distance near the surface
//   the right hemisphere F_r is the mirror image (y -> -y);
//   whole brain  f = smin(F_l, F_r; blend)   two overlapping hemispheres fused
//     by a smooth minimum (polynomial, radius `blend`), leaving a shallow
//     rounded interhemispheric groove along the midline (deepest on top,
//     where the hemispheres' domes meet), one connected body;
//   half brain   f = smax(F_l, -y; blend)    the left hemisphere cut at the
//     midplane with a rounded edge (one body with a flat medial wall).
//   smin(a, b; k) = min(a, b) - k h^2 / 4,  h = max(k - |a - b|, 0) / k;
//   smax(a, b; k) = -smin(-a, -b; k).
// The defaults are sized so that at BLL 59.0 mm the whole brain holds about
// 58 ml (the study's volume fit gives 58.1 ml at 22 GW; meshed at the default
// spacing: 57.9 ml), is 48 mm wide and 33 mm high, with a groove about 2 mm
// deep on top (1.9 mm: 0.064 model units); see the unit tests.
#pragma once
#include <Eigen/Core>

namespace foldkit {

struct DefaultBrainShape {
  double ay = 0.53;                 // hemisphere half-width (y), model units
  double hemisphere_offset = 0.28;  // s: centre of each hemisphere at y = +-s
  double az_top = 0.63;             // dome height above z = 0
  double az_bottom = 0.495;         // depth of the base below z = 0
  double bottom_exponent = 3.0;     // > 2 flattens the base
  double taper = 0.10;              // relative narrowing per unit x (frontal, +x)
  double pole_exponent = 2.0;       // exponent of |x|: > 2 blunts the x poles (>= 1)
  double blend = 0.10;              // smooth-minimum radius (rounds the groove)
  double distance_scale = 0.6;      // r: scales F to about a signed distance
  bool half = false;                // one hemisphere (the left, y > 0) instead of two
};

// Implicit function of the default brain at p (model units): negative
// inside, positive outside, about the signed distance near the surface.
double default_brain_implicit(const Eigen::Vector3d& p, const DefaultBrainShape& shape = {});

// A ball (centre, radius) that strictly contains the shape.
void default_brain_bounding_ball(const DefaultBrainShape& shape, Eigen::Vector3d& centre,
                                 double& radius);

}  // namespace foldkit
