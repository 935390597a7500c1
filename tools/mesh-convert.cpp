// mesh-convert: converts a mesh between the formats foldkit reads and writes.
#include <algorithm>
#include <iostream>

#include "core/cli.hpp"
#include "core/error.hpp"
#include "io/curvature_file.hpp"
#include "io/mesh_io.hpp"

namespace foldkit::cli {
namespace {
std::string g_input, g_output, g_format;
std::vector<std::string> g_curv, g_labels;
bool g_summary = false, g_split = false;

// OUTPUT without its GIFTI extension(s): "out/lh.gii" -> "out/lh".
std::string split_base(const std::string& out) {
  for (const char* e : {".surf.gii", ".shape.gii", ".label.gii", ".gii"}) {
    const std::string ext = e;
    if (out.size() > ext.size() && out.compare(out.size() - ext.size(), ext.size(), ext) == 0)
      return out.substr(0, out.size() - ext.size());
  }
  throw UsageError("--split: output '" + out + "' should end in .gii");
}
}  // namespace

ToolSpec spec() {
  return {"mesh-convert", "convert a mesh between file formats",
          "Reads INPUT (format by extension; '-' = stdin, format sniffed), repairs "
          "orientation (positive tets; surfaces consistent and outward) and writes OUTPUT "
          "(format by extension, or --mesh-format; '-' = stdout, vtu by default).\n"
          "Formats: vtu (VTK XML, zlib-compressed base64), vtk (legacy, written BINARY), "
          "gii (GIFTI surfaces), mesh (Netgen/Tallinen tets), stl (written binary), off, "
          "freesurfer (binary surfaces such as lh.white or lh.pial: read by their magic bytes "
          "whatever the name, written with --mesh-format freesurfer).\n"
          "GIFTI as Connectome Workbench wants it: x.surf.gii holds the geometry only, "
          "x.shape.gii the scalar point arrays (NIFTI_INTENT_SHAPE), x.label.gii the Int32 "
          "point arrays as labels (NIFTI_INTENT_LABEL with a label table); a plain x.gii holds "
          "everything, which nibabel reads but Workbench refuses. --split writes the parts of "
          "OUTPUT (x.gii): x.surf.gii, x.shape.gii when there are point arrays, and "
          "x.label.gii for the arrays named by --labels. The structure (CortexLeft, "
          "CortexRight, Cortex) comes from the mesh's GIFTI metadata or its hemisphere field.\n"
          "--curv FILE adds a FreeSurfer curv file (lh.curv, lh.sulc, lh.thickness: one "
          "value per vertex) as a point array named after the file (sulc for lh.sulc)."};
}

void usage(App& app) {
  app.add_option("INPUT", g_input, "input mesh file ('-' = stdin)")->required();
  add_output(app, "-o,--output", g_output, "output mesh file ('-' = stdout)")->required();
  app.add_option("--mesh-format", g_format,
                 "output format (vtu, vtk, gii, surf.gii, shape.gii, label.gii, mesh, stl, off, "
                 "freesurfer); default: by extension")
      ->capture_default_str();
  // --format is the syntax of a result (json, csv, line) in every tool
  // (docs/design.md section 2.1); here it once named the mesh format.
  deprecate(app.add_option("--format", g_format), "--mesh-format");
  app.add_flag("--summary", g_summary, "print '#points #cells kind' of the mesh read on stderr");
  app.add_option("--curv", g_curv, "FreeSurfer curv file to add as point data (repeatable)");
  app.add_flag("--split", g_split,
               "GIFTI output x.gii written as x.surf.gii + x.shape.gii (+ x.label.gii)");
  app.add_option("--labels", g_labels,
                 "with --split: Int32 point arrays written to x.label.gii, not x.shape.gii")
      ->delimiter(',');
}

void run() {
  if (!g_labels.empty() && !g_split) throw UsageError("--labels needs --split");
  if (g_split && !g_format.empty())
    throw UsageError("--split and --mesh-format exclude each other");
  const std::string base = g_split ? split_base(g_output) : std::string();
  if (g_split)  // the paths actually written, checked before any work
    for (const char* e : {".surf.gii", ".shape.gii", ".label.gii"}) check_output(base + e);
  Mesh m = read_mesh(g_input);
  for (const auto& f : g_curv) {
    std::vector<double> v = read_curvature(f);
    if (static_cast<Eigen::Index>(v.size()) != m.num_points())
      throw Error("'" + f + "' has " + std::to_string(v.size()) + " values, the mesh " +
                  std::to_string(m.num_points()) + " vertices");
    m.point_data[curvature_name(f)] = DataArray{1, std::move(v), ScalarType::Float64};
  }
  if (g_summary)
    std::cerr << m.num_points() << " points " << m.num_cells() << " cells "
              << (m.is_tet() ? "tetrahedra" : "triangles") << "\n";
  if (!g_split) {
    write_mesh(m, g_output, g_format);
    info("wrote " + g_output + " (" + std::to_string(m.num_points()) + " points, " +
         std::to_string(m.num_cells()) + (m.is_tet() ? " tetrahedra)" : " triangles)"));
    return;
  }
  Mesh shape = m, labels = m;
  shape.point_data.clear();
  labels.point_data.clear();
  for (const auto& [name, a] : m.point_data) {
    const bool is_label = std::find(g_labels.begin(), g_labels.end(), name) != g_labels.end();
    if (is_label && (a.type != ScalarType::Int32 || a.components != 1))
      throw Error("--labels: point array '" + name + "' is not one Int32 value per vertex");
    if (a.components != 1) {
      warn("point array '" + name + "' has " + std::to_string(a.components) +
           " components: not written (GIFTI shape files hold one value per vertex)");
      continue;
    }
    (is_label ? labels : shape).point_data[name] = a;
  }
  for (const auto& l : g_labels)
    if (!m.point_data.count(l)) throw Error("--labels: no point array '" + l + "'");
  write_mesh(m, base + ".surf.gii");
  std::string wrote = base + ".surf.gii";
  if (!shape.point_data.empty()) {
    write_mesh(shape, base + ".shape.gii");
    wrote += ", " + base + ".shape.gii";
  }
  if (!labels.point_data.empty()) {
    write_mesh(labels, base + ".label.gii");
    wrote += ", " + base + ".label.gii";
  }
  info("wrote " + wrote + " (" + std::to_string(m.num_points()) + " points, " +
       std::to_string(m.num_cells()) + " triangles)");
}

}  // namespace foldkit::cli
