// Damaged files never crash a reader: every truncation and byte mutation of
// valid files either reads or throws foldkit::Error (deterministic mutations).
#include <gtest/gtest.h>

#include <cstdint>
#include <sstream>

#include "core/error.hpp"
#include "io/formats.hpp"
#include "mesh/orientation.hpp"

using namespace foldkit;

namespace {

Mesh sample(bool tets) {
  Mesh m;
  m.points.resize(6, 3);
  m.points << 1, 0, 0, 0, 1, 0, 0, 0, 1, -1, 0, 0, 0, -1, 0, 0, 0, -1;
  if (tets) {
    m.cells.resize(4, 4);
    m.cells << 0, 1, 2, 5, 1, 3, 2, 5, 3, 4, 2, 5, 4, 0, 2, 5;
    m.cell_data["mask"] = DataArray{1, {1, 0, 1, 0}, ScalarType::Int32};
  } else {
    m.cells.resize(8, 3);
    m.cells << 0, 1, 2, 1, 3, 2, 3, 4, 2, 4, 0, 2, 1, 0, 5, 3, 1, 5, 4, 3, 5, 0, 4, 5;
  }
  m.point_data["k"] = DataArray{1, {1, 2, 3, 4, 5, 6}, ScalarType::Float64};
  m.set_field("GA", 22);
  return m;
}

// Reads, validates and repairs; only foldkit::Error may escape.
void survive(const MeshFormat& f, const std::string& bytes, const std::string& what) {
  try {
    Mesh m = f.read(bytes, "fuzz");
    validate(m);
    repair_orientation(m);
  } catch (const Error&) {
  } catch (const std::exception& e) {
    ADD_FAILURE() << f.name << " " << what << ": non-foldkit exception: " << e.what();
  }
}

}  // namespace

TEST(Fuzz, TruncationsAndMutations) {
  std::uint64_t state = 12345;
  auto next = [&] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return state >> 33;
  };
  const std::string specials = "<>\"'=&;/ \n\r\t-0123456789.eE+_AZaz=#%";
  for (const MeshFormat* f : mesh_formats()) {
    std::ostringstream os;
    f->write(sample(f->writes_tets), os);
    const std::string good = os.str();
    for (int i = 0; i <= 60; ++i) survive(*f, good.substr(0, good.size() * i / 60), "truncated");
    for (int i = 0; i < 400; ++i) {
      std::string b = good;
      const int edits = 1 + static_cast<int>(next() % 3);
      for (int e = 0; e < edits; ++e) {
        std::size_t pos = next() % b.size();
        b[pos] = next() % 2 ? static_cast<char>(next() % 256) : specials[next() % specials.size()];
      }
      survive(*f, b, "mutated #" + std::to_string(i));
    }
  }
}
