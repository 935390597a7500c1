// The integration loop: energy bookkeeping, determinism across thread counts
// and segment splits, loud failure on instability.
#include <gtest/gtest.h>
#include <omp.h>

#include <cstring>
#include <random>

#include "core/error.hpp"
#include "grow_test_mesh.hpp"
#include "io/state_io.hpp"
#include "model/simulation.hpp"

using namespace foldkit;
using foldkit::testing::grid_state;

namespace {

State box(int n, double h, unsigned seed, double jitter) {
  State s = grid_state(n, h);
  s.params_set = true;
  s.params.thickness_initial = 2.0 * h;
  s.params.thickening = h;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-jitter, jitter);
  for (Eigen::Index i = 0; i < s.x.rows(); ++i)
    for (int c = 0; c < 3; ++c) s.x(i, c) += U(rng) * h;
  return s;
}

bool same_bytes(const Points& a, const Points& b) {
  return a.rows() == b.rows() && std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}

}  // namespace

TEST(Simulation, TimeStepAndGrid) {
  ModelParams p;
  EXPECT_DOUBLE_EQ(time_step(p, 0.02), 0.05 * std::sqrt(0.01 * 0.0004 / 5.0));
  p.dt_scale = 2.0;
  EXPECT_DOUBLE_EQ(time_step(p, 0.02), 0.1 * std::sqrt(0.01 * 0.0004 / 5.0));
  EXPECT_EQ(step_of_time(0.0, 1e-4), 0);
  EXPECT_EQ(step_of_time(0.10004, 1e-4), 1000);
}

TEST(Simulation, EnergyConservedWithoutDamping) {
  State s = box(4, 0.1, 1, 0.05);
  s.params.alpha = 0.0;       // no growth: E does not depend on t
  s.params.thickening = 0.0;  // gm, mu fixed
  s.params.damping = 0.0;
  s.params.contact = false;
  s.params.dt_scale = 0.1;
  Simulation sim(s, 0);
  StepLog log;
  sim.advance(&log);
  const double E0 = log.kinetic + log.elastic;
  ASSERT_GT(log.elastic, 0.0);
  double worst = 0, kmax = 0;
  for (int i = 0; i < 400; ++i) {
    sim.advance(&log);
    worst = std::max(worst, std::fabs(log.kinetic + log.elastic - E0) / E0);
    kmax = std::max(kmax, log.kinetic);
  }
  EXPECT_GT(kmax, 0.1 * E0) << "the body should oscillate";
  EXPECT_LT(worst, 1e-4);
}

TEST(Simulation, EnergyDecreasesWithDamping) {
  State s = box(4, 0.1, 2, 0.05);
  s.params.alpha = 0.0;
  s.params.thickening = 0.0;
  s.params.contact = false;
  Simulation sim(s, 0);
  StepLog log;
  sim.advance(&log);
  double prev = log.kinetic + log.elastic;
  const double E0 = prev;
  for (int i = 0; i < 300; ++i) {
    sim.advance(&log);
    const double E = log.kinetic + log.elastic;
    EXPECT_LE(E, prev * (1 + 1e-12)) << "step " << log.step;
    prev = E;
  }
  EXPECT_LT(prev, 0.5 * E0);
}

TEST(Simulation, ThreadCountDoesNotChangeBytes) {
  // 12^3 cubes: above the parallel thresholds of every loop.
  State s = box(12, 0.05, 3, 0.02);
  s.params.alpha = 20.0;  // fast growth, so something happens in few steps
  State out1 = s, out2 = s;
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  {
    Simulation sim(s, 0);
    for (int i = 0; i < 60; ++i) sim.advance();
    sim.store(out1);
  }
  omp_set_num_threads(2);
  {
    Simulation sim(s, 0);
    for (int i = 0; i < 60; ++i) sim.advance();
    sim.store(out2);
  }
  omp_set_num_threads(saved);
  EXPECT_TRUE(same_bytes(out1.x, out2.x));
  EXPECT_TRUE(same_bytes(out1.v, out2.v));
  EXPECT_TRUE(same_bytes(out1.contact_anchor, out2.contact_anchor));
  EXPECT_FALSE(same_bytes(out1.x, s.x));
}

TEST(Simulation, SegmentsChainExactly) {
  State s = box(5, 0.05, 4, 0.02);
  s.params.alpha = 20.0;
  State whole = s;
  {
    Simulation sim(s, 0);
    for (int i = 0; i < 300; ++i) sim.advance();
    sim.store(whole);
  }
  State half = s;
  {
    Simulation sim(s, 0);
    for (int i = 0; i < 130; ++i) sim.advance();
    sim.store(half);
  }
  ASSERT_GT(half.contact_anchor.rows(), 0);
  State rest = half;
  {
    Simulation sim(half, half.step);
    for (int i = 130; i < 300; ++i) sim.advance();
    sim.store(rest);
  }
  EXPECT_EQ(rest.step, 300);
  EXPECT_EQ(rest.t, whole.t);
  EXPECT_TRUE(same_bytes(rest.x, whole.x));
  EXPECT_TRUE(same_bytes(rest.v, whole.v));
  EXPECT_TRUE(same_bytes(rest.contact_anchor, whole.contact_anchor));
}

TEST(Simulation, HugeTimeStepFailsLoudly) {
  State s = box(4, 0.1, 5, 0.05);
  s.params.dt_scale = 50.0;
  Simulation sim(s, 0);
  sim.set_max_substep_level(0);  // every step whole
  try {
    for (int i = 0; i < 1000; ++i) sim.advance();
    FAIL() << "no failure detected";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("numerical failure at step"), std::string::npos) << m;
    EXPECT_NE(m.find("GA "), std::string::npos) << m;
    EXPECT_NE(m.find("limit"), std::string::npos) << m;
  }
}

// The same scene completes when base steps may be split: sub-steps where the
// motion is fast, outputs on the base grid, and a cap that still fails.
TEST(Simulation, SubstepsRescueAFastScene) {
  State s = box(4, 0.1, 5, 0.05);
  s.params.dt_scale = 50.0;
  Simulation sim(s, 0);
  StepLog log;
  int deepest_logged = 0;
  for (int i = 0; i < 1000; ++i) {
    sim.advance(&log);
    EXPECT_EQ(log.step, i);
    deepest_logged = std::max(deepest_logged, log.substep_level);
  }
  EXPECT_EQ(sim.step(), 1000);
  EXPECT_EQ(sim.time(), 1000 * sim.dt());
  const SubstepStats& u = sim.substep_stats();
  EXPECT_GT(u.substepped_steps, 0);
  EXPECT_LT(u.substepped_steps, 1000);
  EXPECT_GE(u.deepest_level, 1);
  EXPECT_EQ(u.deepest_level, deepest_logged);
  EXPECT_GE(u.substeps, 2 * u.substepped_steps);
  EXPECT_GE(u.first_step, 0);
  EXPECT_LE(u.first_step, u.last_step);
  EXPECT_GT(u.max_base_displacement, kSubstepTrigger * kMaxStepFraction * s.mesh_spacing);
  State out = s;
  sim.store(out);
  EXPECT_EQ(out.step, 1000);
  for (Eigen::Index i = 0; i < out.x.size(); ++i) ASSERT_TRUE(std::isfinite(out.x.data()[i]));

  Simulation capped(s, 0);
  capped.set_max_substep_level(1);
  try {
    for (int i = 0; i < 1000; ++i) capped.advance();
    FAIL() << "no failure at sub-step level cap 1";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("numerical failure at step"), std::string::npos) << m;
    EXPECT_NE(m.find("sub-step of dt/2 (the deepest level, 1)"), std::string::npos) << m;
  }
  EXPECT_THROW(capped.set_max_substep_level(kMaxSubstepLevel + 1), Error);
  EXPECT_THROW(capped.set_max_substep_level(-1), Error);
}

// Sub-stepped runs keep the bytes across thread counts (2197 nodes: above
// every parallel threshold) and across a split into segments in the middle
// of the sub-stepped stretch.
TEST(Simulation, SubstepsKeepTheBytes) {
  State s = box(12, 0.05, 3, 0.02);
  s.params.alpha = 0.0;  // the jittered box relaxes, faster than dt resolves
  s.params.dt_scale = 16.0;
  const int n = 24;
  State one = s, two = s, half = s, rest = s;
  const int saved = omp_get_max_threads();
  long long first = -1, last = -1, count = 0;
  int deepest = 0;
  omp_set_num_threads(1);
  {
    Simulation sim(s, 0);
    for (int i = 0; i < n; ++i) sim.advance();
    sim.store(one);
    first = sim.substep_stats().first_step;
    last = sim.substep_stats().last_step;
    count = sim.substep_stats().substepped_steps;
    deepest = sim.substep_stats().deepest_level;
    ASSERT_GT(sim.substep_stats().substepped_steps, 1);
  }
  omp_set_num_threads(2);
  {
    Simulation sim(s, 0);
    for (int i = 0; i < n; ++i) sim.advance();
    sim.store(two);
  }
  const long long cut = (first + last) / 2 + 1;
  {
    Simulation sim(s, 0);
    for (long long i = 0; i < cut; ++i) sim.advance();
    sim.store(half);
  }
  {
    Simulation sim(half, half.step);
    for (long long i = cut; i < n; ++i) sim.advance();
    sim.store(rest);
  }
  omp_set_num_threads(saved);
  EXPECT_TRUE(same_bytes(one.x, two.x));
  EXPECT_TRUE(same_bytes(one.v, two.v));
  EXPECT_TRUE(same_bytes(one.contact_anchor, two.contact_anchor));
  EXPECT_EQ(rest.step, n);
  EXPECT_TRUE(same_bytes(rest.x, one.x));
  EXPECT_TRUE(same_bytes(rest.v, one.v));
  EXPECT_TRUE(same_bytes(rest.contact_anchor, one.contact_anchor));
  std::printf("sub-stepped base steps from %lld to %lld (%lld, level %d), cut at %lld\n", first,
              last, count, deepest, cut);
}

// The first step of s must stop with a numerical failure whose message
// holds every one of `parts`.
void expect_first_step_fails(const State& s, std::initializer_list<const char*> parts) {
  Simulation sim(s, 0);
  try {
    sim.advance();
    FAIL() << "no failure detected";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("numerical failure at step "), std::string::npos) << m;
    for (const char* p : parts) EXPECT_NE(m.find(p), std::string::npos) << m;
  }
}

// More than 1% of the tets inverted: the state is no longer a body. A mirror
// image of the box inverts every tet (det F < 0), far beyond the limit.
TEST(Simulation, InvertedTetsFailLoudly) {
  State s = box(3, 0.1, 7, 0.0);
  s.x.col(0) *= -1.0;
  expect_first_step_fails(s, {"at step 0 ", "inverted elements"});
}

// A NaN velocity must stop the run, not propagate into the output.
TEST(Simulation, NonFiniteValuesFailLoudly) {
  State s = box(3, 0.1, 8, 0.0);
  s.v(5, 1) = std::nan("");
  expect_first_step_fails(s, {"at step 1 ", "= inf exceeds the limit"});
}

TEST(Simulation, RejectsInconsistentState) {
  State s = box(2, 0.1, 6, 0.0);
  State bad = s;
  bad.v.conservativeResize(bad.v.rows() - 1, 3);
  EXPECT_THROW(Simulation(bad, 0), Error);
  bad = s;
  bad.params_set = false;
  EXPECT_THROW(Simulation(bad, 0), Error);
  bad = s;
  bad.tet_normal.conservativeResize(3, 3);
  EXPECT_THROW(Simulation(bad, 0), Error);
}

TEST(Simulation, ContactStopsTwoBodiesFromInterpenetrating) {
  // Two boxes 0.5 h apart (outside the contact distance 0.2 h) thrown at
  // each other head-on, no growth, no damping.
  const double h = 0.1;
  State a = grid_state(3, h), b = grid_state(3, h);
  const Eigen::Index na = a.X.rows(), ta = a.tets.rows();
  State s = a;
  s.X.resize(2 * na, 3);
  s.X.topRows(na) = a.X.rowwise() - Eigen::RowVector3d(1.75 * h, 0, 0);
  s.X.bottomRows(na) = b.X.rowwise() + Eigen::RowVector3d(1.75 * h, 0, 0);
  s.x = s.X;
  s.v = Points::Zero(2 * na, 3);
  s.v.topRows(na).col(0).setConstant(3.0);
  s.v.bottomRows(na).col(0).setConstant(-3.0);
  s.y.resize(2 * na);
  s.y << a.y, b.y;
  s.tets.resize(2 * ta, 4);
  s.tets.topRows(ta) = a.tets;
  s.tets.bottomRows(ta) = b.tets.array() + static_cast<int>(na);
  s.tet_normal.resize(2 * ta, 3);
  s.tet_normal << a.tet_normal, b.tet_normal;
  s.growth_mask = Eigen::VectorXd::Ones(2 * ta);
  s.params_set = true;
  s.params.alpha = 0.0;
  s.params.damping = 0.0;
  s.params.thickness_initial = 0.2;
  s.params.thickening = 0.0;
  // The penalty stiffness kc a^2 / hc on a corner node of one tet's mass is
  // near the explicit stability limit at dt_scale 1 (k dt^2 / m ~ 3 per
  // pair); a smaller step keeps this test about contact, not stability.
  s.params.dt_scale = 0.5;
  Simulation sim(s, 0);
  State out = s;
  double closest = 1e9;
  for (int i = 0; i < 1200; ++i) {
    sim.advance();
    sim.store(out);
    const double gap = out.x.bottomRows(na).col(0).minCoeff() - out.x.topRows(na).col(0).maxCoeff();
    closest = std::min(closest, gap);
  }
  EXPECT_GT(closest, 0.0) << "the boxes interpenetrated";
  EXPECT_LT(closest, 0.2 * h) << "the boxes never came into contact range";
  // They bounced: now moving apart.
  EXPECT_LT(out.v.topRows(na).col(0).mean(), 0.0);
  EXPECT_GT(out.v.bottomRows(na).col(0).mean(), 0.0);
}

TEST(Simulation, VelocityMaskFixesComponents) {
  // Bottom layer: rollers (z fixed); one corner node fixed in all three
  // components. A nonzero initial velocity there is cancelled at once.
  State s = box(12, 0.05, 7, 0.02);
  s.params.alpha = 20.0;
  const double zmin = s.X.col(2).minCoeff();
  s.velocity_mask = Points::Ones(s.x.rows(), 3);
  int fixed_all = -1, rollers = 0;
  for (Eigen::Index i = 0; i < s.x.rows(); ++i)
    if (s.X(i, 2) < zmin + 1e-9) {
      s.velocity_mask(i, 2) = 0.0;
      s.v(i, 2) = 0.3;
      ++rollers;
      if (fixed_all < 0) {
        fixed_all = static_cast<int>(i);
        s.velocity_mask.row(i).setZero();
        s.v.row(i) << 0.1, -0.2, 0.3;
      }
    }
  ASSERT_EQ(rollers, 13 * 13);
  // Round trip through the file container keeps the mask.
  const State r = state_from_mesh(state_to_mesh(s));
  ASSERT_TRUE(same_bytes(r.velocity_mask, s.velocity_mask));
  State out1 = r, out2 = r;
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  {
    Simulation sim(r, 0);
    for (int i = 0; i < 30; ++i) sim.advance();
    sim.store(out1);
  }
  omp_set_num_threads(2);
  {
    Simulation sim(r, 0);
    for (int i = 0; i < 30; ++i) sim.advance();
    sim.store(out2);
  }
  omp_set_num_threads(saved);
  EXPECT_TRUE(same_bytes(out1.x, out2.x));
  EXPECT_TRUE(same_bytes(out1.v, out2.v));
  double moved_xy = 0.0;
  for (Eigen::Index i = 0; i < s.x.rows(); ++i) {
    if (s.velocity_mask(i, 2) != 0.0) continue;
    EXPECT_EQ(out1.x(i, 2), s.x(i, 2)) << "node " << i;
    EXPECT_EQ(out1.v(i, 2), 0.0) << "node " << i;
    if (i != fixed_all) moved_xy = std::max(moved_xy, std::fabs(out1.x(i, 0) - s.x(i, 0)));
  }
  EXPECT_GT(moved_xy, 0.0) << "rollers should slide in x/y";
  EXPECT_TRUE(out1.x.row(fixed_all) == s.x.row(fixed_all));
  // Unmasked nodes do move in z.
  EXPECT_GT((out1.x.col(2) - s.x.col(2)).cwiseAbs().maxCoeff(), 0.0);
  // Out-of-range values are rejected.
  Mesh m = state_to_mesh(s);
  m.point_data["velocity_mask"].values[5] = 1.5;
  EXPECT_THROW(state_from_mesh(m), Error);
}
