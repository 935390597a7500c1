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

SpatialHash::SpatialHash(const Points& lo, const Points& hi, double cell) {
  if (!(cell > 0.0) || !std::isfinite(cell))
    throw Error("spatial hash: cell width " + std::to_string(cell) + " is not positive");
  if (lo.rows() != hi.rows()) throw Error("spatial hash: lower and upper corner counts differ");
  const Eigen::Index nb = lo.rows();
  if (nb == 0) return;
  if (!lo.allFinite() || !hi.allFinite()) throw Error("spatial hash: non-finite box corner");
  origin_ = lo.colwise().minCoeff();
  const Eigen::RowVector3d extent = hi.colwise().maxCoeff() - origin_;
  // Keys must fit in int64 and coordinates in int32: cap each axis at 2^20 cells.
  constexpr double kMaxCells = 1 << 20;
  cell = std::max(cell, extent.maxCoeff() / (kMaxCells - 2));
  cell_ = cell;
  inv_cell_ = 1.0 / cell;
  for (int k = 0; k < 3; ++k)
    n_[k] = static_cast<std::int64_t>(std::floor(extent[k] * inv_cell_)) + 1;

  lo_.resize(3 * static_cast<std::size_t>(nb));
  std::vector<std::int32_t> hi_c(3 * static_cast<std::size_t>(nb));
  std::size_t total = 0;
  for (Eigen::Index b = 0; b < nb; ++b) {
    std::size_t count = 1;
    for (int k = 0; k < 3; ++k) {
      const std::size_t i = 3 * static_cast<std::size_t>(b) + k;
      lo_[i] = coord(lo(b, k), k);
      hi_c[i] = std::max(coord(hi(b, k), k), lo_[i]);
      count *= static_cast<std::size_t>(hi_c[i] - lo_[i] + 1);
    }
    total += count;
  }

  auto each_entry = [&](auto&& emit) {
    for (Eigen::Index b = 0; b < nb; ++b) {
      const std::int32_t* l = &lo_[3 * static_cast<std::size_t>(b)];
      const std::int32_t* h = &hi_c[3 * static_cast<std::size_t>(b)];
      for (std::int64_t iz = l[2]; iz <= h[2]; ++iz)
        for (std::int64_t iy = l[1]; iy <= h[1]; ++iy)
          for (std::int64_t ix = l[0]; ix <= h[0]; ++ix)
            emit((iz * n_[1] + iy) * n_[0] + ix, static_cast<int>(b));
    }
  };
  auto push = [&](std::int64_t key, int b, std::size_t e) {
    box_[e] = b;
    if (keys_.empty() || keys_.back() != key) {
      keys_.push_back(key);
      start_.push_back(e);
    }
  };
  box_.resize(total);
  const std::int64_t ncells = n_[0] * n_[1] * n_[2];
  if (ncells <= 4 * static_cast<std::int64_t>(total) + (std::int64_t{1} << 16) &&
      total < (std::size_t{1} << 32)) {
    // Dense: counting sort by cell; boxes are emitted in index order, so each
    // cell's boxes are ascending, as the sorted entries of the sparse path.
    cell_start_.assign(static_cast<std::size_t>(ncells) + 1, 0);
    each_entry([&](std::int64_t key, int) { ++cell_start_[static_cast<std::size_t>(key) + 1]; });
    for (std::size_t k = 0; k < static_cast<std::size_t>(ncells); ++k)
      cell_start_[k + 1] += cell_start_[k];
    std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
    each_entry([&](std::int64_t key, int b) { box_[fill[static_cast<std::size_t>(key)]++] = b; });
    mark_first_cells();
    return;
  }
  if (ncells <= (std::int64_t{1} << 32)) {
    // Common case: (key, box) packed in one word sorts about twice as fast.
    std::vector<std::uint64_t> entry;
    entry.reserve(total);
    each_entry([&](std::int64_t key, int b) {
      entry.push_back(static_cast<std::uint64_t>(key) << 32 | static_cast<std::uint32_t>(b));
    });
    std::sort(entry.begin(), entry.end());
    for (std::size_t e = 0; e < entry.size(); ++e)
      push(static_cast<std::int64_t>(entry[e] >> 32), static_cast<int>(entry[e] & 0xffffffffu), e);
  } else {
    std::vector<std::pair<std::int64_t, int>> entry;
    entry.reserve(total);
    each_entry([&](std::int64_t key, int b) { entry.emplace_back(key, b); });
    std::sort(entry.begin(), entry.end());
    for (std::size_t e = 0; e < entry.size(); ++e) push(entry[e].first, entry[e].second, e);
  }
  start_.push_back(total);
  mark_first_cells();
}

void SpatialHash::mark_first_cells() {
  first_.assign(box_.size(), 0);
  auto mark = [&](std::int64_t key, std::size_t e0, std::size_t e1) {
    const std::int64_t c[3] = {key % n_[0], (key / n_[0]) % n_[1], key / (n_[0] * n_[1])};
    for (std::size_t e = e0; e < e1; ++e) {
      const std::int32_t* l = &lo_[3 * static_cast<std::size_t>(box_[e])];
      first_[e] = static_cast<std::uint8_t>((c[0] == l[0] ? 1 : 0) | (c[1] == l[1] ? 2 : 0) |
                                            (c[2] == l[2] ? 4 : 0));
    }
  };
  if (!cell_start_.empty()) {
    for (std::size_t k = 0; k + 1 < cell_start_.size(); ++k)
      if (cell_start_[k] < cell_start_[k + 1])
        mark(static_cast<std::int64_t>(k), cell_start_[k], cell_start_[k + 1]);
  } else {
    for (std::size_t k = 0; k < keys_.size(); ++k) mark(keys_[k], start_[k], start_[k + 1]);
  }
  lo_.clear();
  lo_.shrink_to_fit();
}

}  // namespace foldkit
