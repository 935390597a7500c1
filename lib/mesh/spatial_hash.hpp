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
// the cell width only trades memory against the number of cells scanned.
// The grid keeps a copy of the boxes' corners (48 bytes a box, in box
// order), so a query reports only the boxes that meet the query box and a
// join tests its cells' boxes without the caller's arrays.
#pragma once
#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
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
  // selected: null, or #B flags (nonzero: selected). With flags, a box that
  // is not selected is entered only in the cells that hold a selected box:
  // the grid of a join with the same flags (cell_pairs), which needs no
  // other cell, built in time and memory near the selected boxes rather
  // than the whole set (a partial contact update re-lists the pairs of a
  // tenth of the surface). query() then sees only those cells.
  // keys: null, or #B x 2 ints (row-major): cell_pairs then leaves out the
  // pairs of boxes that share a key (mesh edges sharing a vertex: two in
  // three of the meeting edge boxes of a surface), inside its vectorised
  // test instead of in the caller's.
  SpatialHash(const Points& lo, const Points& hi, double cell, const char* selected = nullptr,
              const int* keys = nullptr);

  // Calls visit(b) exactly once for every box b that meets the closed query
  // box [qlo, qhi] (lo_b <= qhi and hi_b >= qlo on every axis), and for no
  // other. Visits are ordered by cell key, then by box index, so they depend
  // only on the input, never on threads. Thread-safe.
  template <class Visit>
  void query(const Eigen::RowVector3d& qlo, const Eigen::RowVector3d& qhi, Visit&& visit) const;

  // The join: over k < occupied_cells(), cell_pairs(k, selected, visit)
  // calls visit(a, b), a < b, exactly once for every pair of boxes that
  // meet (closed boxes, as for query), in the lowest cell the two share
  // (along each axis the first cell of one of them), and for no other pair.
  // selected: null, or the flags the grid was built with, and then only the
  // pairs with at least one selected box. Pairs that share a key (the
  // constructor's keys) are left out. A cell of k boxes costs up to
  // k^2 / 2 box tests on k boxes (in the cache after the first row), where
  // a query per box reads every box of the cells around its query box;
  // with a selection, k_selected k. The cells are independent (a parallel
  // loop over k needs no locks); within one, visits come in an order that
  // depends on the input only.
  std::size_t occupied_cells() const { return occupied_.empty() ? 0 : occupied_.size() - 1; }
  template <class Visit>
  void cell_pairs(std::size_t k, const char* selected, Visit&& visit) const;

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
  std::vector<double> corner_;      // #B x 6: each box's lo (3), then hi (3)
  std::vector<int> box_keys_;       // #B x 2 keys of the boxes, or empty
  // Entry offsets of the occupied cells in key order, then the entry count.
  std::vector<std::size_t> occupied_;
  // Per entry, bit k: the entry's cell is the first of its box along axis
  // k. A query reports a box in the lowest cell both ranges share: there,
  // along each axis, the cell is the query's first or the box's first, so
  // the test reads one byte in entry order (not the box's corner cells).
  std::vector<std::uint8_t> first_;
};

template <class Visit>
void SpatialHash::query(const Eigen::RowVector3d& qlo, const Eigen::RowVector3d& qhi,
                        Visit&& visit) const {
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
    // The first-cell and box tests are a coin toss per entry: select
    // without branches into a buffer, then visit in entry order.
    int chosen[64];
    for (std::size_t c0 = e0; c0 < e1; c0 += 64) {
      const std::size_t c1 = std::min(e1, c0 + 64);
      int n = 0;
      for (std::size_t e = c0; e < c1; ++e) {
        const double* b = &corner_[6 * static_cast<std::size_t>(box_[e])];
        chosen[n] = box_[e];
        n += static_cast<int>(((first_[e] & need) == need) & (b[0] <= qhi[0]) & (b[1] <= qhi[1]) &
                              (b[2] <= qhi[2]) & (b[3] >= qlo[0]) & (b[4] >= qlo[1]) &
                              (b[5] >= qlo[2]));
      }
      for (int k = 0; k < n; ++k) visit(chosen[k]);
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

template <class Visit>
void SpatialHash::cell_pairs(std::size_t k, const char* selected, Visit&& visit) const {
  const std::size_t e0 = occupied_[k], e1 = occupied_[k + 1], nk = e1 - e0;
  auto corner = [&](std::size_t e) { return &corner_[6 * static_cast<std::size_t>(box_[e])]; };
  auto sel = [&](std::size_t e) -> std::uint8_t {
    return selected == nullptr || selected[box_[e]] != 0;
  };
  constexpr std::size_t kJoinCell = 256;
  if (nk > kJoinCell) {  // a crowded cell: pair by pair
    auto shared = [&](std::size_t i, std::size_t j) {
      if (box_keys_.empty()) return false;
      const int* a = &box_keys_[2 * static_cast<std::size_t>(box_[i])];
      const int* b = &box_keys_[2 * static_cast<std::size_t>(box_[j])];
      return a[0] == b[0] || a[0] == b[1] || a[1] == b[0] || a[1] == b[1];
    };
    for (std::size_t i = e0; i < e1; ++i)
      for (std::size_t j = i + 1; j < e1; ++j) {
        const double *ca = corner(i), *cb = corner(j);
        // Without a selected box of the two, the pair does not count.
        if ((sel(i) | sel(j)) && ((first_[i] | first_[j]) & 7u) == 7u && ca[0] <= cb[3] &&
            ca[1] <= cb[4] && ca[2] <= cb[5] && cb[0] <= ca[3] && cb[1] <= ca[4] &&
            cb[2] <= ca[5] && !shared(i, j))
          visit(box_[i], box_[j]);
      }
    return;
  }
  // The cell's boxes gathered into columns (corners, first-cell bits,
  // selection, keys): the test of one box against the rest of the cell is
  // then a loop the compiler vectorises (AVX2 or AVX-512, whichever the
  // build targets), and the pairs that pass are visited in order.
  alignas(64) double lx[kJoinCell], ly[kJoinCell], lz[kJoinCell], ux[kJoinCell], uy[kJoinCell],
      uz[kJoinCell];
  alignas(64) std::uint8_t fb[kJoinCell], sb[kJoinCell], pass[kJoinCell];
  alignas(64) int k0[kJoinCell], k1[kJoinCell];
  const bool keyed = !box_keys_.empty();
  for (std::size_t j = 0; j < nk; ++j) {
    const double* c = corner(e0 + j);
    lx[j] = c[0];
    ly[j] = c[1];
    lz[j] = c[2];
    ux[j] = c[3];
    uy[j] = c[4];
    uz[j] = c[5];
    fb[j] = first_[e0 + j];
    sb[j] = sel(e0 + j);
    // Without keys, two distinct values no box shares.
    k0[j] = keyed ? box_keys_[2 * static_cast<std::size_t>(box_[e0 + j])] : -1;
    k1[j] = keyed ? box_keys_[2 * static_cast<std::size_t>(box_[e0 + j]) + 1] : -2;
  }
  // Row i against the entries j in [j0, nk) (the row's box counts as
  // selected: rows are run for selected boxes only when there is a
  // selection).
  auto row = [&](std::size_t i, std::size_t j0) {
    const double ax = lx[i], ay = ly[i], az = lz[i], bx = ux[i], by = uy[i], bz = uz[i];
    const unsigned fa = fb[i];
    const int a0 = keyed ? k0[i] : -3, a1 = keyed ? k1[i] : -4;
    for (std::size_t j = j0; j < nk; ++j)
      pass[j] =
          static_cast<std::uint8_t>((((fa | fb[j]) & 7u) == 7u) & (ax <= ux[j]) & (ay <= uy[j]) &
                                    (az <= uz[j]) & (lx[j] <= bx) & (ly[j] <= by) & (lz[j] <= bz) &
                                    (a0 != k0[j]) & (a0 != k1[j]) & (a1 != k0[j]) & (a1 != k1[j]));
  };
  if (selected != nullptr) {
    // A selection: only the rows of selected boxes, against every other box
    // of the cell (a pair of two selected ones from the smaller index's row
    // only): k_selected k tests instead of k^2 / 2, a few selected boxes
    // in a cell of about fifteen. A pair (j, i), j < i, is visited as
    // (box j, box i): the entries are ascending.
    for (std::size_t i = 0; i < nk; ++i) {
      if (!sb[i]) continue;
      row(i, 0);
      for (std::size_t j = 0; j < nk; ++j)
        if (pass[j] && j != i && (j > i || !sb[j]))
          j < i ? visit(box_[e0 + j], box_[e0 + i]) : visit(box_[e0 + i], box_[e0 + j]);
    }
    return;
  }
  for (std::size_t i = 0; i < nk; ++i) {
    row(i, i + 1);
    for (std::size_t j = i + 1; j < nk; ++j)
      if (pass[j]) visit(box_[e0 + i], box_[e0 + j]);
  }
}

}  // namespace foldkit
