// Union-find with path halving and union by size, on dense ids.
#pragma once

#include <utility>
#include <vector>

#include "htloops/core/types.hpp"

namespace htloops {

// One array: the parent of a non-root, minus the size of a root's set. A find at a
// million random ids is a chain of cache misses; one array is one miss per step.
class UnionFind {
 public:
  explicit UnionFind(Index n) : parent_(n, -1) {}
  Index find(Index x) {
    while (parent_[x] >= 0) {
      const Index up = parent_[parent_[x]];
      if (up >= 0) parent_[x] = up;
      x = parent_[x];
    }
    return x;
  }
  // Returns false when a and b were already in one set.
  bool unite(Index a, Index b) {
    a = find(a);
    b = find(b);
    if (a == b) return false;
    if (parent_[a] > parent_[b]) std::swap(a, b);  // a's set is the larger (or as large)
    parent_[a] += parent_[b];
    parent_[b] = a;
    return true;
  }
  // A hint that x will be looked up soon.
  void prefetch(Index x) const { __builtin_prefetch(parent_.data() + x); }

 private:
  std::vector<Index> parent_;
};

}  // namespace htloops
