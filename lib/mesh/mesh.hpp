// Mesh containers shared by every tool and file format.
//
// One container, Mesh, holds either a tetrahedral mesh (cells #C by 4) or a
// triangle surface (cells #C by 3), with named point, cell and field data.
// Index base is 0 everywhere in memory, whatever the file format uses.
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace foldkit {

// #V by 3 list of vertex positions (row-major so xyz triples are contiguous).
using Points = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
// #C by k list of 0-based vertex indices per cell (k = 3 triangles, 4 tets).
using Cells = Eigen::Matrix<int, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using Tets = Eigen::Matrix<int, Eigen::Dynamic, 4, Eigen::RowMajor>;
using Tris = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;

// Storage type a writer should use; values are always held as double.
enum class ScalarType { Float64, Int32 };

// A named data array: ntuples() tuples of `components` values, tuple-major.
struct DataArray {
  int components = 1;
  std::vector<double> values;
  ScalarType type = ScalarType::Float64;

  std::size_t tuples() const { return components > 0 ? values.size() / components : 0; }
  double& operator()(std::size_t tuple, int comp = 0) { return values[tuple * components + comp]; }
  double operator()(std::size_t tuple, int comp = 0) const {
    return values[tuple * components + comp];
  }

  static DataArray scalar(double v) { return DataArray{1, {v}, ScalarType::Float64}; }
};

// Sorted by name, so writers emit arrays in a deterministic order.
using DataMap = std::map<std::string, DataArray>;

// Text metadata (GIFTI MetaData Name/Value pairs), sorted by name.
using MetaMap = std::map<std::string, std::string>;

// One entry of a label table (GIFTI LabelTable): the name of an integer
// label value and its colour, each channel in [0, 1].
struct Label {
  std::string name;
  double red = 1, green = 1, blue = 1, alpha = 1;
};

struct Mesh {
  Points points;
  Cells cells;  // #C by 3 (triangles) or #C by 4 (tets)
  DataMap point_data, cell_data, field_data;
  // Text metadata and label tables, held for GIFTI (docs/design.md section 3);
  // every other format ignores them. metadata: file-level entries that are
  // not numbers (numbers go to field_data), e.g. AnatomicalStructurePrimary;
  // keys starting "gifti:" hold the coordinate system of the geometry
  // (gifti:DataSpace, gifti:TransformedSpace, gifti:MatrixData = 16 numbers,
  // row-major). point_metadata[array]: that point array's entries other than
  // its Name. labels: label value -> name and colour, for Int32 label arrays.
  MetaMap metadata;
  std::map<std::string, MetaMap> point_metadata;
  std::map<int, Label> labels;

  bool is_tet() const { return cells.cols() == 4; }
  bool is_surface() const { return cells.cols() == 3; }
  Eigen::Index num_points() const { return points.rows(); }
  Eigen::Index num_cells() const { return cells.rows(); }

  // Field data helpers: a missing scalar throws Error naming the key.
  double field(const std::string& key) const;
  double field_or(const std::string& key, double fallback) const;
  void set_field(const std::string& key, double v) { field_data[key] = DataArray::scalar(v); }
  // Point/cell array with a check of its shape; throws Error naming the array,
  // its tuple count and the expected count.
  const DataArray& point_array(const std::string& name, int components) const;
  const DataArray& cell_array(const std::string& name, int components) const;
};

// Throws Error if any index is out of range, any coordinate or data value is
// not finite, or a data array's tuple count does not match its owner.
void validate(const Mesh& m);

}  // namespace foldkit
