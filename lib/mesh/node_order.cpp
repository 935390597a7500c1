#include "mesh/node_order.hpp"

#include <algorithm>
#include <cstdint>
#include <numeric>

namespace foldkit {

namespace {
// Spreads the low 21 bits of v so that there are two zero bits between each.
std::uint64_t spread3(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}
}  // namespace

NodeOrder node_order(const Points& X, const Tets& tets) {
  const Eigen::Index nv = X.rows(), nt = tets.rows();
  NodeOrder o;
  std::vector<std::uint64_t> key(nv, 0);
  if (nv > 0) {
    const Eigen::RowVector3d lo = X.colwise().minCoeff(), hi = X.colwise().maxCoeff();
    const double ext = std::max((hi - lo).maxCoeff(), 1e-300);
    for (Eigen::Index i = 0; i < nv; ++i) {
      std::uint64_t k = 0;
      for (int c = 0; c < 3; ++c) {
        const double u = std::clamp((X(i, c) - lo[c]) / ext, 0.0, 1.0);
        k |= spread3(static_cast<std::uint64_t>(u * 2097151.0)) << c;
      }
      key[i] = k;
    }
  }
  o.old_of_new.resize(nv);
  std::iota(o.old_of_new.begin(), o.old_of_new.end(), 0);
  std::stable_sort(o.old_of_new.begin(), o.old_of_new.end(),
                   [&](int a, int b) { return key[a] < key[b]; });
  o.new_of_old.resize(nv);
  for (Eigen::Index i = 0; i < nv; ++i) o.new_of_old[o.old_of_new[i]] = static_cast<int>(i);
  std::vector<int> tmin(nt);
  for (Eigen::Index e = 0; e < nt; ++e) {
    int m = o.new_of_old[tets(e, 0)];
    for (int k = 1; k < 4; ++k) m = std::min(m, o.new_of_old[tets(e, k)]);
    tmin[e] = m;
  }
  o.tet_old_of_new.resize(nt);
  std::iota(o.tet_old_of_new.begin(), o.tet_old_of_new.end(), 0);
  std::stable_sort(o.tet_old_of_new.begin(), o.tet_old_of_new.end(),
                   [&](int a, int b) { return tmin[a] < tmin[b]; });
  return o;
}

}  // namespace foldkit
