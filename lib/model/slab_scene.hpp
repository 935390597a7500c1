// A slab with a growing film on top: the simplest scene in which the growth
// model wrinkles (stiff film) or creases (equal stiffness), for validation
// against the thin-film and creasing results (results/validation/README.md).
//
// Geometry, model units: nodes on the grid (i a, j a, k a), i in [0, nx],
// j in [0, ny], k in [0, nz]; x is the wrinkling direction (length Lx = nx a),
// y the plane-strain direction (depth Ly = ny a), z up (height Lz = nz a, top
// face z = Lz). Every hexahedral cell is split into the 6 tets of its Kuhn
// (Freudenthal) subdivision along the (0,0,0)-(1,1,1) diagonal, which is the
// same in every cell, so faces match across cells; each tet is ordered to have
// positive volume.
//
// Growth: distance_to_surface y = Lz - Z (depth below the nominal top face),
// so grow's grey-matter indicator gm = 1 / (1 + exp(10 (ybar/H - 1))) is a
// smooth step of width about 0.3 H around ybar = H; run grow with the film
// thickness h as H (--thickness-mm 59 h, --thickening-mm 0). The integral of
// gm over depth is H (to 5e-6 relative), which is how h is defined here.
//
// Boundary conditions (velocity_mask): bottom nodes fixed (0,0,0); the
// x-ends rollers (x component 0); every node 0 in y (plane strain).
//
// Imperfection: the top nodes of each column i are raised by the same
// deterministic pseudo-random amount, uniform in [-amplitude, amplitude]
// (splitmix64 of seed and i, so portable across standard libraries), in both
// reference and current positions: a stress-free imperfection.
#pragma once
#include <cstdint>

#include "model/state.hpp"

namespace foldkit {

struct SlabSceneParams {
  int nx = 160, ny = 1, nz = 40;  // cells along x, y, z
  double spacing = 0.01;          // a, cell edge, model units
  double amplitude = 1e-4;        // top-surface imperfection amplitude, model units
  std::uint64_t seed = 1;
  int growth_normal_axis = 2;  // tet_normal = unit vector along this axis (2 = +z)
};

// Throws Error for non-positive counts, spacing, or amplitude >= spacing / 4
// (which could invert tets).
State slab_scene(const SlabSceneParams& p);

// Node index of grid node (i, j, k) in the state built from p.
inline int slab_node(const SlabSceneParams& p, int i, int j, int k) {
  return i + (p.nx + 1) * (j + (p.ny + 1) * k);
}

}  // namespace foldkit
