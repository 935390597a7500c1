// surface-check: is a triangle surface closed, manifold, in one piece, and
// how many of its triangle pairs intersect (interpenetration of a grown
// brain). Thin adapter over lib/measure/surface_check_report.
#include <iostream>

#include "core/atomic_file.hpp"
#include "core/cli.hpp"
#include "core/error.hpp"
#include "core/provenance.hpp"
#include "io/read_surface.hpp"
#include "measure/surface_check_report.hpp"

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

void usage(App& app) {
  app.add_option("SURFACE", opt.input, "triangle surface; - = stdin")->required();
  add_output(app, "-o,--output", opt.output, "JSON result file; - = stdout")->capture_default_str();
  app.add_option("--list", opt.list,
                 "intersecting pairs listed in the JSON (the count is complete)")
      ->check(NonNegativeNumber)
      ->capture_default_str();
}

void run() {
  std::string src;
  const Mesh m = read_surface(opt.input, &src);
  const SurfaceCheckReport r = surface_check_report(m.points, Tris(m.cells), src, opt.list);
  for (const std::string& w : r.warnings) warn(w);
  const std::string out = json_with_provenance(surface_check_json(src, r));
  if (opt.output == "-")
    std::cout << out << std::flush;
  else
    write_file_atomic(opt.output, out);
}

}  // namespace foldkit::cli
