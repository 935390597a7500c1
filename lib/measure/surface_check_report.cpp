#include "measure/surface_check_report.hpp"

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "measure/self_intersections.hpp"

namespace foldkit {

SurfaceCheckReport surface_check_report(const Points& V, const Tris& F, const std::string& src,
                                        int list) {
  SurfaceCheckReport r;
  r.stats = with_context(src, [&] { return surface_stats(V, F); });
  r.manifold = r.stats.nonmanifold_edges == 0 && r.stats.misoriented_edges == 0;
  if (!r.manifold) {
    r.warnings.push_back(src +
                         ": not an oriented edge-manifold surface; self-intersections not counted");
    return r;
  }
  try {
    const auto p = self_intersections(V, F);
    r.self_intersecting_pairs = p.size();
    for (std::size_t i = 0; i < p.size() && i < static_cast<std::size_t>(list); ++i)
      r.pairs.push_back(p[i]);
  } catch (const Error& e) {  // a non-manifold vertex: reported, not fatal
    r.warnings.push_back(src + ": self-intersections not counted: " + e.what());
  }
  return r;
}

std::string surface_check_json(const std::string& src, const SurfaceCheckReport& r) {
  const SurfaceStats& s = r.stats;
  nlohmann::ordered_json j;
  j["input"] = src;
  j["vertices"] = s.vertices;
  j["triangles"] = s.triangles;
  j["edges"] = s.edges;
  j["boundary_edges"] = s.boundary_edges;
  j["nonmanifold_edges"] = s.nonmanifold_edges;
  j["misoriented_edges"] = s.misoriented_edges;
  j["closed"] = s.boundary_edges == 0;
  j["manifold"] = r.manifold;
  j["components"] = s.components;
  j["euler_characteristic"] = static_cast<long long>(s.vertices) - s.edges + s.triangles;
  j["min_triangle_area"] = s.min_area;
  j["min_area_triangle"] = s.min_area_triangle;
  j["total_area"] = s.total_area;
  j["self_intersecting_pairs"] = nullptr;
  if (r.self_intersecting_pairs) j["self_intersecting_pairs"] = *r.self_intersecting_pairs;
  nlohmann::ordered_json pairs = nlohmann::ordered_json::array();
  for (const auto& p : r.pairs) pairs.push_back({p[0], p[1]});
  j["pairs"] = pairs;
  return j.dump(2) + "\n";
}

}  // namespace foldkit
