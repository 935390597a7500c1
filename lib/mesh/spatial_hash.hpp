// Uniform grid of cubic cells over a set of axis-aligned boxes, for proximity
// queries (contact lists, nearest-triangle searches).
//
// Storage is a list of (cell key, box index) entries sorted by cell, then
// box: no hash map, so building and querying are deterministic and need no
// per-cell allocation. When the grid has few cells for its entries (at most
// 4 per entry plus 2^16: a surface in its bounding box) every cell's start
// is kept in a dense array, filled by a counting sort, and a query reads
// its cells' ranges directly; otherwise the distinct occupied keys are kept
// sorted and each row of cells costs one binary search. Both give the same
// visits in the same order. Each box is
// entered in every cell its extent overlaps, so boxes of any size are found;
// the cell width only trades memory against the number of candidates.
#pragma once
#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "mesh/mesh.hpp"

namespace foldkit {

class SpatialHash {
 public:
  SpatialHash() = default;
  // lo, hi: #B x 3 lower and upper box corners (lo <= hi), any length unit;
  // cell: cell width in that unit, > 0. Throws Error on non-finite corners or
  // a non-positive cell width. The width is enlarged if the grid would need
  // more than about 2^20 cells along an axis.
  SpatialHash(const Points& lo, const Points& hi, double cell);

  // Calls visit(b) exactly once for every box b whose cell range overlaps the
  // cell range of the query box [qlo, qhi]. That is a superset of the boxes
  // that intersect the query box. Visits are ordered by cell key, then by box
  // index, so they depend only on the input, never on threads. Thread-safe.
  // Boxes b >= before are skipped before any other work (a search for the
  // pairs b < a of a set with itself): a cell's boxes are ascending, so its
  // scan stops at the first of them.
  template <class Visit>
  void query(const Eigen::RowVector3d& qlo, const Eigen::RowVector3d& qhi, Visit&& visit,
             int before = std::numeric_limits<int>::max()) const;

  double cell() const { return cell_; }
  std::size_t entries() const { return box_.size(); }

 private:
  // Monotone in v, so a point inside a box always gets a cell inside the box's
  // cell range, whatever the rounding.
  int coord(double v, int axis) const;

  double cell_ = 1.0, inv_cell_ = 1.0;
  Eigen::RowVector3d origin_ = Eigen::RowVector3d::Zero();
  std::int64_t n_[3] = {0, 0, 0};
  std::vector<std::uint32_t>
      cell_start_;                  // dense: #cells + 1 entry offsets per cell key; else empty
  std::vector<std::int64_t> keys_;  // sparse: distinct occupied cell keys, ascending
  std::vector<std::size_t> start_;  // entries of keys_[k] are box_[start_[k] .. start_[k+1])
  std::vector<int> box_;            // box index per entry
  // Per entry, bit k: the entry's cell is the first of its box along axis
  // k. A query reports a box in the lowest cell both ranges share: there,
  // along each axis, the cell is the query's first or the box's first, so
  // the test reads one byte in entry order (not the box's corner cells).
  std::vector<std::uint8_t> first_;
  std::vector<std::int32_t> lo_;  // #B x 3 lower cell coordinates (construction only)
  void mark_first_cells();
};

template <class Visit>
void SpatialHash::query(const Eigen::RowVector3d& qlo, const Eigen::RowVector3d& qhi, Visit&& visit,
                        int before) const {
  if (box_.empty()) return;
  int lo[3], hi[3];
  for (int k = 0; k < 3; ++k) {
    lo[k] = coord(qlo[k], k);
    hi[k] = coord(qhi[k], k);
    if (hi[k] < 0 || lo[k] >= n_[k] || lo[k] > hi[k]) return;
    lo[k] = std::max(lo[k], 0);
    hi[k] = std::min<int>(hi[k], static_cast<int>(n_[k] - 1));
  }
  // Report a box only in the lowest cell shared by both ranges: along each
  // axis where this cell is not the query's first, it must be the box's.
  auto visit_cell = [&](int ix, int iy, int iz, std::size_t e0, std::size_t e1) {
    const unsigned need =
        (ix != lo[0] ? 1u : 0u) | (iy != lo[1] ? 2u : 0u) | (iz != lo[2] ? 4u : 0u);
    // The cell's boxes below `before` are a prefix; the first-cell test is
    // a coin toss per entry: select without branches into a buffer, then
    // visit in entry order.
    int chosen[64];
    for (std::size_t c0 = e0; c0 < e1 && box_[c0] < before; c0 += 64) {
      const std::size_t c1 = std::min(e1, c0 + 64);
      int n = 0;
      std::size_t e = c0;
      for (; e < c1 && box_[e] < before; ++e) {
        chosen[n] = box_[e];
        n += static_cast<int>((first_[e] & need) == need);
      }
      for (int k = 0; k < n; ++k) visit(chosen[k]);
      if (e < c1) break;
    }
  };
  for (int iz = lo[2]; iz <= hi[2]; ++iz)
    for (int iy = lo[1]; iy <= hi[1]; ++iy) {
      const std::int64_t row = (iz * n_[1] + iy) * n_[0];
      if (!cell_start_.empty()) {
        for (int ix = lo[0]; ix <= hi[0]; ++ix) {
          const std::size_t key = static_cast<std::size_t>(row + ix);
          visit_cell(ix, iy, iz, cell_start_[key], cell_start_[key + 1]);
        }
        continue;
      }
      // One search per row of cells: keys along x are consecutive.
      auto it = std::lower_bound(keys_.begin(), keys_.end(), row + lo[0]);
      for (; it != keys_.end() && *it <= row + hi[0]; ++it) {
        const std::size_t k = static_cast<std::size_t>(it - keys_.begin());
        visit_cell(static_cast<int>(*it - row), iy, iz, start_[k], start_[k + 1]);
      }
    }
}

}  // namespace foldkit
