#include "core/work_claims.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace foldkit {

namespace {
std::uint64_t pack(std::uint32_t front, std::uint32_t back) {
  return static_cast<std::uint64_t>(back) << 32 | front;
}
std::uint32_t front_of(std::uint64_t r) {
  return static_cast<std::uint32_t>(r);
}
std::uint32_t back_of(std::uint64_t r) {
  return static_cast<std::uint32_t>(r >> 32);
}
}  // namespace

void WorkClaims::reset(int n, int parts, int chunk) {
  if (n < 0 || parts < 1 || chunk < 1)
    throw Error("WorkClaims: bad loop (n " + std::to_string(n) + ", parts " +
                std::to_string(parts) + ", chunk " + std::to_string(chunk) + ")");
  if (parts > capacity_) {
    part_ = std::make_unique<Part[]>(static_cast<std::size_t>(parts));
    capacity_ = parts;
  }
  parts_ = parts;
  chunk_ = chunk;
  // Part boundaries on whole chunks, so that a part's claims are the same
  // chunks as a one-thread loop's.
  const long chunks = (static_cast<long>(n) + chunk - 1) / chunk;
  for (int p = 0; p < parts; ++p) {
    const long c0 = chunks * p / parts, c1 = chunks * (p + 1) / parts;
    const auto lo = static_cast<std::uint32_t>(std::min<long>(c0 * chunk, n));
    const auto hi = static_cast<std::uint32_t>(std::min<long>(c1 * chunk, n));
    part_[p].range.store(pack(lo, hi), std::memory_order_relaxed);
  }
}

// Relaxed order suffices: the claims only have to be disjoint, which the
// read-modify-write guarantees; the data a loop writes is ordered by the
// barrier after it.
bool WorkClaims::claim_front(Part& p, int& lo, int& hi) const {
  std::uint64_t r = p.range.load(std::memory_order_relaxed);
  for (;;) {
    const std::uint32_t f = front_of(r), b = back_of(r);
    if (f >= b) return false;
    const std::uint32_t nf = std::min<std::uint32_t>(f + static_cast<std::uint32_t>(chunk_), b);
    if (p.range.compare_exchange_weak(r, pack(nf, b), std::memory_order_relaxed)) {
      lo = static_cast<int>(f);
      hi = static_cast<int>(nf);
      return true;
    }
  }
}

bool WorkClaims::claim_back(Part& p, int& lo, int& hi) const {
  std::uint64_t r = p.range.load(std::memory_order_relaxed);
  for (;;) {
    const std::uint32_t f = front_of(r), b = back_of(r);
    if (f >= b) return false;
    const std::uint32_t nb = b - std::min<std::uint32_t>(static_cast<std::uint32_t>(chunk_), b - f);
    if (p.range.compare_exchange_weak(r, pack(f, nb), std::memory_order_relaxed)) {
      lo = static_cast<int>(nb);
      hi = static_cast<int>(b);
      return true;
    }
  }
}

bool WorkClaims::next(int me, int& lo, int& hi) {
  if (me >= 0 && me < parts_ && claim_front(part_[me], lo, hi)) return true;
  const int start = (me >= 0 && me < parts_) ? me + 1 : 0;
  for (int k = 0; k < parts_; ++k) {
    const int v = (start + k) % parts_;
    if (v != me && claim_back(part_[v], lo, hi)) return true;
  }
  return false;
}

}  // namespace foldkit
