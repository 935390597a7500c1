// Damaged files never crash a reader, and a reader never hands out a broken
// mesh: every truncation and byte mutation of a valid file either throws
// foldkit::Error or returns a mesh that validates (indices in range, finite
// values, array sizes matching their owners). Truncations that cut away half
// the file or more must be refused, since every format announces its counts
// or closes its structure (ASCII STL, which does neither, is exempt); a
// reader that accepted everything would fail here, and the check itself is
// tested on such a reader (deterministic mutations).
#include <gtest/gtest.h>

#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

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

struct FuzzTally {
  int accepted = 0, refused = 0, broken = 0;  // broken: returned but invalid
  int short_accepted = 0;                     // truncated to <= 50% yet accepted
  std::vector<std::string> problems;          // first few, for the message
};

// One damaged input: read may throw Error; what it returns must validate
// (validate() throwing means the reader let a broken mesh through), and the
// orientation repair must survive it.
void try_read(const MeshFormat& f, const std::string& bytes, const std::string& what,
              bool short_cut, FuzzTally& t) {
  Mesh m;
  try {
    m = f.read(bytes, "fuzz");
  } catch (const Error&) {
    ++t.refused;
    return;
  } catch (const std::exception& e) {
    ++t.broken;
    t.problems.push_back(what + ": non-foldkit exception: " + e.what());
    return;
  }
  ++t.accepted;
  if (short_cut) {
    ++t.short_accepted;
    if (t.problems.size() < 5) t.problems.push_back(what + ": accepted");
  }
  try {
    validate(m);
    repair_orientation(m);
  } catch (const std::exception& e) {
    ++t.broken;
    if (t.problems.size() < 5) t.problems.push_back(what + ": returned a broken mesh: " + e.what());
  }
}

FuzzTally fuzz(const MeshFormat& f, const std::string& good) {
  FuzzTally t;
  std::uint64_t state = 12345;
  auto next = [&] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return state >> 33;
  };
  const std::string specials = "<>\"'=&;/ \n\r\t-0123456789.eE+_AZaz=#%";
  for (int i = 0; i <= 60; ++i)
    try_read(f, good.substr(0, good.size() * i / 60), "truncated to " + std::to_string(i) + "/60",
             i <= 30, t);
  for (int i = 0; i < 400; ++i) {
    std::string b = good;
    const int edits = 1 + static_cast<int>(next() % 3);
    for (int e = 0; e < edits; ++e) {
      std::size_t pos = next() % b.size();
      b[pos] = next() % 2 ? static_cast<char>(next() % 256) : specials[next() % specials.size()];
    }
    try_read(f, b, "mutated #" + std::to_string(i), false, t);
  }
  return t;
}

std::string written(const MeshFormat& f) {
  std::ostringstream os;
  f.write(sample(f.writes_tets), os);
  return os.str();
}

}  // namespace

TEST(Fuzz, TruncationsAndMutations) {
  for (const MeshFormat* f : mesh_formats()) {
    const std::string good = written(*f);
    const FuzzTally t = fuzz(*f, good);
    std::string list;
    for (const auto& p : t.problems) list += "\n  " + p;
    EXPECT_EQ(t.broken, 0) << f->name << ":" << list;
    const bool ascii_stl = f->name == "stl" && good.rfind("solid", 0) == 0;
    if (!ascii_stl) {
      EXPECT_EQ(t.short_accepted, 0) << f->name << ":" << list;
    }
    // Some damage must be noticed: a reader that refuses nothing is no reader.
    EXPECT_GT(t.refused, 31) << f->name << " refused only " << t.refused << " of 461 inputs";
  }
}

// The check above on a reader that ignores its input and always returns a
// valid mesh: it must be caught (short truncations accepted, nothing refused).
TEST(Fuzz, CheckCatchesAReaderThatAcceptsEverything) {
  MeshFormat lenient = vtu_format();
  lenient.read = [](const std::string&, const std::string&) { return sample(true); };
  const FuzzTally t = fuzz(lenient, written(vtu_format()));
  EXPECT_EQ(t.refused, 0);
  EXPECT_EQ(t.short_accepted, 31);
  EXPECT_EQ(t.accepted, 461);
}

// The check on a reader that returns a mesh with an index out of range.
TEST(Fuzz, CheckCatchesAReaderThatReturnsBrokenMeshes) {
  MeshFormat broken = off_format();
  broken.read = [](const std::string&, const std::string&) {
    Mesh m = sample(false);
    m.cells(0, 0) = 99;
    return m;
  };
  const FuzzTally t = fuzz(broken, written(off_format()));
  EXPECT_EQ(t.broken, 461);
}
