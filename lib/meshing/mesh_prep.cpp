#include "meshing/mesh_prep.hpp"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/format_number.hpp"
#include "io/mesh_io.hpp"
#include "mesh/boundary.hpp"
#include "mesh/check_closed_surface.hpp"
#include "meshing/default_brain.hpp"
#include "model/growth_schedule.hpp"

namespace foldkit {

namespace {
std::string fmt(const char* f, double v) {
  return format_number(v, f);
}

// Coordinates whose magnitude or extent squared over- or underflows a
// double (1e308, 1e-200) would send CGAL's mesher into an endless refinement
// on infinities, so they are refused up front, naming the file
// (docs/design.md section 6.3). Real inputs are in mm or m: far inside.
void check_input_extent(const Points& V, const std::string& path) {
  if (V.rows() == 0) return;
  double big = 0, lo[3], hi[3];
  for (int c = 0; c < 3; ++c) lo[c] = hi[c] = V(0, c);
  for (Eigen::Index i = 0; i < V.rows(); ++i)
    for (int c = 0; c < 3; ++c) {
      big = std::max(big, std::fabs(V(i, c)));
      lo[c] = std::min(lo[c], V(i, c));
      hi[c] = std::max(hi[c], V(i, c));
    }
  const double extent = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
  if (!(big < 1e30) || !(extent > 1e-30))
    throw Error(path + ": coordinates reach " + fmt("%.3g", big) + " with an extent of " +
                fmt("%.3g", extent) +
                " input units; mesh-prep needs magnitudes below 1e30 and an extent above 1e-30");
}
}  // namespace

int parse_midplane_axis(const std::string& a) {
  if (a == "x") return 0;
  if (a == "y") return 1;
  if (a == "z") return 2;
  throw UsageError("--midplane-axis must be x, y or z, not '" + a + "'");
}

MeshPrepPlan plan_mesh_prep(const MeshPrepArgs& a) {
  if (!a.input.empty() && a.half) throw UsageError("--half applies to the default brain only");
  const int axis = parse_midplane_axis(a.midplane_axis);
  MeshPrepPlan p;
  p.input = a.input;
  p.half = a.half;
  p.spacing_given = a.surface_spacing_given || a.surface_spacing_mm.has_value();
  p.remesh = a.remesh;
  TetrahedraliseOptions& t = p.tet;
  t.surface_spacing = a.surface_spacing_mm ? mm_to_model(*a.surface_spacing_mm) : a.surface_spacing;
  t.interior_spacing = std::max(a.interior_spacing, t.surface_spacing);
  t.fine_depth = a.fine_depth;
  t.grading = a.grading;
  t.optimise = a.optimise;
  t.sliver_bound_deg = a.sliver_bound_deg;
  PrepareOptions& o = p.prepare;
  o.distance = a.distance;
  o.growth_mask = a.growth_mask == "basal" ? GrowthMask::Basal : GrowthMask::Uniform;
  if (a.input.empty()) {
    p.source = a.half ? "default brain (half)" : "default brain";
    o.hemispheres = a.hemispheres ? *a.hemispheres : (a.half ? 1 : 2);
    if (o.hemispheres == 2 && a.half)
      throw UsageError("--half gives one hemisphere; --hemispheres 2 contradicts it");
    // The default brain's midplane is y = 0 in its own coordinates.
    o.midplane_axis = 1;
    o.midplane_offset = 0.0;
    o.midplane_in_input_units = true;
  } else {
    p.source = a.input;
    o.hemispheres = a.hemispheres ? *a.hemispheres : 1;
    o.midplane_axis = axis;
    o.midplane_offset = a.midplane_offset;
  }
  return p;
}

TetrahedraliseOptions scale_lengths(const TetrahedraliseOptions& o, double scale) {
  TetrahedraliseOptions s = o;
  for (double* l : {&s.surface_spacing, &s.interior_spacing, &s.fine_depth}) *l *= scale;
  return s;
}

double largest_half_extent(const Points& V) {
  const Eigen::RowVector3d c = V.colwise().mean();
  return (V.rowwise() - c).cwiseAbs().maxCoeff();
}

std::size_t compact_tet_mesh(const Points& P, const Cells& C, Points& V, Tets& T) {
  std::vector<int> id(static_cast<std::size_t>(P.rows()), -1);
  for (Eigen::Index i = 0; i < C.size(); ++i) id[C.data()[i]] = 0;
  int n = 0;
  for (int& k : id)
    if (k == 0) k = n++;
  V.resize(n, 3);
  for (Eigen::Index i = 0; i < P.rows(); ++i)
    if (id[i] >= 0) V.row(id[i]) = P.row(i);
  T.resize(C.rows(), 4);
  for (Eigen::Index t = 0; t < C.rows(); ++t)
    for (int k = 0; k < 4; ++k) T(t, k) = id[C(t, k)];
  return static_cast<std::size_t>(P.rows() - n);
}

TetMesh mesh_prep_input(const MeshPrepPlan& p, const std::function<void(const std::string&)>& info,
                        const std::function<void(const std::string&)>& warn) {
  TetMesh out;
  const TetrahedraliseOptions& topt = p.tet;
  if (p.input.empty()) {
    DefaultBrainShape shape;
    shape.half = p.half;
    Eigen::Vector3d c;
    double r;
    default_brain_bounding_ball(shape, c, r);
    info("meshing the " + p.source + ", surface spacing " + fmt("%.4g", topt.surface_spacing) +
         ", interior " + fmt("%.4g", topt.interior_spacing) + " model units");
    tetrahedralise_implicit(
        [&](const Eigen::Vector3d& x) { return default_brain_implicit(x, shape); }, c, r, topt,
        out.V, out.T);
    return out;
  }
  Mesh m = read_mesh(p.input);
  check_input_extent(m.points, p.input);
  if (m.is_surface()) {
    const Tris F = m.cells;
    with_context(p.input, [&] { check_closed_surface(m.points, F); });
    const TetrahedraliseOptions o = scale_lengths(topt, largest_half_extent(m.points));
    info("meshing the surface of " + p.input + " (" + std::to_string(m.num_cells()) +
         " triangles), surface spacing " + fmt("%.4g", o.surface_spacing) + " input units");
    with_context(p.input, [&] { tetrahedralise_surface(m.points, F, o, out.V, out.T); });
    return out;
  }
  if (p.remesh) {
    // Poor input meshes (tiny nodes, slivers, patches finer than the mean
    // spacing: the public fetal meshes) keep only their shape: the outward
    // boundary, compacted, meshed again by our graded mesher.
    const Tris B = boundary_faces(m.cells);
    std::vector<int> remap(static_cast<std::size_t>(m.points.rows()), -1);
    Points V(m.points.rows(), 3);
    int n = 0;
    Tris F(B.rows(), 3);
    for (Eigen::Index f = 0; f < B.rows(); ++f)
      for (int k = 0; k < 3; ++k) {
        int& r = remap[static_cast<std::size_t>(B(f, k))];
        if (r < 0) {
          r = n++;
          V.row(r) = m.points.row(B(f, k));
        }
        F(f, k) = r;
      }
    V.conservativeResize(n, 3);
    with_context(p.input + ": --remesh: its boundary surface", [&] { check_closed_surface(V, F); });
    const TetrahedraliseOptions o = scale_lengths(topt, largest_half_extent(V));
    info("remeshing " + p.input + " from its boundary (" + std::to_string(F.rows()) +
         " triangles of " + std::to_string(m.num_cells()) + " tets), surface spacing " +
         fmt("%.4g", o.surface_spacing) + " input units");
    with_context(p.input, [&] { tetrahedralise_surface(V, F, o, out.V, out.T); });
    return out;
  }
  if (p.spacing_given)
    warn(
        "INPUT is a tet mesh, used as is: spacing options are ignored (--remesh meshes its "
        "boundary afresh at them)");
  // Nodes no tet uses (some exported meshes keep them) would float free
  // in the simulation: drop them, keeping the others' order.
  const std::size_t dropped = compact_tet_mesh(m.points, m.cells, out.V, out.T);
  if (dropped)
    warn(p.input + ": dropping " + std::to_string(dropped) + " nodes used by no tetrahedron");
  return out;
}

std::vector<std::string> mesh_prep_summary(const PrepareReport& rep, const MeshQuality& q,
                                           const State& s, const std::string& output,
                                           double seconds) {
  return {std::to_string(rep.nodes) + " nodes, " + std::to_string(rep.tets) + " tets, " +
              std::to_string(rep.surface_triangles) + " surface triangles (" +
              std::to_string(rep.surface_nodes) + " surface nodes, Euler characteristic " +
              std::to_string(rep.surface_euler) + ")",
          "a = " + fmt("%.5f", rep.mesh_spacing) + " model units (" +
              fmt("%.3f", model_to_mm(rep.mesh_spacing)) + " mm at 59 mm per unit); BLL " +
              fmt("%.4f", rep.bll_model) + " model units = 59.0 mm at zoom " +
              fmt("%.3f", rep.zoom22_mm) + " mm per unit; volume " +
              fmt("%.2f", rep.volume_ml_at_bll59) + " ml at BLL 59 mm",
          "quality: dihedral angle min " + fmt("%.2f", q.min_dihedral_deg) + ", median " +
              fmt("%.2f", q.median_dihedral_deg) + ", max " + fmt("%.2f", q.max_dihedral_deg) +
              " deg; radius-edge ratio median " + fmt("%.3f", q.median_radius_edge) + ", max " +
              fmt("%.3f", q.max_radius_edge) + "; " + std::to_string(q.tets_below_10deg) +
              " tets below 10 deg",
          "hemispheres " + std::to_string(s.hemispheres) + "; wrote " + output + " in " +
              fmt("%.2f", seconds) + " s"};
}

std::string mesh_prep_report_json(const std::string& source, const PrepareReport& rep,
                                  const MeshQuality& q, const State& s, double seconds) {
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
  return j.dump(2) + "\n";
}

}  // namespace foldkit
