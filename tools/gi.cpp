// gi: 3D gyrification index of a surface = area / convex-hull area (docs/design.md
// section 5). Thin adapter over lib/measure/gyrification_index.
#include <iostream>
#include <optional>

#include "core/atomic_file.hpp"
#include "core/cli.hpp"
#include "core/error.hpp"
#include "core/provenance.hpp"
#include "io/read_surface.hpp"
#include "measure/gyrification_index.hpp"

namespace foldkit::cli {

namespace {
struct Options {
  std::string input, output = "-", format = "json";
} opt;
}  // namespace

ToolSpec spec() {
  return {"gi",
          "3D gyrification index: surface area / convex hull area",
          "Reads a triangle surface (.vtu .vtk .gii .stl .off, or - for stdin, format sniffed), "
          "computes its area and the area of the convex hull of its vertices (CGAL "
          "convex_hull_3), and prints GI = area / hull area. Never clamped: smooth shapes give "
          "values slightly below 1. Areas are in the surface's units squared (mm^2 for "
          "surface-extract and cortical GIFTI surfaces). GA is taken from field data when "
          "present (null otherwise).\n\n"
          "--format line prints one line: gi=... area_mm2=... hull_area_mm2=... vertices=... "
          "GA=...",
          {kStudy}};
}

void usage(App& app) {
  app.add_option("SURFACE", opt.input, "triangle surface; - = stdin")->required();
  add_output(app, "-o,--output", opt.output, "result file; - = stdout")->capture_default_str();
  app.add_option("--format", opt.format, "json | line")
      ->check(IsMember({"json", "line"}))
      ->capture_default_str();
}

void run() {
  std::string src;
  const Mesh m = read_surface(opt.input, &src);
  const GyrificationIndex g = gyrification_index(m.points, Tris(m.cells), src);
  const std::string warning = gi_open_surface_warning(g, src);
  if (!warning.empty()) warn(warning);
  std::optional<double> ga;
  if (m.field_data.count("GA")) ga = m.field("GA");
  std::string out = gi_text(g, ga, opt.format);
  if (opt.format == "json") out = json_with_provenance(out);
  if (opt.output == "-")
    std::cout << out << std::flush;
  else
    write_file_atomic(opt.output, out);
}

}  // namespace foldkit::cli
