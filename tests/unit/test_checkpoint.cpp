// Checkpoints (io/checkpoint.hpp): the fingerprint sees every part of the
// state grow reads, survives the file round trip, and a checkpoint is taken
// only for the segment whose tag it carries.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <string>

#include "core/error.hpp"
#include "grow_test_mesh.hpp"
#include "io/checkpoint.hpp"
#include "io/state_io.hpp"
#include "model/simulation.hpp"

using namespace foldkit;
using foldkit::testing::grid_state;

namespace {
std::string temp_path(const char* name) {
  return "/tmp/foldkit-ckpt-" + std::to_string(::getpid()) + "-" + name;
}
State sample() {
  State s = grid_state(3, 0.1);
  s.params_set = true;
  return s;
}
}  // namespace

TEST(Checkpoint, FingerprintSeesEveryPart) {
  const State s = sample();
  const std::uint64_t f = state_fingerprint(s);
  EXPECT_EQ(state_fingerprint(sample()), f) << "not a function of the state";
  auto changed = [&](auto edit) {
    State c = sample();
    edit(c);
    return state_fingerprint(c) != f;
  };
  EXPECT_TRUE(changed([](State& c) { c.x(3, 1) += 1e-12; }));
  EXPECT_TRUE(changed([](State& c) { c.X(0, 0) = -0.0 + c.X(0, 0) + 1e-15; }));
  EXPECT_TRUE(changed([](State& c) { c.v(1, 2) = 1e-300; }));
  EXPECT_TRUE(changed([](State& c) { c.y(2) += 1; }));
  EXPECT_TRUE(changed([](State& c) { std::swap(c.tets(0, 1), c.tets(0, 2)); }));
  EXPECT_TRUE(changed([](State& c) { c.growth_mask(0) = 0.5; }));
  EXPECT_TRUE(changed([](State& c) { c.step += 1; }));
  EXPECT_TRUE(changed([](State& c) { c.t += 1e-9; }));
  EXPECT_TRUE(changed([](State& c) { c.params.alpha *= 1.0000001; }));
  EXPECT_TRUE(changed([](State& c) { c.params.contact = !c.params.contact; }));
  EXPECT_TRUE(changed([](State& c) { c.params_set = false; }));
}

TEST(Checkpoint, RoundTripKeepsTheFingerprintAndTheTag) {
  State s = sample();
  s.v.setConstant(0.125);
  const CheckpointTag tag{state_fingerprint(s) ^ 0x9e3779b97f4a7c15ull, 1234};
  const std::string p = temp_path("a.vtu");
  write_checkpoint(s, tag, p);
  std::string why;
  const std::optional<State> back = read_checkpoint(p, tag, why);
  ASSERT_TRUE(back.has_value()) << why;
  EXPECT_TRUE(why.empty());
  EXPECT_EQ(state_fingerprint(*back), state_fingerprint(s));
  // Another source or another end step: not this segment's checkpoint.
  EXPECT_FALSE(read_checkpoint(p, {tag.source + 1, tag.to_step}, why).has_value());
  EXPECT_NE(why.find("belongs to another segment"), std::string::npos) << why;
  EXPECT_FALSE(read_checkpoint(p, {tag.source, tag.to_step + 1}, why).has_value());
  EXPECT_NE(why.find("belongs to another segment"), std::string::npos) << why;
  std::remove(p.c_str());
}

TEST(Checkpoint, AbsentPlainAndDamagedFiles) {
  std::string why = "stale";
  EXPECT_FALSE(read_checkpoint(temp_path("none.vtu"), {1, 2}, why).has_value());
  EXPECT_TRUE(why.empty()) << "an absent checkpoint needs no explanation";
  const std::string plain = temp_path("plain.vtu");
  write_state(sample(), plain);
  EXPECT_FALSE(read_checkpoint(plain, {1, 2}, why).has_value());
  EXPECT_NE(why.find("not a grow checkpoint"), std::string::npos) << why;
  // Cut in half (what a kill during a non-atomic write would leave).
  std::FILE* f = std::fopen(plain.c_str(), "r");
  ASSERT_NE(f, nullptr);
  std::string bytes(1 << 20, '\0');
  bytes.resize(std::fread(bytes.data(), 1, bytes.size(), f));
  std::fclose(f);
  f = std::fopen(plain.c_str(), "w");
  std::fwrite(bytes.data(), 1, bytes.size() / 2, f);
  std::fclose(f);
  EXPECT_THROW(read_checkpoint(plain, {1, 2}, why), Error);
  std::remove(plain.c_str());
}

TEST(Checkpoint, StepGridTooFineIsRefused) {
  EXPECT_EQ(step_of_time(1.0, 0.5), 2);
  EXPECT_THROW(step_of_time(0.1, 1e-157), Error);  // once llround overflowed to 0 steps
  EXPECT_THROW(step_of_time(0.1, 0.0), Error);
}
