#pragma once
// A bounding-volume hierarchy of axis-aligned boxes for nearest-primitive queries (closest point
// on a triangle mesh, nearest edge segment). Median split on the longest axis; deterministic.

#include <limits>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace specquad::spatial {

/// An axis-aligned box.
struct Box {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());
  void extend(const Eigen::Vector3d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  void extend(const Box& b) {
    lo = lo.cwiseMin(b.lo);
    hi = hi.cwiseMax(b.hi);
  }
  /// Squared distance from q to the box (0 inside).
  double squared_distance(const Eigen::Vector3d& q) const {
    return (lo - q).cwiseMax(q - hi).cwiseMax(0.0).squaredNorm();
  }
};

/// The hierarchy over primitives given by their boxes; primitives are referred to by index.
class AabbTree {
 public:
  /// Builds over `boxes` (one per primitive, in primitive order).
  explicit AabbTree(const std::vector<Box>& boxes);

  /// The primitive nearest to q and its squared distance, given `sq_dist(i, q)`, the squared
  /// distance from q to primitive i. `hint` (a primitive index or -1) seeds the search bound;
  /// the answer does not depend on it except among primitives at exactly equal distance.
  /// Returns (-1, inf) if the tree is empty.
  template <class SqDist>
  std::pair<int, double> nearest(const Eigen::Vector3d& q, SqDist&& sq_dist, int hint = -1) const;

 private:
  struct Node {
    Box box;
    int left = -1, right = -1;  ///< children (internal) or -1
    int begin = 0, end = 0;     ///< range in order_ (leaf)
  };
  int build(const std::vector<Box>& boxes, const std::vector<Eigen::Vector3d>& centres, int begin,
            int end);

  std::vector<Node> nodes_;
  std::vector<int> order_;
};

template <class SqDist>
std::pair<int, double> AabbTree::nearest(const Eigen::Vector3d& q, SqDist&& sq_dist,
                                         int hint) const {
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  if (nodes_.empty()) return {best, best_d};
  if (hint >= 0) {
    best = hint;
    best_d = sq_dist(hint, q);
  }
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& n = nodes_[stack[--top]];
    if (n.box.squared_distance(q) > best_d) continue;
    if (n.left < 0) {
      for (int k = n.begin; k < n.end; ++k) {
        const int i = order_[k];
        const double d = sq_dist(i, q);
        if (d < best_d || (d == best_d && i < best)) best_d = d, best = i;
      }
      continue;
    }
    const double dl = nodes_[n.left].box.squared_distance(q);
    const double dr = nodes_[n.right].box.squared_distance(q);
    // Push the farther child first so the nearer one is searched first.
    if (dl <= dr) {
      stack[top++] = n.right;
      stack[top++] = n.left;
    } else {
      stack[top++] = n.left;
      stack[top++] = n.right;
    }
  }
  return {best, best_d};
}

}  // namespace specquad::spatial
