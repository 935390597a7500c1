// What every fuzz target (tests/fuzz/fuzz_*.cpp, docs/design.md section 6)
// checks beyond "does not crash": a reader either throws foldkit::Error or
// returns a result that holds its invariants (a mesh validates: indices in
// range, finite values, array sizes matching their owners, counts as the
// file announced). Anything else, another exception type included, aborts,
// which libFuzzer reports as a crash and saves the input.
#pragma once
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "core/error.hpp"
#include "io/mesh_io.hpp"
#include "mesh/mesh.hpp"
#include "mesh/orientation.hpp"

namespace foldkit::fuzz {

[[noreturn]] inline void fail(const std::string& what) {
  std::fprintf(stderr, "fuzz invariant violated: %s\n", what.c_str());
  std::abort();
}

inline void require(bool ok, const std::string& what) {
  if (!ok) fail(what);
}

// Runs read(); true when it returned, false when it threw foldkit::Error
// (with a message). Any other exception aborts.
template <class F>
bool returns(F&& read) {
  try {
    read();
    return true;
  } catch (const Error& e) {
    require(e.what()[0] != '\0', "foldkit::Error without a message");
    return false;
  } catch (const std::exception& e) {
    fail(std::string("exception other than foldkit::Error: ") + e.what());
  } catch (...) {
    fail("exception other than foldkit::Error (not a std::exception)");
  }
}

// The mesh invariants, checked here directly (not only through validate(),
// whose own agreement is checked too). `surface_only`: the format cannot
// hold tetrahedra.
inline void check_mesh(Mesh& m, bool surface_only) {
  const Eigen::Index n = m.num_points();
  require(m.points.cols() == 3, "points are not #V by 3");
  if (m.num_cells() > 0) {
    require(m.cells.cols() == 3 || m.cells.cols() == 4, "cells neither triangles nor tets");
    require(!surface_only || m.cells.cols() == 3, "tetrahedra from a surface-only format");
  }
  for (Eigen::Index i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) require(std::isfinite(m.points(i, k)), "non-finite coordinate");
  for (Eigen::Index c = 0; c < m.num_cells(); ++c)
    for (Eigen::Index k = 0; k < m.cells.cols(); ++k)
      require(m.cells(c, k) >= 0 && m.cells(c, k) < n, "cell index out of range");
  auto arrays = [](const DataMap& map, std::size_t owners, const char* kind) {
    for (const auto& [name, a] : map) {
      require(a.components >= 1, std::string(kind) + " array with < 1 component");
      require(a.values.size() % static_cast<std::size_t>(a.components) == 0,
              std::string(kind) + " array not a whole number of tuples");
      if (owners != static_cast<std::size_t>(-1))
        require(a.tuples() == owners, std::string(kind) + " array '" + name + "' size mismatch");
      for (double v : a.values) require(std::isfinite(v), std::string(kind) + " non-finite value");
    }
  };
  arrays(m.point_data, static_cast<std::size_t>(n), "point");
  arrays(m.cell_data, static_cast<std::size_t>(m.num_cells()), "cell");
  arrays(m.field_data, static_cast<std::size_t>(-1), "field");
  try {
    validate(m);
  } catch (const std::exception& e) {
    fail(std::string("validate() refuses a mesh the checks above accept: ") + e.what());
  }
  // What read_mesh does next; it may refuse (Error) but must not crash.
  returns([&] { repair_orientation(m); });
}

// A mesh format's reader on arbitrary bytes. Returns the mesh's presence so
// targets can check format-specific counts.
inline bool fuzz_mesh_format(const MeshFormat& f, const std::string& bytes, Mesh* out = nullptr) {
  Mesh m;
  if (!returns([&] { m = f.read(bytes, "fuzz"); })) return false;
  check_mesh(m, !f.reads_tets);
  if (out) *out = std::move(m);
  return true;
}

}  // namespace foldkit::fuzz
