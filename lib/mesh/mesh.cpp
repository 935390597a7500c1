#include "mesh/mesh.hpp"

#include <cmath>

#include "core/error.hpp"

namespace foldkit {

double Mesh::field(const std::string& key) const {
  auto it = field_data.find(key);
  if (it == field_data.end() || it->second.values.empty())
    throw Error("field data '" + key + "' is missing");
  return it->second.values[0];
}

double Mesh::field_or(const std::string& key, double fallback) const {
  auto it = field_data.find(key);
  return (it == field_data.end() || it->second.values.empty()) ? fallback : it->second.values[0];
}

namespace {
const DataArray& get_array(const DataMap& map, const char* kind, const std::string& name,
                           int components, std::size_t expected) {
  auto it = map.find(name);
  if (it == map.end()) throw Error(std::string(kind) + " array '" + name + "' is missing");
  const DataArray& a = it->second;
  if (a.components != components)
    throw Error(std::string(kind) + " array '" + name + "' has " + std::to_string(a.components) +
                " components, expected " + std::to_string(components));
  if (a.tuples() != expected || a.values.size() != expected * components)
    throw Error(std::string(kind) + " array '" + name + "' has " + std::to_string(a.tuples()) +
                " tuples, expected " + std::to_string(expected));
  return a;
}
}  // namespace

const DataArray& Mesh::point_array(const std::string& name, int components) const {
  return get_array(point_data, "point", name, components, static_cast<std::size_t>(num_points()));
}
const DataArray& Mesh::cell_array(const std::string& name, int components) const {
  return get_array(cell_data, "cell", name, components, static_cast<std::size_t>(num_cells()));
}

void validate(const Mesh& m) {
  if (m.cells.cols() != 3 && m.cells.cols() != 4 && m.cells.rows() > 0)
    throw Error("cells have " + std::to_string(m.cells.cols()) +
                " vertices each; only triangles (3) and tetrahedra (4) are supported");
  for (Eigen::Index i = 0; i < m.points.rows(); ++i)
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(m.points(i, k)))
        throw Error("point " + std::to_string(i) + " has a non-finite coordinate");
  const Eigen::Index n = m.points.rows();
  for (Eigen::Index c = 0; c < m.cells.rows(); ++c)
    for (Eigen::Index k = 0; k < m.cells.cols(); ++k)
      if (m.cells(c, k) < 0 || m.cells(c, k) >= n)
        throw Error("cell " + std::to_string(c) + " refers to vertex " +
                    std::to_string(m.cells(c, k)) + ", out of range [0, " + std::to_string(n) +
                    ")");
  auto check = [](const DataMap& map, const char* kind, std::size_t expected) {
    for (const auto& [name, a] : map) {
      if (expected != static_cast<std::size_t>(-1) && a.tuples() != expected)
        throw Error(std::string(kind) + " array '" + name + "' has " + std::to_string(a.tuples()) +
                    " tuples, expected " + std::to_string(expected));
      for (std::size_t i = 0; i < a.values.size(); ++i)
        if (!std::isfinite(a.values[i]))
          throw Error(std::string(kind) + " array '" + name + "' has a non-finite value at tuple " +
                      std::to_string(i / std::max(1, a.components)));
    }
  };
  check(m.point_data, "point", static_cast<std::size_t>(m.points.rows()));
  check(m.cell_data, "cell", static_cast<std::size_t>(m.cells.rows()));
  check(m.field_data, "field", static_cast<std::size_t>(-1));
}

}  // namespace foldkit
