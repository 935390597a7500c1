// Disjoint sets over 0..n-1 (union-find), for connected components of
// triangles (mesh/edge_topology.hpp) and of the triangle corners around a
// vertex (vertex fans).
//
// The root of a set is always its smallest element, so the partition and the
// representatives do not depend on the order of the unite() calls: callers
// can number sets by their lowest element without sorting. find() halves
// paths; n unite/find calls cost O(n log n) at worst, near-linear in
// practice.
#pragma once
#include <algorithm>
#include <numeric>
#include <vector>

namespace foldkit {

class UnionFind {
 public:
  explicit UnionFind(int n) : parent_(static_cast<std::size_t>(std::max(n, 0))) {
    std::iota(parent_.begin(), parent_.end(), 0);
  }

  int size() const { return static_cast<int>(parent_.size()); }

  // Representative (smallest element) of the set holding a, 0 <= a < size().
  int find(int a) {
    while (parent_[a] != a) a = parent_[a] = parent_[parent_[a]];
    return a;
  }

  // Merges the sets of a and b; false if they were already one set.
  bool unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a == b) return false;
    if (a < b) std::swap(a, b);
    parent_[a] = b;
    return true;
  }

 private:
  std::vector<int> parent_;
};

}  // namespace foldkit
