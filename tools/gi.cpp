// gi: 3D gyrification index of a surface = area / convex-hull area (DESIGN
// section 5). Thin adapter over lib/surface_measures and lib/convex_hull_area.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "atomic_file.hpp"
#include "cli.hpp"
#include "convex_hull_area.hpp"
#include "error.hpp"
#include "mesh_io.hpp"
#include "surface_measures.hpp"

namespace foldkit::cli {

namespace {
struct Options {
  std::string input, output = "-", format = "json";
} opt;

std::string g17(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}
}  // namespace

ToolSpec spec() {
  return {"gi", "3D gyrification index: surface area / convex hull area",
          "Reads a triangle surface (.vtu .vtk .gii .stl .off, or - for stdin, format sniffed), "
          "computes its area and the area of the convex hull of its vertices (CGAL "
          "convex_hull_3), and prints GI = area / hull area. Never clamped: smooth shapes give "
          "values slightly below 1. Areas are in the surface's units squared (mm^2 for "
          "surface-extract and cortical GIFTI surfaces). GA is taken from field data when "
          "present (null otherwise).\n\n"
          "--format line prints one line: gi=... area_mm2=... hull_area_mm2=... vertices=... "
          "GA=..."};
}

void usage(CLI::App& app) {
  app.add_option("SURFACE", opt.input, "triangle surface; - = stdin")->required();
  app.add_option("-o,--output", opt.output, "result file; - = stdout")->capture_default_str();
  app.add_option("--format", opt.format, "json | line")
      ->check(CLI::IsMember({"json", "line"}))
      ->capture_default_str();
}

void run() {
  check_output(opt.output);
  const Mesh m = read_mesh(opt.input);
  const std::string src = opt.input == "-" ? "stdin" : opt.input;
  if (m.is_tet())
    throw Error(src + ": is a tetrahedral mesh; run surface-extract to get its surface");
  if (m.num_cells() == 0) throw Error(src + ": has no triangles");
  const Tris t = m.cells;
  // The hull of the vertices the triangles use: stray points would change it.
  std::vector<char> used(static_cast<std::size_t>(m.num_points()), 0);
  for (Eigen::Index i = 0; i < t.size(); ++i) used[static_cast<std::size_t>(t.data()[i])] = 1;
  Points p(std::count(used.begin(), used.end(), 1), 3);
  Eigen::Index k = 0;
  for (Eigen::Index i = 0; i < m.num_points(); ++i)
    if (used[static_cast<std::size_t>(i)]) p.row(k++) = m.points.row(i);
  const double area = total_area(m.points, t);
  const ConvexHullArea hull = with_context(src, [&] { return convex_hull_area(p); });
  const double gi = area / hull.area;
  if (!std::isfinite(gi) || !(area > 0))
    throw Error(src + ": GI is not finite (area " + g17(area) + ", hull " + g17(hull.area) + ")");
  const EdgeCounts e = boundary_edge_count(t);
  if (e.boundary > 0)
    warn(src + ": the surface is open (" + std::to_string(e.boundary) +
         " boundary edges); GI compares it with the hull of its vertices all the same");
  const bool has_ga = m.field_data.count("GA") > 0;
  std::string out;
  if (opt.format == "json") {
    nlohmann::ordered_json j;
    j["gi"] = gi;
    j["area_mm2"] = area;
    j["hull_area_mm2"] = hull.area;
    j["vertices"] = p.rows();
    j["GA"] = has_ga ? nlohmann::ordered_json(m.field("GA")) : nlohmann::ordered_json(nullptr);
    out = j.dump(2) + "\n";
  } else {
    out = "gi=" + g17(gi) + " area_mm2=" + g17(area) + " hull_area_mm2=" + g17(hull.area) +
          " vertices=" + std::to_string(p.rows()) + " GA=" + (has_ga ? g17(m.field("GA")) : "NA") +
          "\n";
  }
  if (opt.output == "-")
    std::cout << out << std::flush;
  else
    write_file_atomic(opt.output, out);
}

}  // namespace foldkit::cli
