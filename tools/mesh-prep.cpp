// mesh-prep: the reference state of a growth run at GA 22 (docs/design.md section 4)
// from the built-in default brain, a closed surface or a tet mesh.
#include <chrono>
#include <iostream>

#include "core/atomic_file.hpp"
#include "core/cli.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "core/provenance.hpp"
#include "io/state_io.hpp"
#include "mesh/mesh_quality.hpp"
#include "meshing/mesh_prep.hpp"
#include "model/state.hpp"

namespace foldkit::cli {
namespace {
// Default resolution of the default brain (model units). Chosen so that
// mesh-prep takes a few seconds and the demo (22 -> 34 GW) stays short: at
// 0.05 the mesh has about 46k tets and a = 0.0486, so dt = 0.05 sqrt(rho a^2
// / K) = 1.09e-4 (rho 0.01, K 5), t(34) = 0.516 takes about 4750 steps, and
// at 50 ns per tet-step that is about 11 s of force kernel. 0.035 gives about
// 118k tets (about 40 s); see tests/bench/bench_mesh_prep.sh.
constexpr double kSurfaceSpacing = 0.05;
constexpr double kInteriorSpacing = 0.15;
constexpr double kFineDepth = 0.05;
constexpr double kGrading = 0.5;

std::string g_input, g_output, g_report, g_distance = "triangle", g_mask = "uniform",
                                         g_midplane_axis = "y";
bool g_half = false, g_no_optimise = false, g_remesh = false;
double g_surface = kSurfaceSpacing, g_surface_mm = 0, g_interior = kInteriorSpacing,
       g_fine_depth = kFineDepth, g_grading = kGrading, g_sliver = 12.0, g_midplane_offset = 0;
int g_hemispheres = 0;
Option *g_opt_surface = nullptr, *g_opt_surface_mm = nullptr, *g_opt_half = nullptr,
       *g_opt_hemi = nullptr;

}  // namespace

ToolSpec spec() {
  return {"mesh-prep",
          "prepare the reference state of a growth run at GA 22",
          "With no INPUT: the built-in default 22-week brain (two fused lissencephalic "
          "hemispheres with a shallow interhemispheric groove, flattened base, narrower frontal "
          "pole; BLL 59 mm, about 58 ml; lib/meshing/default_brain.hpp), meshed with CGAL Mesh_3. "
          "INPUT a closed surface (.vtu .vtk .gii .stl .off): checked (closed, 2-manifold, one "
          "component, no self-intersection) and meshed the same way. INPUT a tet mesh (.vtu, "
          ".mesh): used as is after orientation repair.\n"
          "Then: normalisation (centroid, largest half-extent maxd: the brain spans about "
          "[-1, 1]), longitudinal axis and BLL, outward reference normals, distance to surface, "
          "tet normals, mesh spacing a, growth mask, hemispheres; writes the state at GA 22.\n"
          "Units: lengths in model units; '-mm' options use the published convention of the "
          "thicknesses: 1 model unit = 59 mm (the BLL at 22 GW), so a spacing in mm compares "
          "directly with the cortical thickness Hi in mm. (A brain normalised this way is about 2 "
          "model units long, so at its zoom to BLL 59 mm one model unit is about 29.5 mm of the "
          "output surface: the published convention, kept as is.)\n"
          "Input surfaces are in their own units; spacings are converted with the surface's "
          "largest half-extent (model = input / maxd).",
          {kTallinen2016, kStudy}};
}

void usage(App& app) {
  app.add_option("INPUT", g_input, "closed surface or tet mesh; none: the built-in default brain");
  add_output(app, "-o,--output", g_output, "state .vtu to write ('-' = stdout)")->required();
  g_opt_half = app.add_flag(
      "--half", g_half, "default brain: one hemisphere (the left, +y) instead of the whole brain");
  g_opt_surface =
      app.add_option("--surface-spacing", g_surface, "target surface edge length, model units")
          ->capture_default_str()
          ->check(PositiveNumber);
  g_opt_surface_mm = app.add_option("--surface-spacing-mm", g_surface_mm,
                                    "target surface edge length, mm (1 model unit = 59 mm)")
                         ->check(PositiveNumber)
                         ->excludes(g_opt_surface);
  app.add_option("--interior-spacing", g_interior,
                 "target edge length deep inside, model units (coarser than the surface)")
      ->capture_default_str()
      ->check(PositiveNumber);
  app.add_option("--fine-depth", g_fine_depth,
                 "depth below the surface meshed at the surface spacing, model units")
      ->capture_default_str()
      ->check(NonNegativeNumber);
  app.add_option("--grading", g_grading,
                 "growth of the edge length per unit depth beyond --fine-depth (dimensionless)")
      ->capture_default_str()
      ->check(NonNegativeNumber);
  app.add_option("--sliver-bound", g_sliver,
                 "smallest dihedral angle sought by sliver perturbation and exudation, degrees")
      ->capture_default_str()
      ->check(Range(0.0, 30.0));
  app.add_flag("--no-optimise", g_no_optimise, "skip sliver perturbation and exudation");
  app.add_flag("--remesh", g_remesh,
               "INPUT a tet mesh: keep only its boundary surface and mesh it afresh at the "
               "spacing options (for poor input meshes: tiny nodes, slivers)");
  app.add_option("--distance", g_distance,
                 "distance to surface: 'triangle' (nearest surface triangle) or 'node' (nearest "
                 "surface node, as the public codes)")
      ->capture_default_str()
      ->check(IsMember({"triangle", "node"}));
  app.add_option("--growth-mask", g_mask,
                 "'uniform' (gr = 1) or 'basal' (Tallinen's non-growing basal ellipsoid, "
                 "model coordinates, x longitudinal, z up)")
      ->capture_default_str()
      ->check(IsMember({"uniform", "basal"}));
  g_opt_hemi = app.add_option("--hemispheres", g_hemispheres,
                              "1 (half brain) or 2 (whole brain: midplane constraint); "
                              "default: 2 for the default brain, 1 with --half or an INPUT")
                   ->check(IsMember({1, 2}));
  app.add_option("--midplane-axis", g_midplane_axis,
                 "INPUT with --hemispheres 2: axis normal to the midplane (x, y, z)")
      ->capture_default_str();
  app.add_option("--midplane-offset", g_midplane_offset,
                 "INPUT with --hemispheres 2: midplane position along its axis, model units")
      ->capture_default_str();
  add_output(app, "--report", g_report,
             "also write the summary as JSON to this file ('-' = stdout)");
}

void run() {
  const auto start = std::chrono::steady_clock::now();
  MeshPrepArgs args;
  args.input = g_input, args.half = g_half;
  args.surface_spacing = g_surface, args.surface_spacing_given = g_opt_surface->count() > 0;
  if (g_opt_surface_mm->count()) args.surface_spacing_mm = g_surface_mm;
  args.interior_spacing = g_interior, args.fine_depth = g_fine_depth, args.grading = g_grading;
  args.optimise = !g_no_optimise, args.sliver_bound_deg = g_sliver;
  // Parsed here rather than in plan_mesh_prep: the reference makes the linker
  // take distance_to_surface.o before tetrahedralise.o, and the two objects'
  // copies of an inline CGAL function round differently in the last bit, so
  // this keeps distance_to_surface (and every state) byte for byte as before.
  args.distance = parse_distance_method(g_distance);
  args.growth_mask = g_mask;
  if (g_opt_hemi->count()) args.hemispheres = g_hemispheres;
  args.midplane_axis = g_midplane_axis, args.midplane_offset = g_midplane_offset;
  args.remesh = g_remesh;
  const MeshPrepPlan plan = plan_mesh_prep(args);

  // Mesh_3 reports no progress of its own: the bar moves by stage, weighted
  // by their usual share of the time (meshing most).
  Progress progress("mesh-prep", 100.0, quiet(), 25.0);
  const TetMesh mesh = mesh_prep_input(plan, info, warn);
  progress.update(75.0, "preparing the reference state");
  PrepareReport rep;
  State s =
      with_context(plan.source, [&] { return prepare_state(mesh.V, mesh.T, plan.prepare, &rep); });
  const MeshQuality q = mesh_quality(s.X, s.tets);
  progress.update(90.0, "writing");
  write_state(s, g_output);
  progress.finish();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (const std::string& line : mesh_prep_summary(rep, q, s, g_output, seconds)) info(line);

  if (g_report.empty()) return;
  const std::string text =
      json_with_provenance(mesh_prep_report_json(plan.source, rep, q, s, seconds));
  if (g_report == "-")
    std::cout << text;
  else
    write_file_atomic(g_report, text);
}

}  // namespace foldkit::cli
