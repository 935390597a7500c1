// A state file round trip keeps what the next segment needs exactly; in
// particular a tet inverted by the deformation keeps its reference node
// order, in a state file as in a checkpoint (found on a 2M-tet brain: one
// tet inverted at the end of 22 -> 29 GW had two nodes swapped by the
// reader's orientation repair, and the 29 -> 34 GW segment refused the
// state for a negative reference volume).
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Dense>
#include <cstdio>
#include <string>

#include "grow_test_mesh.hpp"
#include "core/error.hpp"
#include "io/checkpoint.hpp"
#include "io/mesh_io.hpp"
#include "io/state_io.hpp"
#include "mesh/boundary.hpp"

using namespace foldkit;

namespace {

double volume(const Points& P, const Tets& T, Eigen::Index e) {
  auto p = [&](int k) { return Eigen::Vector3d(P.row(T(e, k)).transpose()); };
  return tet_volume(p(0), p(1), p(2), p(3));
}

// A grid state whose tet 0 is inverted in the current configuration: its
// node 0 mirrored through the plane of the other three.
State inverted_state() {
  State s = foldkit::testing::grid_state(3, 0.1);
  s.params_set = true;
  const Eigen::Vector3d p1 = s.x.row(s.tets(0, 1)).transpose(),
                        p2 = s.x.row(s.tets(0, 2)).transpose(),
                        p3 = s.x.row(s.tets(0, 3)).transpose();
  const Eigen::Vector3d nrm = (p2 - p1).cross(p3 - p1).normalized();
  Eigen::Vector3d p0 = s.x.row(s.tets(0, 0)).transpose();
  p0 -= 2.0 * (p0 - p1).dot(nrm) * nrm;
  s.x.row(s.tets(0, 0)) = p0.transpose();
  return s;
}

void expect_reference_order(const State& s, const State& r) {
  ASSERT_EQ(r.tets.rows(), s.tets.rows());
  EXPECT_TRUE(r.tets == s.tets);
  for (Eigen::Index t = 0; t < r.tets.rows(); ++t)
    EXPECT_GT(volume(r.X, r.tets, t), 0.0) << "tet " << t;
  EXPECT_LT(volume(r.x, r.tets, 0), 0.0);  // still inverted, as written
}

std::string temp_path(const char* name) {
  return "/tmp/foldkit-state-" + std::to_string(::getpid()) + "-" + name;
}

}  // namespace

TEST(StateIo, InvertedTetKeepsItsReferenceOrder) {
  const State s = inverted_state();
  ASSERT_LT(volume(s.x, s.tets, 0), 0.0);
  ASSERT_GT(volume(s.X, s.tets, 0), 0.0);
  const std::string path = temp_path("s.vtu");
  write_state(s, path);
  const State r = read_state(path);
  std::remove(path.c_str());
  expect_reference_order(s, r);
}

TEST(StateIo, CheckpointKeepsTheReferenceOrderToo) {
  const State s = inverted_state();
  const CheckpointTag tag{state_fingerprint(s), 77};
  const std::string path = temp_path("c.vtu");
  write_checkpoint(s, tag, path);
  std::string why;
  const std::optional<State> r = read_checkpoint(path, tag, why);
  std::remove(path.c_str());
  ASSERT_TRUE(r.has_value()) << why;
  expect_reference_order(s, *r);
}

TEST(StateIo, ContactDistanceIsStoredAndOlderStatesReadTheDefault) {
  // The parameter's field round-trips; a state written before it existed
  // (no param_contact_distance) reads 0, the 0.2 a default; a negative value
  // is an error naming the field.
  State s = foldkit::testing::grid_state(3, 0.1);
  s.params_set = true;
  s.params.contact_distance = 0.0123;
  const std::string path = temp_path("hc.vtu");
  write_state(s, path);
  EXPECT_EQ(read_state(path).params.contact_distance, 0.0123);
  Mesh m = state_to_mesh(s);
  m.field_data.erase("param_contact_distance");
  write_mesh(m, path, "vtu");
  EXPECT_EQ(read_state(path).params.contact_distance, 0.0);
  m.set_field("param_contact_distance", -1.0);
  write_mesh(m, path, "vtu");
  try {
    read_state(path);
    ADD_FAILURE() << "negative contact distance accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("param_contact_distance"), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
}
