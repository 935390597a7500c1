// gi: 3D gyrification index of a surface = area / convex-hull area (docs/design.md
// section 5). Thin adapter over lib/surface_measures and lib/convex_hull_area.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/atomic_file.hpp"
#include "core/cli.hpp"
#include "core/error.hpp"
#include "io/read_surface.hpp"
#include "measure/convex_hull_area.hpp"
#include "mesh/surface_measures.hpp"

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

// Extents gi accepts, in the surface's length unit. Triangle areas come from
// cross products whose squared norms scale as extent^4: below about 1e-77
// they fall into subnormal numbers (a tetrahedron of size 1e-80 already
// loses 6 digits of its area), above about 1e77 they overflow. The bounds
// keep 27 orders of magnitude away from both; a brain in mm or m is
// nowhere near them.
constexpr double kMinExtent = 1e-50, kMaxExtent = 1e50;  // as in the message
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

void usage(CLI::App& app) {
  app.add_option("SURFACE", opt.input, "triangle surface; - = stdin")->required();
  add_output(app, "-o,--output", opt.output, "result file; - = stdout")->capture_default_str();
  app.add_option("--format", opt.format, "json | line")
      ->check(CLI::IsMember({"json", "line"}))
      ->capture_default_str();
}

void run() {
  std::string src;
  const Mesh m = read_surface(opt.input, &src);
  if (m.num_cells() == 0) throw Error(src + ": has no triangles");
  const Tris t = m.cells;
  // The hull of the vertices the triangles use: stray points would change it.
  std::vector<char> used(static_cast<std::size_t>(m.num_points()), 0);
  for (Eigen::Index i = 0; i < t.size(); ++i) used[static_cast<std::size_t>(t.data()[i])] = 1;
  Points p(std::count(used.begin(), used.end(), 1), 3);
  Eigen::Index k = 0;
  for (Eigen::Index i = 0; i < m.num_points(); ++i)
    if (used[static_cast<std::size_t>(i)]) p.row(k++) = m.points.row(i);
  if (!p.allFinite()) throw Error(src + ": some vertex coordinates are not finite");
  const double extent = p.rows() ? (p.colwise().maxCoeff() - p.colwise().minCoeff()).norm() : 0;
  if (extent > 0 && (extent < kMinExtent || extent > kMaxExtent))
    throw Error(src + ": surface extent (bounding-box diagonal) " + g17(extent) +
                " is outside the range gi computes areas in, 1e-50 to 1e50 length units (squared "
                "lengths would underflow or overflow); rescale the "
                "surface (e.g. to mm)");
  const double area = total_area(m.points, t);
  const ConvexHullArea hull = with_context(src, [&] { return convex_hull_area(p); });
  if (!(area > 0))
    throw Error(src + ": surface area is " + g17(area) + " (every triangle is degenerate) while " +
                "its vertices' hull has area " + g17(hull.area) + ": no GI");
  const double gi = area / hull.area;
  if (!std::isfinite(gi) || !std::isfinite(area))
    throw Error(src + ": GI is not finite (area " + g17(area) + ", hull " + g17(hull.area) + ")");
  const EdgeCounts e = boundary_edge_count(t);
  if (e.boundary > 0) {
    // Triangle soups (each triangle with its own copies of its corners) look
    // open, but their area and hull, so their GI, are those of the merged
    // surface: say which case it is.
    std::vector<std::array<double, 3>> xyz(static_cast<std::size_t>(p.rows()));
    for (Eigen::Index i = 0; i < p.rows(); ++i) xyz[i] = {p(i, 0), p(i, 1), p(i, 2)};
    std::sort(xyz.begin(), xyz.end());
    const auto copies =
        xyz.size() - static_cast<std::size_t>(std::unique(xyz.begin(), xyz.end()) - xyz.begin());
    warn(src + ": the surface is open (" + std::to_string(e.boundary) + " boundary edges" +
         (copies ? "; " + std::to_string(copies) +
                       " vertices coincide with others, so some triangles use separate copies "
                       "of one point, which leaves area and hull as for the merged surface"
                 : std::string()) +
         "); GI compares it with the hull of its vertices all the same");
  }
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
