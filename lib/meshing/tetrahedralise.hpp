// Tetrahedral meshing of a solid (CGAL Mesh_3, kept out of this header):
// either an implicit function or a closed triangle surface, with a graded
// size field (fine near the surface, coarser inside) and sliver removal
// (perturbation then exudation). Deterministic: fixed random seeds and no
// time limits, so the same input gives the same mesh bit for bit.
//
// Lengths are in the input's units (model units for the default brain).
#pragma once
#include <Eigen/Core>
#include <functional>

#include "mesh/mesh.hpp"

namespace foldkit {

struct TetrahedraliseOptions {
  // Target edge length on the surface.
  double surface_spacing = 0.04;
  // Target edge length deep inside (>= surface_spacing).
  double interior_spacing = 0.12;
  // Depth below the surface down to which elements keep the surface
  // spacing (so the cortex gets several elements across its thickness).
  double fine_depth = 0.06;
  // Beyond fine_depth the target edge grows by `grading` per unit depth,
  // up to interior_spacing.
  double grading = 0.5;
  // Surface approximation: largest distance between a surface triangle's
  // circumcentre and the true surface; 0 means 0.1 surface_spacing.
  double approximation = 0.0;
  double facet_angle_deg = 25.0;   // lower bound on surface triangle angles
  double radius_edge_ratio = 2.5;  // upper bound, tets (before optimisation)
  bool optimise = true;            // sliver perturbation and exudation
  double sliver_bound_deg = 12.0;  // target smallest dihedral angle for both
  // Mesh_3 bounds radii, these options are edge lengths: facet_size =
  // facet_radius_per_edge surface_spacing, cell_size = cell_radius_per_edge
  // edge target. Calibrated so the mean surface edge comes out near
  // surface_spacing on the default brain (see the unit tests).
  double facet_radius_per_edge = 0.75;
  double cell_radius_per_edge = 0.85;
};

// Signed implicit function: negative inside, positive outside, and near the
// surface about the signed distance (the size field reads -f as depth).
using ImplicitFunction = std::function<double(const Eigen::Vector3d&)>;

// Meshes {p : f(p) < 0} inside the ball (centre, radius), on whose sphere f
// must be positive everywhere.
//   V  #V by 3 vertex positions (input units)
//   T  #T by 4 vertex indices, every tet of positive volume
// Throws Error when the result is empty or meshing fails.
void tetrahedralise_implicit(const ImplicitFunction& f, const Eigen::Vector3d& centre,
                             double radius, const TetrahedraliseOptions& opt, Points& V, Tets& T);

// Meshes the solid bounded by a closed, consistently oriented, 2-manifold,
// self-intersection-free triangle surface (check with check_closed_surface
// first).
//   SV #SV by 3 surface vertex positions, SF #SF by 3 triangles (0-based)
//   V, T as above
void tetrahedralise_surface(const Points& SV, const Tris& SF, const TetrahedraliseOptions& opt,
                            Points& V, Tets& T);

}  // namespace foldkit
