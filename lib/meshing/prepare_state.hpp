// The reference configuration of a growth run (docs/design.md section 4): from a
// tetrahedral mesh in any units to the State at GA 22 that `grow` starts from.
//
// Conventions (the published ones, Tallinen et al. 2016 and Wang et al.):
// model coordinates are X = (input - cog) / maxd, cog the centroid of the
// nodes and maxd the largest half-extent of the nodes about cog along the
// three coordinate axes, so the brain spans about [-1, 1]. Thicknesses and
// other lengths given in mm map to model units through 59 mm (the BLL at
// 22 GW; growth_schedule.hpp), whatever the mesh's own BLL in model units
// (about 2 for a brain whose longest axis is a coordinate axis). Output
// surfaces are zoomed separately so that their BLL equals the BLL model.
#pragma once
#include <Eigen/Core>
#include <cstddef>

#include "mesh/mesh.hpp"
#include "meshing/distance_to_surface.hpp"
#include "model/state.hpp"

namespace foldkit {

enum class GrowthMask {
  Uniform,  // gr = 1 everywhere
  // Tallinen's non-growing basal region, in model coordinates: per node
  // r = |(0.714 (X + 0.1), Y, Z - 0.05)|, gr = 1 for r >= 0.6 and
  // max(0, 1 - 10 (0.6 - r)) inside; per tet the mean of its four nodes.
  // It assumes x longitudinal and z up, as in the default brain.
  Basal,
};

struct PrepareOptions {
  DistanceMethod distance = DistanceMethod::Triangle;
  GrowthMask growth_mask = GrowthMask::Uniform;
  int hemispheres = 1;    // 1 half brain, 2 whole brain (midplane constraint)
  int midplane_axis = 1;  // 0 x, 1 y, 2 z: the plane X[axis] = offset
  // The midplane's offset: in input coordinates when midplane_in_input_units,
  // else in model units.
  double midplane_offset = 0.0;
  bool midplane_in_input_units = false;
};

struct PrepareReport {
  std::size_t nodes = 0, tets = 0, surface_triangles = 0, surface_nodes = 0;
  long surface_euler = 0;             // V - E + F of the boundary (2 for a sphere)
  std::size_t nonmanifold_edges = 0;  // boundary edges in more than two faces
  double mesh_spacing = 0;            // a, model units (mean surface edge)
  double bll_model = 0;               // extent along the long axis, model units
  double volume_model = 0;            // model units^3
  double zoom22_mm = 0;               // mm per model unit making BLL 59 mm
  double volume_ml_at_bll59 = 0;      // volume at that zoom, ml
  double min_tet_volume_model = 0;
};

// V #V by 3 node positions (any units), T #T by 4 tets. Every tet must have
// positive volume (read_mesh and tetrahedralise_* guarantee it); throws
// Error otherwise, or on an empty mesh. Returns the state at GA 22, t 0,
// step 0, x = X, v = 0.
State prepare_state(const Points& V, const Tets& T, const PrepareOptions& opt,
                    PrepareReport* report = nullptr);

}  // namespace foldkit
