// The eigenpair file's size arithmetic against hand counts and a written file.
#include <gtest/gtest.h>

#include <filesystem>

#include "io/eigenpairs_file.hpp"

using namespace foldkit;

TEST(EigenpairsFileSize, HandCounts) {
  // 10 vertices, 3 eigenpairs: 32 header + 3 * 8 values + 30 * 8 vectors + 8 checksum.
  EXPECT_EQ(eigenpairs_file_bytes(10, 3), 32u + 24u + 240u + 8u);
  EXPECT_EQ(eigenpairs_in_file(304, 10), 3);
  EXPECT_EQ(eigenpairs_in_file(304 + 87, 10), 3);  // rounded down
  EXPECT_EQ(eigenpairs_in_file(304 + 88, 10), 4);
  EXPECT_EQ(eigenpairs_in_file(40, 10), -1);  // header and checksum only
  EXPECT_EQ(eigenpairs_in_file(0, 10), -1);
  EXPECT_EQ(eigenpairs_in_file(41, 10), 0);
}

TEST(EigenpairsFileSize, MatchesAWrittenFile) {
  const Eigen::Index V = 7, N = 5;
  const Eigen::VectorXd values = Eigen::VectorXd::LinSpaced(N, 0, 4);
  const Eigen::MatrixXd vectors = Eigen::MatrixXd::Constant(V, N, 0.5);
  const std::string path =
      (std::filesystem::temp_directory_path() / "foldkit_eigenpairs_size_test.bin").string();
  write_eigenpairs(path, values, vectors, 42);
  const auto bytes = std::filesystem::file_size(path);
  std::filesystem::remove(path);
  EXPECT_EQ(bytes, eigenpairs_file_bytes(V, N));
  EXPECT_EQ(eigenpairs_in_file(bytes, V), N);
}
