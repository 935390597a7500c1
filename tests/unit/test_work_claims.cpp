// WorkClaims (core/work_claims.hpp): every index of a loop is claimed
// exactly once, whatever the team; the owner's claims are its own part, in
// order; a thread relieves a slow one from the back of its part.
#include <gtest/gtest.h>
#include <omp.h>

#include <atomic>
#include <vector>

#include "core/error.hpp"
#include "core/work_claims.hpp"

using namespace foldkit;

namespace {

// Runs the loop with `team` threads on claims prepared for `parts` and
// counts the claims of each index; a claim that is empty or leaves [0, n)
// is counted in `bad`.
std::vector<int> claim_counts(int n, int parts, int chunk, int team, int& bad) {
  WorkClaims w;
  w.reset(n, parts, chunk);
  std::vector<std::atomic<int>> hits(static_cast<std::size_t>(n));
  std::atomic<int> wrong{0};
#pragma omp parallel num_threads(team)
  {
    int lo = 0, hi = 0;
    while (w.next(omp_get_thread_num(), lo, hi)) {
      if (lo < 0 || hi > n || lo >= hi) {
        wrong.fetch_add(1);
        continue;
      }
      for (int i = lo; i < hi; ++i) hits[static_cast<std::size_t>(i)].fetch_add(1);
    }
  }
  bad = wrong.load();
  std::vector<int> out;
  for (auto& h : hits) out.push_back(h.load());
  return out;
}

}  // namespace

TEST(WorkClaims, EveryIndexExactlyOnce) {
  for (int n : {0, 1, 7, 256, 257, 1000, 45716})
    for (int parts : {1, 2, 3, 8})
      for (int chunk : {1, 32, 256})
        for (int team : {1, 2, 4}) {
          int bad = 0;
          const std::vector<int> c = claim_counts(n, parts, chunk, team, bad);
          ASSERT_EQ(bad, 0) << "claims outside [0, " << n << ") or empty, parts " << parts
                            << ", chunk " << chunk << ", team " << team;
          for (int i = 0; i < n; ++i)
            ASSERT_EQ(c[static_cast<std::size_t>(i)], 1)
                << "index " << i << " of n " << n << ", parts " << parts << ", chunk " << chunk
                << ", team " << team;
        }
}

TEST(WorkClaims, OwnerTakesItsPartFrontToBack) {
  // One thread alone: claims for part 0 first, in order, in whole chunks.
  WorkClaims w;
  w.reset(1000, 2, 100);
  int lo = 0, hi = 0;
  std::vector<std::pair<int, int>> got;
  while (w.next(0, lo, hi)) got.emplace_back(lo, hi);
  // 10 chunks: part 0 holds chunks 0-4 ([0, 500)), part 1 chunks 5-9,
  // which thread 0 then steals from the back.
  const std::vector<std::pair<int, int>> want = {{0, 100},   {100, 200},  {200, 300}, {300, 400},
                                                 {400, 500}, {900, 1000}, {800, 900}, {700, 800},
                                                 {600, 700}, {500, 600}};
  EXPECT_EQ(got, want);
}

TEST(WorkClaims, PartsSplitOnWholeChunks) {
  // 1001 indices in chunks of 100 (11 chunks) for 2 threads: part 0 holds
  // chunks 0-4, part 1 chunks 5-10 ([500, 1001), its last one short).
  WorkClaims w;
  w.reset(1001, 2, 100);
  int lo = 0, hi = 0;
  ASSERT_TRUE(w.next(1, lo, hi));
  EXPECT_EQ(lo, 500);
  EXPECT_EQ(hi, 600);
  ASSERT_TRUE(w.next(0, lo, hi));  // thread 0 starts at the front of its part
  EXPECT_EQ(lo, 0);
  EXPECT_EQ(hi, 100);
}

TEST(WorkClaims, AThreadBeyondThePartsOnlySteals) {
  WorkClaims w;
  w.reset(10, 2, 3);  // chunks [0,3) [3,6) | [6,9) [9,10)
  int lo = 0, hi = 0;
  ASSERT_TRUE(w.next(5, lo, hi));
  EXPECT_EQ(lo, 3);  // from the back of part 0
  EXPECT_EQ(hi, 6);
  ASSERT_TRUE(w.next(0, lo, hi));  // the owner still gets its front
  EXPECT_EQ(lo, 0);
  EXPECT_EQ(hi, 3);
}

TEST(WorkClaims, ACopyStartsEmptyAndResetRefuses) {
  WorkClaims w;
  w.reset(10, 1, 2);
  WorkClaims copy = w;
  int lo = 0, hi = 0;
  EXPECT_FALSE(copy.next(0, lo, hi));
  EXPECT_THROW(w.reset(-1, 1, 1), Error);
  EXPECT_THROW(w.reset(10, 0, 1), Error);
  EXPECT_THROW(w.reset(10, 1, 0), Error);
}
