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
//
// Graded film (film_layers > 0): the top film_thickness h of the box is cut
// into film_layers equal layers (h / film_layers thick) and the rest below
// into ceil((Lz - h) / a) equal layers, so a thin film gets several linear
// elements through its thickness without refining x or the substrate.
// mesh_spacing is then the smallest cell edge (grow's dt and its step-size
// limit scale with it). With sharp_film (needs film_layers > 0) growth_mask
// is 1 in the film's tets and 0 below: run grow with a large H (e.g.
// --thickness-mm 5900, gm = 1 - 4.5e-5 in the film) and the film is a sharp
// step in stiffness and growth (mu_f above depth h, mu_s below), as in the
// thin-film theory, instead of grow's smooth gm step of width 0.6 H.
//
// Mirror cells: the Kuhn subdivision is not symmetric under x -> -x, so the
// rollers are not exact mirror planes of the mesh: the nodal volume average
// of a roller node sees other tets than an interior node, and the flat
// compressed state is not uniform in x (it carries a forced cos mode of
// about the seeded imperfection's size, results/validation/ELEMENTS.md).
// With mirror_cells every odd cell along x is the mirror image in x of the
// Kuhn cell (diagonal (1,0,0)-(0,1,1)); faces still match (the x = const
// faces keep their diagonal), and every plane x = i a, the rollers
// included, is a mirror plane of the mesh.
#pragma once
#include <cstdint>
#include <vector>

#include "model/state.hpp"

namespace foldkit {

struct SlabSceneParams {
  int nx = 160, ny = 1, nz = 40;  // cells along x, y, z
  double spacing = 0.01;          // a, cell edge, model units
  double amplitude = 1e-4;        // top-surface imperfection amplitude, model units
  std::uint64_t seed = 1;
  int growth_normal_axis = 2;  // tet_normal = unit vector along this axis (2 = +z)
  int film_layers = 0;         // 0: uniform grid; else layers through the top film_thickness
  double film_thickness = 0;   // h, model units, in (0, nz a) when film_layers > 0
  bool sharp_film = false;     // growth_mask 1 in the film, 0 below (needs film_layers)
  bool mirror_cells = false;   // odd cells along x are mirrored Kuhn cells (see above)
};

// Node layers along z (bottom to top), model units: nz + 1 values k a for
// the uniform grid, else the graded levels described above.
std::vector<double> slab_levels(const SlabSceneParams& p);

// Throws Error for non-positive counts, spacing, or amplitude >= spacing / 4
// (which could invert tets; with a graded film, >= the film layer / 4), a
// film thickness outside (0, nz a) or sharp_film without film_layers.
State slab_scene(const SlabSceneParams& p);

// Node index of grid node (i, j, k) in the state built from p (k indexes
// slab_levels).
inline int slab_node(const SlabSceneParams& p, int i, int j, int k) {
  return i + (p.nx + 1) * (j + (p.ny + 1) * k);
}

}  // namespace foldkit
