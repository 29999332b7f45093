#include "specquad/report/snap_to_curves.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "specquad/spatial/aabb_tree.hpp"
#include "specquad/spatial/closest_point.hpp"

namespace specquad::report {

using spatial::AabbTree;
using spatial::Box;
using spatial::squared_distance_to_segment;

Eigen::VectorXi snap_corners(const Eigen::MatrixXd& V, const Eigen::MatrixXd& input_V,
                             const Eigen::VectorXi& input_corners) {
  std::vector<int> out;
  if (V.rows() == 0) return Eigen::VectorXi(0);
  for (Eigen::Index k = 0; k < input_corners.size(); ++k) {
    Eigen::Index best = 0;
    (V.rowwise() - input_V.row(input_corners[k])).rowwise().squaredNorm().minCoeff(&best);
    out.push_back(static_cast<int>(best));
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return Eigen::Map<Eigen::VectorXi>(out.data(), static_cast<Eigen::Index>(out.size()));
}

Eigen::VectorXi snap_curve_vertices(const Eigen::MatrixXd& V, const EdgeList& edges,
                                    const SurfaceReference& input, double tolerance) {
  Eigen::VectorXi curve = Eigen::VectorXi::Constant(V.rows(), -1);
  if (edges.edges.empty() || input.curve_edges.rows() == 0) return curve;
  double mean = 0;
  for (const auto& e : edges.edges) mean += (V.row(e[0]) - V.row(e[1])).norm();
  const double limit = tolerance * mean / static_cast<double>(edges.edges.size());
  std::vector<Box> boxes(input.curve_edges.rows());
  for (Eigen::Index c = 0; c < input.curve_edges.rows(); ++c)
    for (int k = 0; k < 2; ++k)
      boxes[c].extend(input.V.row(input.curve_edges(c, k)).transpose().eval());
  const AabbTree tree(boxes);
  auto d2 = [&](int c, const Eigen::Vector3d& q) {
    return squared_distance_to_segment(q, input.V.row(input.curve_edges(c, 0)).transpose(),
                                       input.V.row(input.curve_edges(c, 1)).transpose());
  };
  int hint = -1;
  for (Eigen::Index v = 0; v < V.rows(); ++v) {
    const auto [c, dist2] = tree.nearest(V.row(v).transpose(), d2, hint);
    hint = c;
    if (c >= 0 && std::sqrt(dist2) <= limit) curve[v] = input.curve_edge_curve[c];
  }
  return curve;
}

}  // namespace specquad::report
