#include "mesh/spatial_hash.hpp"

#include <cmath>
#include <numeric>
#include <string>

#include "core/error.hpp"

namespace foldkit {

int SpatialHash::coord(double v, int axis) const {
  const double c = std::floor((v - origin_[axis]) * inv_cell_);
  if (!(c >= -1.0)) return -1;  // also NaN
  if (c >= static_cast<double>(n_[axis])) return static_cast<int>(n_[axis]);
  return static_cast<int>(c);
}

SpatialHash::SpatialHash(const Points& lo, const Points& hi, double cell, const char* selected,
                         const int* keys) {
  if (!(cell > 0.0) || !std::isfinite(cell))
    throw Error("spatial hash: cell width " + std::to_string(cell) + " is not positive");
  if (lo.rows() != hi.rows()) throw Error("spatial hash: lower and upper corner counts differ");
  const Eigen::Index nb = lo.rows();
  if (nb == 0) return;
  if (!lo.allFinite() || !hi.allFinite()) throw Error("spatial hash: non-finite box corner");
  if (keys) box_keys_.assign(keys, keys + 2 * nb);
  origin_ = lo.colwise().minCoeff();
  const Eigen::RowVector3d extent = hi.colwise().maxCoeff() - origin_;
  // Keys must fit in int64 and coordinates in int32: cap each axis at 2^20 cells.
  constexpr double kMaxCells = 1 << 20;
  cell = std::max(cell, extent.maxCoeff() / (kMaxCells - 2));
  cell_ = cell;
  inv_cell_ = 1.0 / cell;
  for (int k = 0; k < 3; ++k)
    n_[k] = static_cast<std::int64_t>(std::floor(extent[k] * inv_cell_)) + 1;

  // Each box's cell range; lo_c is kept for the sparse path's first-cell bits.
  std::vector<std::int32_t> lo_c(3 * static_cast<std::size_t>(nb)),
      hi_c(3 * static_cast<std::size_t>(nb));
  std::size_t total = 0;  // entries without the selection
  for (Eigen::Index b = 0; b < nb; ++b) {
    std::size_t count = 1;
    for (int k = 0; k < 3; ++k) {
      const std::size_t i = 3 * static_cast<std::size_t>(b) + k;
      lo_c[i] = coord(lo(b, k), k);
      hi_c[i] = std::max(coord(hi(b, k), k), lo_c[i]);
      count *= static_cast<std::size_t>(hi_c[i] - lo_c[i] + 1);
    }
    total += count;
  }
  const std::int64_t ncells = n_[0] * n_[1] * n_[2];
  const bool dense = ncells <= 4 * static_cast<std::int64_t>(total) + (std::int64_t{1} << 16) &&
                     total < (std::size_t{1} << 32);
  // f(key, first) for every cell of box b, first the bits of first_.
  auto box_cells = [&](Eigen::Index b, auto&& f) {
    const std::int32_t* l = &lo_c[3 * static_cast<std::size_t>(b)];
    const std::int32_t* h = &hi_c[3 * static_cast<std::size_t>(b)];
    for (std::int64_t iz = l[2]; iz <= h[2]; ++iz)
      for (std::int64_t iy = l[1]; iy <= h[1]; ++iy)
        for (std::int64_t ix = l[0]; ix <= h[0]; ++ix)
          f((iz * n_[1] + iy) * n_[0] + ix,
            (ix == l[0] ? 1u : 0u) | (iy == l[1] ? 2u : 0u) | (iz == l[2] ? 4u : 0u));
  };
  // With a selection, the cells holding a selected box (dense: a flag per
  // cell; sparse: their sorted keys) bound where the other boxes go.
  std::vector<char> marked_cell;
  std::vector<std::int64_t> marked_key;
  if (selected) {
    if (dense) marked_cell.assign(static_cast<std::size_t>(ncells), 0);
    for (Eigen::Index b = 0; b < nb; ++b)
      if (selected[b])
        box_cells(b, [&](std::int64_t key, unsigned) {
          if (dense)
            marked_cell[static_cast<std::size_t>(key)] = 1;
          else
            marked_key.push_back(key);
        });
    std::sort(marked_key.begin(), marked_key.end());
    marked_key.erase(std::unique(marked_key.begin(), marked_key.end()), marked_key.end());
  }
  auto each_entry = [&](auto&& emit) {
    for (Eigen::Index b = 0; b < nb; ++b) {
      const bool all = !selected || selected[b];
      box_cells(b, [&](std::int64_t key, unsigned first) {
        if (all || (dense ? marked_cell[static_cast<std::size_t>(key)] != 0
                          : std::binary_search(marked_key.begin(), marked_key.end(), key)))
          emit(key, static_cast<int>(b), first);
      });
    }
  };
  corner_.resize(6 * static_cast<std::size_t>(nb));
  for (Eigen::Index b = 0; b < nb; ++b)
    for (int k = 0; k < 3; ++k) {
      corner_[6 * static_cast<std::size_t>(b) + k] = lo(b, k);
      corner_[6 * static_cast<std::size_t>(b) + 3 + k] = hi(b, k);
    }
  if (dense) {
    // Counting sort by cell; boxes are emitted in index order, so each
    // cell's boxes are ascending, as the sorted entries of the sparse path.
    cell_start_.assign(static_cast<std::size_t>(ncells) + 1, 0);
    each_entry(
        [&](std::int64_t key, int, unsigned) { ++cell_start_[static_cast<std::size_t>(key) + 1]; });
    for (std::size_t k = 0; k < static_cast<std::size_t>(ncells); ++k)
      cell_start_[k + 1] += cell_start_[k];
    const std::size_t n = cell_start_.back();
    box_.resize(n);
    first_.resize(n);
    std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
    each_entry([&](std::int64_t key, int b, unsigned first) {
      const std::size_t e = fill[static_cast<std::size_t>(key)]++;
      box_[e] = b;
      first_[e] = static_cast<std::uint8_t>(first);
    });
    for (std::size_t k = 0; k < static_cast<std::size_t>(ncells); ++k)
      if (cell_start_[k] < cell_start_[k + 1]) occupied_.push_back(cell_start_[k]);
    occupied_.push_back(n);
    return;
  }
  auto push = [&](std::int64_t key, int b, std::size_t e) {
    box_[e] = b;
    if (keys_.empty() || keys_.back() != key) {
      keys_.push_back(key);
      start_.push_back(e);
    }
  };
  if (ncells <= (std::int64_t{1} << 32)) {
    // Common case: (key, box) packed in one word sorts about twice as fast.
    std::vector<std::uint64_t> entry;
    if (!selected) entry.reserve(total);
    each_entry([&](std::int64_t key, int b, unsigned) {
      entry.push_back(static_cast<std::uint64_t>(key) << 32 | static_cast<std::uint32_t>(b));
    });
    std::sort(entry.begin(), entry.end());
    box_.resize(entry.size());
    for (std::size_t e = 0; e < entry.size(); ++e)
      push(static_cast<std::int64_t>(entry[e] >> 32), static_cast<int>(entry[e] & 0xffffffffu), e);
  } else {
    std::vector<std::pair<std::int64_t, int>> entry;
    if (!selected) entry.reserve(total);
    each_entry([&](std::int64_t key, int b, unsigned) { entry.emplace_back(key, b); });
    std::sort(entry.begin(), entry.end());
    box_.resize(entry.size());
    for (std::size_t e = 0; e < entry.size(); ++e) push(entry[e].first, entry[e].second, e);
  }
  start_.push_back(box_.size());
  // First-cell bits from each entry's cell and its box's first cell.
  first_.resize(box_.size());
  for (std::size_t k = 0; k < keys_.size(); ++k) {
    const std::int64_t key = keys_[k];
    const std::int64_t c[3] = {key % n_[0], (key / n_[0]) % n_[1], key / (n_[0] * n_[1])};
    for (std::size_t e = start_[k]; e < start_[k + 1]; ++e) {
      const std::int32_t* l = &lo_c[3 * static_cast<std::size_t>(box_[e])];
      first_[e] = static_cast<std::uint8_t>((c[0] == l[0] ? 1 : 0) | (c[1] == l[1] ? 2 : 0) |
                                            (c[2] == l[2] ? 4 : 0));
    }
  }
  occupied_ = start_;
}

}  // namespace foldkit
