// mesh-convert: converts a mesh between the formats foldkit reads and writes.
#include <iostream>

#include "core/cli.hpp"
#include "core/error.hpp"
#include "io/mesh_io.hpp"

namespace foldkit::cli {
namespace {
std::string g_input, g_output, g_format;
bool g_summary = false;
}  // namespace

ToolSpec spec() {
  return {"mesh-convert", "convert a mesh between file formats",
          "Reads INPUT (format by extension; '-' = stdin, format sniffed), repairs "
          "orientation (positive tets; surfaces consistent and outward) and writes OUTPUT "
          "(format by extension, or --format; '-' = stdout, vtu by default).\n"
          "Formats: vtu (VTK XML, zlib-compressed base64), vtk (legacy, written BINARY), "
          "gii (GIFTI surfaces), mesh (Netgen/Tallinen tets), stl (written binary), off."};
}

void usage(CLI::App& app) {
  app.add_option("INPUT", g_input, "input mesh file ('-' = stdin)")->required();
  add_output(app, "-o,--output", g_output, "output mesh file ('-' = stdout)")->required();
  app.add_option("--format", g_format,
                 "output format (vtu, vtk, gii, mesh, stl, off); default: by extension")
      ->capture_default_str();
  app.add_flag("--summary", g_summary, "print '#points #cells kind' of the mesh read on stderr");
}

void run() {
  Mesh m = read_mesh(g_input);
  if (g_summary)
    std::cerr << m.num_points() << " points " << m.num_cells() << " cells "
              << (m.is_tet() ? "tetrahedra" : "triangles") << "\n";
  write_mesh(m, g_output, g_format);
  info("wrote " + g_output + " (" + std::to_string(m.num_points()) + " points, " +
       std::to_string(m.num_cells()) + (m.is_tet() ? " tetrahedra)" : " triangles)"));
}

}  // namespace foldkit::cli
