// surface-check: is a triangle surface closed, manifold, in one piece, and
// how many of its triangle pairs intersect (interpenetration of a grown
// brain). Thin adapter over lib/surface_stats and lib/self_intersections.
#include <iostream>
#include <nlohmann/json.hpp>

#include "core/atomic_file.hpp"
#include "core/cli.hpp"
#include "core/error.hpp"
#include "io/read_surface.hpp"
#include "measure/self_intersections.hpp"
#include "measure/surface_stats.hpp"

namespace foldkit::cli {

namespace {
struct Options {
  std::string input, output = "-";
  int list = 10;
} opt;
}  // namespace

ToolSpec spec() {
  return {"surface-check",
          "closedness, manifoldness, components and self-intersections of a surface, as JSON",
          "Reads a triangle surface (.vtu .vtk .gii .stl .off, or - for stdin) and writes JSON: "
          "vertices (used by a triangle), triangles, edges, boundary_edges, nonmanifold_edges, "
          "misoriented_edges, closed, manifold, components, euler_characteristic, "
          "min_triangle_area (with its triangle), total_area (input units^2), "
          "self_intersecting_pairs (triangle pairs that intersect other than along a shared "
          "edge or vertex; CGAL Polygon_mesh_processing::self_intersections, exact predicates) "
          "and the first --list pairs. Self-intersections need an oriented 2-manifold: on other "
          "surfaces the count is null (with a warning). The exit status is 0 whatever the "
          "surface is like; only unreadable input fails."};
}

void usage(CLI::App& app) {
  app.add_option("SURFACE", opt.input, "triangle surface; - = stdin")->required();
  add_output(app, "-o,--output", opt.output, "JSON result file; - = stdout")->capture_default_str();
  app.add_option("--list", opt.list,
                 "intersecting pairs listed in the JSON (the count is complete)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
}

void run() {
  std::string src;
  const Mesh m = read_surface(opt.input, &src);
  const Tris F = m.cells;
  const SurfaceStats s = with_context(src, [&] { return surface_stats(m.points, F); });
  const bool manifold = s.nonmanifold_edges == 0 && s.misoriented_edges == 0;
  nlohmann::ordered_json j;
  j["input"] = src;
  j["vertices"] = s.vertices;
  j["triangles"] = s.triangles;
  j["edges"] = s.edges;
  j["boundary_edges"] = s.boundary_edges;
  j["nonmanifold_edges"] = s.nonmanifold_edges;
  j["misoriented_edges"] = s.misoriented_edges;
  j["closed"] = s.boundary_edges == 0;
  j["manifold"] = manifold;
  j["components"] = s.components;
  j["euler_characteristic"] = static_cast<long long>(s.vertices) - s.edges + s.triangles;
  j["min_triangle_area"] = s.min_area;
  j["min_area_triangle"] = s.min_area_triangle;
  j["total_area"] = s.total_area;
  nlohmann::ordered_json pairs = nlohmann::ordered_json::array();
  j["self_intersecting_pairs"] = nullptr;
  if (!manifold) {
    warn(src + ": not an oriented edge-manifold surface; self-intersections not counted");
  } else {
    try {
      const auto p = self_intersections(m.points, F);
      j["self_intersecting_pairs"] = p.size();
      for (std::size_t i = 0; i < p.size() && i < static_cast<std::size_t>(opt.list); ++i)
        pairs.push_back({p[i][0], p[i][1]});
    } catch (const Error& e) {  // a non-manifold vertex: reported, not fatal
      warn(src + ": self-intersections not counted: " + e.what());
    }
  }
  j["pairs"] = pairs;
  const std::string out = j.dump(2) + "\n";
  if (opt.output == "-")
    std::cout << out << std::flush;
  else
    write_file_atomic(opt.output, out);
}

}  // namespace foldkit::cli
