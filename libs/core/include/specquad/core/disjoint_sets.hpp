#pragma once
// Disjoint sets of 0..n-1 (union-find with path halving). Each set's root is its smallest element,
// so roots, and any labels derived from them, do not depend on the order of the unions.

#include <algorithm>
#include <numeric>
#include <vector>

namespace specquad {

class DisjointSets {
 public:
  /// n singletons {0}, {1}, ..., {n-1}.
  explicit DisjointSets(int n) : parent_(static_cast<std::size_t>(n)) {
    std::iota(parent_.begin(), parent_.end(), 0);
  }

  /// The root of x's set: its smallest element.
  int find(int x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }

  /// Joins the sets of a and b.
  void unite(int a, int b) {
    a = find(a), b = find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }

 private:
  std::vector<int> parent_;
};

}  // namespace specquad
