// surface-check's result: the surface statistics, manifoldness and the
// self-intersecting triangle pairs, and its JSON.
#pragma once
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "measure/surface_stats.hpp"
#include "mesh/mesh.hpp"

namespace foldkit {

struct SurfaceCheckReport {
  SurfaceStats stats;
  bool manifold = false;  // no non-manifold and no misoriented edge
  // Number of intersecting triangle pairs; none when not counted (not an
  // oriented edge-manifold surface, or self_intersections refused it).
  std::optional<std::size_t> self_intersecting_pairs;
  std::vector<std::array<int, 2>> pairs;  // the first `list` of them
  std::vector<std::string> warnings;      // why the pairs were not counted
};

// V #V by 3, F #F by 3. Errors of surface_stats name `source`; a failure of
// the self-intersection count (a non-manifold vertex) is a warning, not an
// error.
SurfaceCheckReport surface_check_report(const Points& V, const Tris& F, const std::string& source,
                                        int list);

// {input, vertices, triangles, edges, boundary_edges, nonmanifold_edges,
// misoriented_edges, closed, manifold, components, euler_characteristic
// (V - E + F), min_triangle_area, min_area_triangle, total_area,
// self_intersecting_pairs (null when not counted), pairs}, 2-space indent,
// trailing newline.
std::string surface_check_json(const std::string& source, const SurfaceCheckReport& r);

}  // namespace foldkit
