// A state file round trip keeps what the next segment needs exactly; in
// particular a tet inverted by the deformation keeps its reference node
// order (found on a 2M-tet brain: one tet inverted at the end of 22 -> 29 GW
// had two nodes swapped by the reader's orientation repair, and the
// 29 -> 34 GW segment refused the state for a negative reference volume).
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Dense>
#include <cstdio>
#include <string>

#include "grow_test_mesh.hpp"
#include "io/state_io.hpp"

using namespace foldkit;

namespace {

double volume6(const Points& P, const Tets& T, Eigen::Index e) {
  Eigen::Matrix3d A;
  for (int k = 0; k < 3; ++k) A.col(k) = (P.row(T(e, k + 1)) - P.row(T(e, 0))).transpose();
  return A.determinant();
}

}  // namespace

TEST(StateIo, InvertedTetKeepsItsReferenceOrder) {
  State s = foldkit::testing::grid_state(3, 0.1);
  s.params_set = true;
  // Invert tet 0 in the current configuration: its node 0 mirrored through
  // the plane of the other three.
  const Eigen::Index e = 0;
  const Eigen::Vector3d p1 = s.x.row(s.tets(e, 1)).transpose(),
                        p2 = s.x.row(s.tets(e, 2)).transpose(),
                        p3 = s.x.row(s.tets(e, 3)).transpose();
  const Eigen::Vector3d nrm = (p2 - p1).cross(p3 - p1).normalized();
  Eigen::Vector3d p0 = s.x.row(s.tets(e, 0)).transpose();
  p0 -= 2.0 * (p0 - p1).dot(nrm) * nrm;
  s.x.row(s.tets(e, 0)) = p0.transpose();
  ASSERT_LT(volume6(s.x, s.tets, e), 0.0);
  ASSERT_GT(volume6(s.X, s.tets, e), 0.0);

  const std::string path = "/tmp/foldkit-state-" + std::to_string(::getpid()) + ".vtu";
  write_state(s, path);
  const State r = read_state(path);
  std::remove(path.c_str());
  ASSERT_EQ(r.tets.rows(), s.tets.rows());
  EXPECT_TRUE(r.tets == s.tets);
  for (Eigen::Index t = 0; t < r.tets.rows(); ++t)
    EXPECT_GT(volume6(r.X, r.tets, t), 0.0) << "tet " << t;
  EXPECT_LT(volume6(r.x, r.tets, e), 0.0);  // still inverted, as written
}
