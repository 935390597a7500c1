// scene-slab: writes the state of a slab with a growing film on top, for the
// validation of the growth model against thin-film wrinkling and creasing
// (lib/model/slab_scene.hpp, results/validation/README.md).
#include <cmath>
#include <string>

#include "core/cli.hpp"
#include "core/error.hpp"
#include "io/state_io.hpp"
#include "model/slab_scene.hpp"
#include "model/state.hpp"

namespace foldkit::cli {

namespace {
struct Options {
  std::string output;
  SlabSceneParams p;
  std::string normal = "z";
  double film = 0;  // only for the message
} opt;
}  // namespace

ToolSpec spec() {
  return {"scene-slab",
          "state of a slab with a growing top film (validation scene)",
          "Writes a grow state .vtu: a box of nx x ny x nz cubic cells of edge a (model "
          "units), each split into 6 positive tets; x is the wrinkling direction, y the "
          "plane-strain direction, z up. distance_to_surface is the depth below the top face, "
          "so grow's --thickness-mm (59 mm per model unit; use --thickening-mm 0) sets the "
          "growing film's thickness H. velocity_mask fixes the bottom, makes the x-ends "
          "rollers and holds every node in y (plane strain). The top surface carries a "
          "deterministic pseudo-random imperfection (uniform in [-amplitude, amplitude] per "
          "column, same for all y) so the instability can pick its wavelength. "
          "--growth-normal sets tet_normal (grow does not grow along it): z grows the film in "
          "x and y (biaxial, as the brain's cortex), y grows it in x and z (uniaxial "
          "plane-strain compression under the constraints, the loading of the analytic "
          "results).",
          {kTallinen2016, kAllen1969}};
}

void usage(App& app) {
  add_output(app, "-o,--output", opt.output, "output state .vtu ('-' = stdout)")->required();
  app.add_option("--nx", opt.p.nx, "cells along x (wrinkling direction)")
      ->check(PositiveNumber)
      ->capture_default_str();
  app.add_option("--ny", opt.p.ny, "cells along y (plane-strain direction)")
      ->check(PositiveNumber)
      ->capture_default_str();
  app.add_option("--nz", opt.p.nz, "cells along z (height)")
      ->check(PositiveNumber)
      ->capture_default_str();
  app.add_option("--spacing", opt.p.spacing, "cell edge a, model units (stored as mesh_spacing)")
      ->check(PositiveNumber)
      ->capture_default_str();
  app.add_option("--amplitude", opt.p.amplitude,
                 "top-surface imperfection amplitude, model units, < spacing/4")
      ->check(NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--seed", opt.p.seed, "imperfection seed")->capture_default_str();
  app.add_option("--growth-normal", opt.normal, "tet_normal axis: z (default) or y")
      ->check(IsMember({"x", "y", "z"}))
      ->capture_default_str();
  app.add_option("--film-layers", opt.p.film_layers,
                 "graded mesh: layers through the top --film-thickness (0 = uniform grid); "
                 "mesh_spacing becomes the smallest cell edge")
      ->check(NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--film-thickness", opt.p.film_thickness,
                 "film thickness h of the graded mesh, model units, in (0, nz spacing)")
      ->check(NonNegativeNumber);
  app.add_flag("--mirror-cells", opt.p.mirror_cells,
               "mirror every odd cell along x, so the roller ends are exact mirror planes of "
               "the mesh (a flat film then stays flat)");
  app.add_flag("--sharp-film", opt.p.sharp_film,
               "growth_mask 1 in the film's tets and 0 below (needs --film-layers; run grow "
               "with a large --thickness-mm so gm is 1 in the film: a sharp film)");
}

void run() {
  opt.p.growth_normal_axis = opt.normal == "x" ? 0 : opt.normal == "y" ? 1 : 2;
  const State s = slab_scene(opt.p);
  write_state(s, opt.output);
  info("slab " + std::to_string(s.X.rows()) + " nodes, " + std::to_string(s.tets.rows()) +
       " tets, Lx = " + std::to_string(opt.p.nx * opt.p.spacing) +
       (opt.p.film_layers > 0 ? ", mesh_spacing = " + std::to_string(s.mesh_spacing) : "") +
       ", Lz = " + std::to_string(opt.p.nz * opt.p.spacing) + " model units");
}

}  // namespace foldkit::cli
