// mesh-prep: the reference state of a growth run at GA 22 (docs/design.md section 4)
// from the built-in default brain, a closed surface or a tet mesh.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "core/atomic_file.hpp"
#include "core/cli.hpp"
#include "core/error.hpp"
#include "core/progress.hpp"
#include "io/mesh_io.hpp"
#include "io/state_io.hpp"
#include "mesh/check_closed_surface.hpp"
#include "mesh/mesh_quality.hpp"
#include "meshing/default_brain.hpp"
#include "meshing/prepare_state.hpp"
#include "meshing/tetrahedralise.hpp"
#include "model/growth_schedule.hpp"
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
bool g_half = false, g_no_optimise = false;
double g_surface = kSurfaceSpacing, g_surface_mm = 0, g_interior = kInteriorSpacing,
       g_fine_depth = kFineDepth, g_grading = kGrading, g_sliver = 12.0, g_midplane_offset = 0;
int g_hemispheres = 0;
CLI::Option *g_opt_surface = nullptr, *g_opt_surface_mm = nullptr, *g_opt_half = nullptr,
            *g_opt_hemi = nullptr;

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

int parse_axis(const std::string& a) {
  if (a == "x") return 0;
  if (a == "y") return 1;
  if (a == "z") return 2;
  throw UsageError("--midplane-axis must be x, y or z, not '" + a + "'");
}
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

void usage(CLI::App& app) {
  app.add_option("INPUT", g_input, "closed surface or tet mesh; none: the built-in default brain");
  add_output(app, "-o,--output", g_output, "state .vtu to write ('-' = stdout)")->required();
  g_opt_half = app.add_flag(
      "--half", g_half, "default brain: one hemisphere (the left, +y) instead of the whole brain");
  g_opt_surface =
      app.add_option("--surface-spacing", g_surface, "target surface edge length, model units")
          ->capture_default_str()
          ->check(CLI::PositiveNumber);
  g_opt_surface_mm = app.add_option("--surface-spacing-mm", g_surface_mm,
                                    "target surface edge length, mm (1 model unit = 59 mm)")
                         ->check(CLI::PositiveNumber)
                         ->excludes(g_opt_surface);
  app.add_option("--interior-spacing", g_interior,
                 "target edge length deep inside, model units (coarser than the surface)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--fine-depth", g_fine_depth,
                 "depth below the surface meshed at the surface spacing, model units")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--grading", g_grading,
                 "growth of the edge length per unit depth beyond --fine-depth (dimensionless)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--sliver-bound", g_sliver,
                 "smallest dihedral angle sought by sliver perturbation and exudation, degrees")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 30.0));
  app.add_flag("--no-optimise", g_no_optimise, "skip sliver perturbation and exudation");
  app.add_option("--distance", g_distance,
                 "distance to surface: 'triangle' (nearest surface triangle) or 'node' (nearest "
                 "surface node, as the public codes)")
      ->capture_default_str()
      ->check(CLI::IsMember({"triangle", "node"}));
  app.add_option("--growth-mask", g_mask,
                 "'uniform' (gr = 1) or 'basal' (Tallinen's non-growing basal ellipsoid, "
                 "model coordinates, x longitudinal, z up)")
      ->capture_default_str()
      ->check(CLI::IsMember({"uniform", "basal"}));
  g_opt_hemi = app.add_option("--hemispheres", g_hemispheres,
                              "1 (half brain) or 2 (whole brain: midplane constraint); "
                              "default: 2 for the default brain, 1 with --half or an INPUT")
                   ->check(CLI::IsMember({1, 2}));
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
  if (!g_input.empty() && g_half) throw UsageError("--half applies to the default brain only");
  const int axis = parse_axis(g_midplane_axis);

  TetrahedraliseOptions topt;
  topt.surface_spacing = g_opt_surface_mm->count() ? mm_to_model(g_surface_mm) : g_surface;
  topt.interior_spacing = std::max(g_interior, topt.surface_spacing);
  topt.fine_depth = g_fine_depth;
  topt.grading = g_grading;
  topt.optimise = !g_no_optimise;
  topt.sliver_bound_deg = g_sliver;

  PrepareOptions popt;
  popt.distance = parse_distance_method(g_distance);
  popt.growth_mask = g_mask == "basal" ? GrowthMask::Basal : GrowthMask::Uniform;

  // Mesh_3 reports no progress of its own: the bar moves by stage, weighted
  // by their usual share of the time (meshing most).
  Progress progress("mesh-prep", 100.0, quiet(), 25.0);
  Points V;
  Tets T;
  std::string source;
  if (g_input.empty()) {
    DefaultBrainShape shape;
    shape.half = g_half;
    source = g_half ? "default brain (half)" : "default brain";
    Eigen::Vector3d c;
    double r;
    default_brain_bounding_ball(shape, c, r);
    info("meshing the " + source + ", surface spacing " + fmt("%.4g", topt.surface_spacing) +
         ", interior " + fmt("%.4g", topt.interior_spacing) + " model units");
    tetrahedralise_implicit(
        [&](const Eigen::Vector3d& p) { return default_brain_implicit(p, shape); }, c, r, topt, V,
        T);
    popt.hemispheres = g_opt_hemi->count() ? g_hemispheres : (g_half ? 1 : 2);
    if (popt.hemispheres == 2 && g_half)
      throw UsageError("--half gives one hemisphere; --hemispheres 2 contradicts it");
    // The default brain's midplane is y = 0 in its own coordinates.
    popt.midplane_axis = 1;
    popt.midplane_offset = 0.0;
    popt.midplane_in_input_units = true;
  } else {
    source = g_input;
    Mesh m = read_mesh(g_input);
    popt.hemispheres = g_opt_hemi->count() ? g_hemispheres : 1;
    popt.midplane_axis = axis;
    popt.midplane_offset = g_midplane_offset;
    if (m.is_surface()) {
      const Tris F = m.cells;
      with_context(g_input, [&] { check_closed_surface(m.points, F); });
      const Eigen::RowVector3d c = m.points.colwise().mean();
      const double maxd = (m.points.rowwise() - c).cwiseAbs().maxCoeff();
      TetrahedraliseOptions o = topt;
      for (double* l : {&o.surface_spacing, &o.interior_spacing, &o.fine_depth}) *l *= maxd;
      o.grading = topt.grading;
      info("meshing the surface of " + g_input + " (" + std::to_string(m.num_cells()) +
           " triangles), surface spacing " + fmt("%.4g", o.surface_spacing) + " input units");
      with_context(g_input, [&] { tetrahedralise_surface(m.points, F, o, V, T); });
    } else {
      if (g_opt_surface->count() || g_opt_surface_mm->count())
        warn("INPUT is a tet mesh, used as is: spacing options are ignored");
      // Nodes no tet uses (some exported meshes keep them) would float free
      // in the simulation: drop them, keeping the others' order.
      std::vector<int> id(static_cast<std::size_t>(m.num_points()), -1);
      for (Eigen::Index i = 0; i < m.cells.size(); ++i) id[m.cells.data()[i]] = 0;
      int n = 0;
      for (int& k : id)
        if (k == 0) k = n++;
      if (n < m.num_points())
        warn(g_input + ": dropping " + std::to_string(m.num_points() - n) +
             " nodes used by no tetrahedron");
      V.resize(n, 3);
      for (Eigen::Index i = 0; i < m.num_points(); ++i)
        if (id[i] >= 0) V.row(id[i]) = m.points.row(i);
      T.resize(m.num_cells(), 4);
      for (Eigen::Index t = 0; t < m.num_cells(); ++t)
        for (int k = 0; k < 4; ++k) T(t, k) = id[m.cells(t, k)];
    }
  }

  progress.update(75.0, "preparing the reference state");
  PrepareReport rep;
  State s = with_context(source, [&] { return prepare_state(V, T, popt, &rep); });
  const MeshQuality q = mesh_quality(s.X, s.tets);
  progress.update(90.0, "writing");
  write_state(s, g_output);
  progress.finish();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  info(std::to_string(rep.nodes) + " nodes, " + std::to_string(rep.tets) + " tets, " +
       std::to_string(rep.surface_triangles) + " surface triangles (" +
       std::to_string(rep.surface_nodes) + " surface nodes, Euler characteristic " +
       std::to_string(rep.surface_euler) + ")");
  info("a = " + fmt("%.5f", rep.mesh_spacing) + " model units (" +
       fmt("%.3f", model_to_mm(rep.mesh_spacing)) + " mm at 59 mm per unit); BLL " +
       fmt("%.4f", rep.bll_model) + " model units = 59.0 mm at zoom " + fmt("%.3f", rep.zoom22_mm) +
       " mm per unit; volume " + fmt("%.2f", rep.volume_ml_at_bll59) + " ml at BLL 59 mm");
  info("quality: dihedral angle min " + fmt("%.2f", q.min_dihedral_deg) + ", median " +
       fmt("%.2f", q.median_dihedral_deg) + ", max " + fmt("%.2f", q.max_dihedral_deg) +
       " deg; radius-edge ratio median " + fmt("%.3f", q.median_radius_edge) + ", max " +
       fmt("%.3f", q.max_radius_edge) + "; " + std::to_string(q.tets_below_10deg) +
       " tets below 10 deg");
  info("hemispheres " + std::to_string(s.hemispheres) + "; wrote " + g_output + " in " +
       fmt("%.2f", seconds) + " s");

  if (!g_report.empty()) {
    nlohmann::ordered_json j;
    j["source"] = source;
    j["nodes"] = rep.nodes;
    j["tets"] = rep.tets;
    j["surface_triangles"] = rep.surface_triangles;
    j["surface_nodes"] = rep.surface_nodes;
    j["surface_euler_characteristic"] = rep.surface_euler;
    j["mesh_spacing_model"] = rep.mesh_spacing;
    j["mesh_spacing_mm"] = model_to_mm(rep.mesh_spacing);
    j["bll_model"] = rep.bll_model;
    j["zoom22_mm_per_model_unit"] = rep.zoom22_mm;
    j["bll_mm"] = rep.bll_model * rep.zoom22_mm;
    j["volume_model"] = rep.volume_model;
    j["volume_ml"] = rep.volume_ml_at_bll59;
    j["cog_input"] = {s.cog.x(), s.cog.y(), s.cog.z()};
    j["maxd_input"] = s.maxd;
    j["volume_input_units3"] = rep.volume_model * s.maxd * s.maxd * s.maxd;
    j["min_dihedral_deg"] = q.min_dihedral_deg;
    j["median_dihedral_deg"] = q.median_dihedral_deg;
    j["max_dihedral_deg"] = q.max_dihedral_deg;
    j["median_radius_edge"] = q.median_radius_edge;
    j["max_radius_edge"] = q.max_radius_edge;
    j["tets_below_10deg"] = q.tets_below_10deg;
    j["hemispheres"] = s.hemispheres;
    j["long_axis"] = {s.long_axis.x(), s.long_axis.y(), s.long_axis.z()};
    j["seconds"] = seconds;
    const std::string text = j.dump(2) + "\n";
    if (g_report == "-")
      std::cout << text;
    else
      write_file_atomic(g_report, text);
  }
}

}  // namespace foldkit::cli
