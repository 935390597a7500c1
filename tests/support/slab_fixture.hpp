// Slab scenes for the unit tests (lib/model/slab_scene.hpp): the parameter
// sets that the slab-scene, slab-onset and tet10 tests build their meshes
// from, and the reference volume of one of the scene's tets.
#pragma once
#include "mesh/boundary.hpp"
#include "model/slab_scene.hpp"

namespace foldkit {

// A box of nx x ny x nz cells of edge `spacing` (model units) whose top is
// raised by at most `amplitude` (model units; 0: flat); every other field at
// its default (uniform grid, Kuhn cells, seed 1, growth normal +z).
inline SlabSceneParams test_slab_box(int nx, int ny, int nz, double spacing, double amplitude = 0) {
  SlabSceneParams p;
  p.nx = nx;
  p.ny = ny;
  p.nz = nz;
  p.spacing = spacing;
  p.amplitude = amplitude;
  return p;
}

// The thin-film scene (docs/design.md section 6.4): a flat box nx x 1 x nz
// cells of edge `spacing` whose top `thickness` (model units) is a sharp
// film of `layers` layers, with mirror cells.
inline SlabSceneParams test_sharp_film_slab(int nx, int nz, double spacing, int layers,
                                            double thickness) {
  SlabSceneParams p = test_slab_box(nx, 1, nz, spacing);
  p.film_layers = layers;
  p.film_thickness = thickness;
  p.sharp_film = true;
  p.mirror_cells = true;
  return p;
}

// Volume of tet t of s in the reference configuration X (model units^3;
// positive for the scene's orientation).
inline double test_reference_tet_volume(const State& s, int t) {
  return tet_volume(s.X.row(s.tets(t, 0)).transpose(), s.X.row(s.tets(t, 1)).transpose(),
                    s.X.row(s.tets(t, 2)).transpose(), s.X.row(s.tets(t, 3)).transpose());
}

}  // namespace foldkit
