// Node -> tet-corner incidence, for deterministic gathers: each tet writes
// its per-corner values to its own slots (slot = 4 tet + corner), and every
// node sums its slots in this fixed order, whatever the thread count.
#pragma once
#include <vector>

#include "mesh/mesh.hpp"

namespace foldkit {

struct Incidence {
  // #V + 1 offsets into `slots`; node i owns slots[offset[i] .. offset[i+1]).
  std::vector<int> offset;
  // 4 #T slot ids (4 tet + corner), ascending within each node.
  std::vector<int> slots;
};

// Throws Error if a tet refers to a node outside [0, num_points) or a node
// is used by no tet.
Incidence incidence(const Tets& tets, Eigen::Index num_points);

}  // namespace foldkit
