#include "compare/mesh_compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>

namespace foldkit {

namespace {

std::string num(double v) {
  // Shortest of %.15g / %.17g that reads back as the same double.
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.15g", v);
  if (std::strtod(buf, nullptr) != v) std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

struct Reporter {
  MeshComparison& r;
  std::size_t max;
  void add(const std::string& s) {
    ++r.differences;
    if (r.reports.size() < max) r.reports.push_back(s);
  }
  // Summary lines bypass the count (they describe differences already counted).
  void note(const std::string& s) {
    if (r.reports.size() < max) r.reports.push_back(s);
  }
};

// Compares two tuple-major value lists of the same shape.
void compare_values(Reporter& rep, const std::string& what, const std::vector<double>& a,
                    const std::vector<double>& b, int comps, const Tolerance& tol) {
  std::size_t count = 0, shown = 0;
  double worst = 0;
  std::size_t worst_at = 0;
  std::vector<std::string> first;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (tol.close(a[i], b[i])) continue;
    ++count;
    double d = std::fabs(a[i] - b[i]);
    if (!(d <= worst)) worst = d, worst_at = i;
    if (shown < 5) {
      ++shown;
      std::string idx = "[" + std::to_string(i / comps) + "]";
      if (comps > 1) idx += "[" + std::to_string(i % comps) + "]";
      first.push_back(what + " " + idx + ": " + num(a[i]) + " vs " + num(b[i]) + " (diff " +
                      num(a[i] - b[i]) + ")");
    }
  }
  if (count == 0) return;
  rep.r.differences += count;
  rep.note(what + ": " + std::to_string(count) + " of " + std::to_string(a.size()) +
           " values differ, largest |diff| " + num(worst) + " at [" +
           std::to_string(worst_at / comps) + "]");
  for (const auto& s : first) rep.note("  " + s);
}

void compare_maps(Reporter& rep, const char* kind, const DataMap& a, const DataMap& b,
                  const Tolerance& tol, const std::set<std::string>& ignore) {
  std::set<std::string> names;
  for (const auto& [k, v] : a) names.insert(k);
  for (const auto& [k, v] : b) names.insert(k);
  for (const auto& name : names) {
    if (ignore.count(name)) continue;
    const std::string what = std::string(kind) + " array '" + name + "'";
    auto ia = a.find(name), ib = b.find(name);
    if (ia == a.end()) {
      rep.add(what + " is only in the second mesh");
      continue;
    }
    if (ib == b.end()) {
      rep.add(what + " is only in the first mesh");
      continue;
    }
    const DataArray &x = ia->second, &y = ib->second;
    if (x.components != y.components) {
      rep.add(what + " has " + std::to_string(x.components) + " vs " +
              std::to_string(y.components) + " components");
      continue;
    }
    if (x.values.size() != y.values.size()) {
      rep.add(what + " has " + std::to_string(x.tuples()) + " vs " + std::to_string(y.tuples()) +
              " tuples");
      continue;
    }
    compare_values(rep, what, x.values, y.values, std::max(1, x.components), tol);
  }
}

}  // namespace

MeshComparison mesh_compare(const Mesh& a, const Mesh& b, const Tolerance& tol,
                            std::size_t max_reports, const std::vector<std::string>& ignore) {
  MeshComparison result;
  Reporter rep{result, max_reports};
  const std::set<std::string> ign(ignore.begin(), ignore.end());

  if (a.points.rows() != b.points.rows()) {
    rep.add("points: " + std::to_string(a.points.rows()) + " vs " +
            std::to_string(b.points.rows()));
  } else {
    std::vector<double> pa(a.points.data(), a.points.data() + a.points.size());
    std::vector<double> pb(b.points.data(), b.points.data() + b.points.size());
    compare_values(rep, "points", pa, pb, 3, tol);
  }

  if (a.cells.rows() != b.cells.rows() || a.cells.cols() != b.cells.cols()) {
    rep.add("cells: " + std::to_string(a.cells.rows()) + " x " + std::to_string(a.cells.cols()) +
            " vs " + std::to_string(b.cells.rows()) + " x " + std::to_string(b.cells.cols()));
  } else {
    std::size_t count = 0;
    std::vector<std::string> first;
    for (Eigen::Index c = 0; c < a.cells.rows(); ++c) {
      if (a.cells.row(c) == b.cells.row(c)) continue;
      if (++count <= 5) {
        std::string s = "  cell [" + std::to_string(c) + "]:";
        for (Eigen::Index k = 0; k < a.cells.cols(); ++k) s += " " + std::to_string(a.cells(c, k));
        s += " vs";
        for (Eigen::Index k = 0; k < b.cells.cols(); ++k) s += " " + std::to_string(b.cells(c, k));
        first.push_back(s);
      }
    }
    if (count) {
      result.differences += count;
      rep.note("cells: " + std::to_string(count) + " of " + std::to_string(a.cells.rows()) +
               " differ");
      for (const auto& s : first) rep.note(s);
    }
  }

  compare_maps(rep, "point", a.point_data, b.point_data, tol, ign);
  compare_maps(rep, "cell", a.cell_data, b.cell_data, tol, ign);
  compare_maps(rep, "field", a.field_data, b.field_data, tol, ign);
  return result;
}

}  // namespace foldkit
