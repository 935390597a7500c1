// 3D gyrification index of a triangle surface: area / area of the convex
// hull of its vertices (docs/design.md section 5), with the checks and the
// output text of the gi tool.
#pragma once
#include <cstddef>
#include <optional>
#include <string>

#include "mesh/mesh.hpp"

namespace foldkit {

// Extents the index is computed for, in the surface's length unit. Triangle
// areas come from cross products whose squared norms scale as extent^4:
// below about 1e-77 they fall into subnormal numbers (a tetrahedron of size
// 1e-80 already loses 6 digits of its area), above about 1e77 they
// overflow. The bounds keep 27 orders of magnitude away from both; a brain
// in mm or m is nowhere near them.
constexpr double kGiMinExtent = 1e-50, kGiMaxExtent = 1e50;

struct GyrificationIndex {
  double gi = 0;                        // area / hull_area, never clamped
  double area = 0;                      // surface area, units^2
  double hull_area = 0;                 // hull of the vertices the triangles use, units^2
  Eigen::Index vertices = 0;            // vertices the triangles use
  long long boundary_edges = 0;         // 0 for a closed surface
  std::size_t coincident_vertices = 0;  // used vertices repeating another's position
                                        // (counted only for open surfaces)
};

// The rows of V that F uses, in order (stray points would change the hull).
Points used_vertices(const Points& V, const Tris& F);

// GI of the surface (V #V by 3, F #F by 3). Errors name `source`: no
// triangles, non-finite coordinates, a bounding-box diagonal outside
// [kGiMinExtent, kGiMaxExtent], degenerate hulls (from convex_hull_area),
// zero area, non-finite GI.
GyrificationIndex gyrification_index(const Points& V, const Tris& F, const std::string& source);

// The warning gi prints for an open surface (empty when closed): boundary
// edge count and, for triangle soups, the coincident vertices.
std::string gi_open_surface_warning(const GyrificationIndex& g, const std::string& source);

// Output text, with a trailing newline. "json": {gi, area_mm2,
// hull_area_mm2, vertices, GA (null when absent)}, 2-space indent. "line":
// "gi=... area_mm2=... hull_area_mm2=... vertices=... GA=..." with %.17g
// numbers and GA=NA when absent.
std::string gi_text(const GyrificationIndex& g, std::optional<double> ga,
                    const std::string& format);

}  // namespace foldkit
