// Comparison of two meshes for golden tests: points, cells and every point,
// cell and field array, numbers within a tolerance, integers (cells) exact.
#pragma once
#include <string>
#include <vector>

#include "core/tolerance.hpp"
#include "mesh/mesh.hpp"

namespace foldkit {

struct MeshComparison {
  // Human-readable differences in a fixed order (structure first, then
  // points, cells, point/cell/field arrays by name), at most max_reports.
  std::vector<std::string> reports;
  std::size_t differences = 0;  // all differing values / structural mismatches
  bool same() const { return differences == 0; }
};

// Compares b against a. Arrays named in `ignore` (any kind) are skipped.
// Per array with differences, one summary line gives the count and the
// largest absolute difference; the first differing tuples are reported as
// "point array 'velocity' [12][1]: 0.5 vs 0.51 (diff 0.01)".
MeshComparison mesh_compare(const Mesh& a, const Mesh& b, const Tolerance& tol,
                            std::size_t max_reports = 10,
                            const std::vector<std::string>& ignore = {});

}  // namespace foldkit
