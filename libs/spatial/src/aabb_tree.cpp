#include "specquad/spatial/aabb_tree.hpp"

#include <algorithm>

namespace specquad::spatial {
namespace {
constexpr int kLeafSize = 4;
}

AabbTree::AabbTree(const std::vector<Box>& boxes) {
  const int n = static_cast<int>(boxes.size());
  if (n == 0) return;
  std::vector<Eigen::Vector3d> centres(n);
  for (int i = 0; i < n; ++i) centres[i] = 0.5 * (boxes[i].lo + boxes[i].hi);
  order_.resize(n);
  for (int i = 0; i < n; ++i) order_[i] = i;
  nodes_.reserve(2 * n / kLeafSize + 2);
  build(boxes, centres, 0, n);
}

int AabbTree::build(const std::vector<Box>& boxes, const std::vector<Eigen::Vector3d>& centres,
                    int begin, int end) {
  const int id = static_cast<int>(nodes_.size());
  nodes_.push_back(Node{});
  Box box, centre_box;
  for (int k = begin; k < end; ++k) {
    box.extend(boxes[order_[k]]);
    centre_box.extend(centres[order_[k]]);
  }
  nodes_[id].box = box;
  if (end - begin <= kLeafSize) {
    nodes_[id].begin = begin;
    nodes_[id].end = end;
    return id;
  }
  int axis = 0;
  (centre_box.hi - centre_box.lo).maxCoeff(&axis);
  const int mid = (begin + end) / 2;
  // Ties broken by index, so the tree does not depend on the standard library's nth_element.
  std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                   [&](int a, int b) {
                     const double ca = centres[a][axis], cb = centres[b][axis];
                     return ca < cb || (ca == cb && a < b);
                   });
  const int left = build(boxes, centres, begin, mid);
  const int right = build(boxes, centres, mid, end);
  nodes_[id].left = left;
  nodes_[id].right = right;
  return id;
}

}  // namespace specquad::spatial
