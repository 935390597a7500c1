// read_eigenpairs from a stream (the overload the fuzz target uses): a
// hand-built file of 3 vertices and 2 eigenpairs reads back exactly, and
// each kind of damage is refused with the source named.
#include <gtest/gtest.h>

#include <cstring>
#include <sstream>

#include "core/error.hpp"
#include "io/eigenpairs_file.hpp"

using namespace foldkit;

namespace {
// The layout of eigenpairs_file.hpp written out by hand: magic, #V, N, mesh
// checksum, N values, #V N vector entries, FNV-1a 64 of those data bytes.
std::string hand_file(std::uint64_t nv, std::uint64_t n, std::uint64_t sum,
                      const std::vector<double>& data) {
  std::string b = "FKEIGEN1";
  for (std::uint64_t h : {nv, n, sum}) b.append(reinterpret_cast<const char*>(&h), 8);
  std::uint64_t fnv = 1469598103934665603ull;
  for (double d : data) {
    unsigned char raw[8];
    std::memcpy(raw, &d, 8);
    for (unsigned char c : raw) fnv = (fnv ^ c) * 1099511628211ull;
    b.append(reinterpret_cast<const char*>(raw), 8);
  }
  b.append(reinterpret_cast<const char*>(&fnv), 8);
  return b;
}
const std::vector<double> kData = {0.0, 2.5, 1, 2, 3, -4, -5, -6};  // values, then columns

std::string message(const std::string& bytes, Eigen::Index nv = 3, std::uint64_t sum = 77) {
  std::istringstream in(bytes);
  Eigen::VectorXd v;
  Eigen::MatrixXd V;
  try {
    read_eigenpairs(in, "mem.bin", nv, sum, v, V);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(EigenpairsStream, ReadsAHandBuiltFile) {
  std::istringstream in(hand_file(3, 2, 77, kData));
  Eigen::VectorXd v;
  Eigen::MatrixXd V;
  read_eigenpairs(in, "mem.bin", 3, 77, v, V);
  ASSERT_EQ(v.size(), 2);
  ASSERT_EQ(V.rows(), 3);
  ASSERT_EQ(V.cols(), 2);
  EXPECT_EQ(v(1), 2.5);
  EXPECT_EQ(V(2, 0), 3);  // column by column
  EXPECT_EQ(V(0, 1), -4);
}

TEST(EigenpairsStream, RefusesDamage) {
  const std::string good = hand_file(3, 2, 77, kData);
  EXPECT_EQ(message(good), "");
  EXPECT_EQ(message("FKEIGEN2" + good.substr(8)),
            "reading mem.bin: not a foldkit eigenpair file (bad magic)");
  EXPECT_EQ(message(good.substr(0, good.size() - 1)), "reading mem.bin: file is truncated");
  EXPECT_NE(message(good, 4).find("for a mesh of 3 vertices, this surface has 4"),
            std::string::npos);
  EXPECT_NE(message(good, 3, 78).find("checksum mismatch"), std::string::npos);
  std::string flipped = good;
  flipped[40] ^= 1;
  EXPECT_EQ(message(flipped), "reading mem.bin: data checksum mismatch (corrupt file)");
  EXPECT_EQ(message(hand_file(3, 3, 77, {1, 2, 3, 1, 2, 3, 1, 2, 3, 1, 2, 3})),
            "reading mem.bin: eigenpair count 3 out of range");
  std::vector<double> inf = kData;
  inf[3] = 1.0 / 0.0;
  EXPECT_EQ(message(hand_file(3, 2, 77, inf)),
            "reading mem.bin: eigenpairs contain non-finite values");
}
