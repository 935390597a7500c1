// A node numbering with spatial locality (Morton / Z-order of the reference
// positions), and tets sorted by their smallest renumbered node, so the
// force loops touch memory mostly in sequence. Deterministic: a function of
// the reference positions and the tet list only, so a restarted run
// reproduces the same order.
#pragma once
#include <vector>

#include "mesh/mesh.hpp"

namespace foldkit {

struct NodeOrder {
  std::vector<int> old_of_new;      // #V: original index of internal node i
  std::vector<int> new_of_old;      // #V: inverse
  std::vector<int> tet_old_of_new;  // #T: original index of internal tet e
};

//   X     #V x 3 reference positions
//   tets  #T x 4 node indices
NodeOrder node_order(const Points& X, const Tets& tets);

}  // namespace foldkit
