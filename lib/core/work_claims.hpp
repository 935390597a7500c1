// Owner-first chunk claims for the loops of an OpenMP parallel region
// (docs/design.md section 8.1).
//
// A loop over [0, n) is split into one contiguous part per thread. Thread t
// claims chunks from the front of its own part first, so the same thread
// touches the same tets and nodes in every pass and every step and their
// cache lines stay in its core (schedule(static) does that too; dynamic
// chunks handed out in turn made the two threads share every array and cost
// 25% of a whole step on the 2-core development machine). When its part is
// exhausted it claims chunks from the back of the other parts, so a thread
// that lost its core to another process for a time slice is relieved by the
// others (schedule(static) would make the whole team wait for it at every
// barrier). Each claim is one compare-and-swap of a (front, back) pair, so
// the chunks of a part never overlap and every index is claimed exactly
// once. Which thread ran an index never changes a result as long as each
// index writes only its own outputs.
#pragma once
#include <atomic>
#include <cstdint>
#include <memory>

namespace foldkit {

class WorkClaims {
 public:
  WorkClaims() = default;
  // The claims are scratch of one loop: a copy starts empty (reset it).
  WorkClaims(const WorkClaims&) {}
  WorkClaims& operator=(const WorkClaims&) { return *this; }

  // Prepares a loop over [0, n) for `parts` threads (parts >= 1), claims of
  // `chunk` indices (chunk >= 1). Not thread-safe: call before the parallel
  // region (whose start orders it before every claim).
  void reset(int n, int parts, int chunk);

  // The next range [lo, hi) for thread `me` of the team (0-based; a thread
  // with me >= parts only steals): its own part's front first, then the
  // backs of the others. False when the whole loop is claimed.
  bool next(int me, int& lo, int& hi);

 private:
  // One part's unclaimed range: front in the low 32 bits, back in the high.
  struct alignas(64) Part {
    std::atomic<std::uint64_t> range{0};
  };
  bool claim_front(Part& p, int& lo, int& hi) const;
  bool claim_back(Part& p, int& lo, int& hi) const;

  std::unique_ptr<Part[]> part_;
  int capacity_ = 0, parts_ = 0, chunk_ = 1;
};

}  // namespace foldkit
