#include "mesh/incidence.hpp"

#include <string>

#include "core/error.hpp"

namespace foldkit {

Incidence incidence(const Tets& tets, Eigen::Index num_points) {
  Incidence inc;
  inc.offset.assign(static_cast<std::size_t>(num_points) + 1, 0);
  const Eigen::Index nt = tets.rows();
  for (Eigen::Index e = 0; e < nt; ++e)
    for (int k = 0; k < 4; ++k) {
      const int v = tets(e, k);
      if (v < 0 || v >= num_points)
        throw Error("tet " + std::to_string(e) + " refers to node " + std::to_string(v) + " of " +
                    std::to_string(num_points));
      ++inc.offset[v + 1];
    }
  for (Eigen::Index i = 0; i < num_points; ++i) {
    if (inc.offset[i + 1] == 0) throw Error("node " + std::to_string(i) + " belongs to no tet");
    inc.offset[i + 1] += inc.offset[i];
  }
  inc.slots.resize(static_cast<std::size_t>(4 * nt));
  std::vector<int> fill(inc.offset.begin(), inc.offset.end() - 1);
  // Tets in ascending order, so each node's slots come out sorted.
  for (Eigen::Index e = 0; e < nt; ++e)
    for (int k = 0; k < 4; ++k) inc.slots[fill[tets(e, k)]++] = static_cast<int>(4 * e + k);
  return inc;
}

}  // namespace foldkit
