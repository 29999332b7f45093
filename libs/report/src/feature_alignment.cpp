#include "specquad/report/feature_alignment.hpp"

#include <cmath>
#include <limits>

#include "specquad/spatial/aabb_tree.hpp"
#include "specquad/spatial/closest_point.hpp"

namespace specquad::report {

using spatial::AabbTree;
using spatial::Box;
using spatial::squared_distance_to_segment;
namespace {

struct Lengths {
  double aligned = 0, total = 0;
  double fraction() const {
    return total > 0 ? aligned / total : std::numeric_limits<double>::quiet_NaN();
  }
};

std::vector<Box> segment_boxes(const Eigen::MatrixXd& V, const EdgeList& edges) {
  std::vector<Box> boxes(edges.edges.size());
  for (std::size_t e = 0; e < boxes.size(); ++e)
    for (int v : edges.edges[e]) boxes[e].extend(V.row(v).transpose().eval());
  return boxes;
}

}  // namespace

AlignmentFigures feature_alignment(const Eigen::MatrixXd& V, const EdgeList& edges,
                                   const SurfaceReference& input, int samples_per_edge,
                                   double tolerance) {
  const AabbTree tree(segment_boxes(V, edges));
  auto seg_d2 = [&](int e, const Eigen::Vector3d& q) {
    return squared_distance_to_segment(q, V.row(edges.edges[e][0]).transpose(),
                                       V.row(edges.edges[e][1]).transpose());
  };
  Lengths boundary, feature;
  int hint = -1;
  const int n = std::max(1, samples_per_edge);
  for (Eigen::Index ce = 0; ce < input.curve_edges.rows(); ++ce) {
    const Eigen::Vector3d a = input.V.row(input.curve_edges(ce, 0));
    const Eigen::Vector3d b = input.V.row(input.curve_edges(ce, 1));
    const double piece = (b - a).norm() / n;
    const auto kind = input.curve_kind[input.curve_edge_curve[ce]];
    Lengths& acc = kind == quadmesh::CurveKind::Feature ? feature : boundary;
    for (int k = 0; k < n; ++k) {
      const Eigen::Vector3d p = a + (k + 0.5) / n * (b - a);
      const auto [e, d2] = tree.nearest(p, seg_d2, hint);
      acc.total += piece;
      if (e < 0) continue;
      hint = e;
      const double len = (V.row(edges.edges[e][0]) - V.row(edges.edges[e][1])).norm();
      if (std::sqrt(d2) <= tolerance * len) acc.aligned += piece;
    }
  }
  AlignmentFigures out;
  out.fraction_boundary = boundary.fraction();
  out.fraction_feature = feature.fraction();
  out.fraction =
      Lengths{boundary.aligned + feature.aligned, boundary.total + feature.total}.fraction();
  out.length_boundary = boundary.total;
  out.length_feature = feature.total;
  return out;
}

}  // namespace specquad::report
