#include "measure/gyrification_index.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/error.hpp"
#include "core/format_number.hpp"
#include "measure/convex_hull_area.hpp"
#include "mesh/surface_measures.hpp"

namespace foldkit {

namespace {
std::string g17(double v) {
  return format_number(v, "%.17g");
}
}  // namespace

Points used_vertices(const Points& V, const Tris& F) {
  std::vector<char> used(static_cast<std::size_t>(V.rows()), 0);
  for (Eigen::Index i = 0; i < F.size(); ++i) used[static_cast<std::size_t>(F.data()[i])] = 1;
  Points p(std::count(used.begin(), used.end(), 1), 3);
  Eigen::Index k = 0;
  for (Eigen::Index i = 0; i < V.rows(); ++i)
    if (used[static_cast<std::size_t>(i)]) p.row(k++) = V.row(i);
  return p;
}

GyrificationIndex gyrification_index(const Points& V, const Tris& t, const std::string& src) {
  if (t.rows() == 0) throw Error(src + ": has no triangles");
  const Points p = used_vertices(V, t);
  if (!p.allFinite()) throw Error(src + ": some vertex coordinates are not finite");
  const double extent = p.rows() ? (p.colwise().maxCoeff() - p.colwise().minCoeff()).norm() : 0;
  if (extent > 0 && (extent < kGiMinExtent || extent > kGiMaxExtent))
    throw Error(src + ": surface extent (bounding-box diagonal) " + g17(extent) +
                " is outside the range gi computes areas in, 1e-50 to 1e50 length units (squared "
                "lengths would underflow or overflow); rescale the "
                "surface (e.g. to mm)");
  GyrificationIndex g;
  g.vertices = p.rows();
  g.area = total_area(V, t);
  g.hull_area = with_context(src, [&] { return convex_hull_area(p); }).area;
  if (!(g.area > 0))
    throw Error(src + ": surface area is " + g17(g.area) +
                " (every triangle is degenerate) while " + "its vertices' hull has area " +
                g17(g.hull_area) + ": no GI");
  g.gi = g.area / g.hull_area;
  if (!std::isfinite(g.gi) || !std::isfinite(g.area))
    throw Error(src + ": GI is not finite (area " + g17(g.area) + ", hull " + g17(g.hull_area) +
                ")");
  g.boundary_edges = boundary_edge_count(t).boundary;
  if (g.boundary_edges > 0) {
    // Triangle soups (each triangle with its own copies of its corners) look
    // open, but their area and hull, so their GI, are those of the merged
    // surface: count the copies so the warning can say which case it is.
    std::vector<std::array<double, 3>> xyz(static_cast<std::size_t>(p.rows()));
    for (Eigen::Index i = 0; i < p.rows(); ++i) xyz[i] = {p(i, 0), p(i, 1), p(i, 2)};
    std::sort(xyz.begin(), xyz.end());
    g.coincident_vertices =
        xyz.size() - static_cast<std::size_t>(std::unique(xyz.begin(), xyz.end()) - xyz.begin());
  }
  return g;
}

std::string gi_open_surface_warning(const GyrificationIndex& g, const std::string& src) {
  if (g.boundary_edges == 0) return {};
  const auto copies = g.coincident_vertices;
  return src + ": the surface is open (" + std::to_string(g.boundary_edges) + " boundary edges" +
         (copies ? "; " + std::to_string(copies) +
                       " vertices coincide with others, so some triangles use separate copies "
                       "of one point, which leaves area and hull as for the merged surface"
                 : std::string()) +
         "); GI compares it with the hull of its vertices all the same";
}

std::string gi_text(const GyrificationIndex& g, std::optional<double> ga,
                    const std::string& format) {
  if (format == "json") {
    nlohmann::ordered_json j;
    j["gi"] = g.gi;
    j["area_mm2"] = g.area;
    j["hull_area_mm2"] = g.hull_area;
    j["vertices"] = g.vertices;
    j["GA"] = ga ? nlohmann::ordered_json(*ga) : nlohmann::ordered_json(nullptr);
    return j.dump(2) + "\n";
  }
  return "gi=" + g17(g.gi) + " area_mm2=" + g17(g.area) + " hull_area_mm2=" + g17(g.hull_area) +
         " vertices=" + std::to_string(g.vertices) + " GA=" + (ga ? g17(*ga) : "NA") + "\n";
}

}  // namespace foldkit
