#include <catch2/catch.hpp>

#include "specquad/features/feature_graph.hpp"
#include "specquad/features/prune_features.hpp"
#include "specquad/testing/planar_grid.hpp"

using namespace specquad::features;

namespace {

/// A 20 x 20 grid on [-1,1]^2 (edge 0.1) with its boundary, and interior feature edges along
/// grid lines: a long line y = 0 from x = -0.8 to 0.8 (16 edges) with a branch going up from x = 0
/// for `branch` edges, and an isolated segment of `island` edges along y = 0.6.
struct Scene {
  specquad::test::PlanarGrid g = specquad::test::planar_grid(20, 0.0);
  Eigen::MatrixXi edges;
  std::vector<CurveKind> kinds;
  FeatureGraph graph;
  Scene(int branch, int island) {
    Eigen::MatrixXi boundary;
    std::vector<int> corners;
    specquad::test::grid_curves(g, boundary, corners);
    std::vector<std::array<int, 2>> feature;
    for (int i = 2; i < 18; ++i) feature.push_back({g.index(i, 10), g.index(i + 1, 10)});
    for (int j = 10; j < 10 + branch; ++j) feature.push_back({g.index(10, j), g.index(10, j + 1)});
    for (int i = 4; i < 4 + island; ++i) feature.push_back({g.index(i, 16), g.index(i + 1, 16)});
    edges.resize(boundary.rows() + static_cast<int>(feature.size()), 2);
    edges.topRows(boundary.rows()) = boundary;
    kinds.assign(boundary.rows(), CurveKind::Boundary);
    for (std::size_t k = 0; k < feature.size(); ++k) {
      edges.row(boundary.rows() + static_cast<int>(k)) << feature[k][0], feature[k][1];
      kinds.push_back(CurveKind::Feature);
    }
    graph = build_feature_graph(g.V, g.F, edges, kinds, {}, 40.0);
  }
  double feature_length(const FeatureGraph& h) const {
    double length = 0;
    for (Eigen::Index k = 0; k < h.curve_edges.rows(); ++k)
      if (h.edge_kind[k] == CurveKind::Feature)
        length += (g.V.row(h.curve_edges(k, 0)) - g.V.row(h.curve_edges(k, 1))).norm();
    return length;
  }
};

}  // namespace

TEST_CASE("a dangling branch and an island shorter than the threshold go, the rest stays",
          "[features]") {
  Scene s(2, 2);  // branch 0.2 long, island 0.2 long; threshold 0.35
  const Eigen::VectorXd min_length = Eigen::VectorXd::Constant(s.g.V.rows(), 0.35);
  PruneReport report;
  const FeatureGraph out =
      prune_short_features(s.g.V, s.g.F, s.graph, min_length, {}, 40.0, &report);
  CHECK(report.n_curves_removed == 2);
  CHECK(report.n_edges_removed == 4);
  CHECK(report.length_removed == Approx(0.4));
  CHECK(s.feature_length(out) == Approx(1.6));  // the line y = 0, now one curve
  CHECK(out.n_boundary_loops == 1);
  // The branch's foot is no longer a junction: the line is a single curve again.
  int feature_curves = 0;
  for (int c = 0; c < out.n_curves(); ++c)
    feature_curves += out.curve_kind[c] == CurveKind::Feature;
  CHECK(feature_curves == 1);
}

TEST_CASE("long branches, protected edges and a zero threshold are kept", "[features]") {
  Scene s(5, 2);  // branch 0.5 long
  const Eigen::VectorXd min_length = Eigen::VectorXd::Constant(s.g.V.rows(), 0.35);
  PruneReport report;
  const std::vector<std::array<int, 2>> user = {{s.g.index(4, 16), s.g.index(5, 16)}};
  const FeatureGraph out =
      prune_short_features(s.g.V, s.g.F, s.graph, min_length, user, 40.0, &report);
  CHECK(report.n_curves_removed == 0);
  CHECK(s.feature_length(out) == Approx(s.feature_length(s.graph)));
  const FeatureGraph none = prune_short_features(
      s.g.V, s.g.F, s.graph, Eigen::VectorXd::Zero(s.g.V.rows()), {}, 40.0, &report);
  CHECK(report.n_curves_removed == 0);
  CHECK(none.curve_edges == s.graph.curve_edges);
}

TEST_CASE("removing a branch can leave a new short dangling curve, which goes next", "[features]") {
  // Threshold 1.7: the branch (0.2) goes first; then the whole line (1.6) is an isolated group
  // shorter than the threshold and goes too; the boundary stays.
  Scene s(2, 0);
  const Eigen::VectorXd min_length = Eigen::VectorXd::Constant(s.g.V.rows(), 1.7);
  PruneReport report;
  const FeatureGraph out =
      prune_short_features(s.g.V, s.g.F, s.graph, min_length, {}, 40.0, &report);
  CHECK(s.feature_length(out) == 0.0);
  CHECK(report.length_removed == Approx(1.8));
  CHECK(out.n_boundary_loops == 1);
}

namespace {

/// The 20 x 20 grid (edge 0.1) with its boundary and the given feature edges (vertex pairs);
/// angle corners above `corner_angle_deg`.
FeatureGraph grid_with_features(const specquad::test::PlanarGrid& g,
                                const std::vector<std::array<int, 2>>& feature,
                                double corner_angle_deg = 40.0) {
  Eigen::MatrixXi boundary;
  std::vector<int> corners;
  specquad::test::grid_curves(g, boundary, corners);
  Eigen::MatrixXi edges(boundary.rows() + static_cast<int>(feature.size()), 2);
  edges.topRows(boundary.rows()) = boundary;
  std::vector<CurveKind> kinds(boundary.rows(), CurveKind::Boundary);
  for (std::size_t k = 0; k < feature.size(); ++k) {
    edges.row(boundary.rows() + static_cast<int>(k)) << feature[k][0], feature[k][1];
    kinds.push_back(CurveKind::Feature);
  }
  return build_feature_graph(g.V, g.F, edges, kinds, {}, corner_angle_deg);
}

/// The grid with feature lines along the grid rows `rows` (y index j), each from x index i0 to i1.
FeatureGraph grid_with_rows(const specquad::test::PlanarGrid& g, const std::vector<int>& rows,
                            int i0, int i1) {
  std::vector<std::array<int, 2>> feature;
  for (int j : rows)
    for (int i = i0; i < i1; ++i) feature.push_back({g.index(i, j), g.index(i + 1, j)});
  return grid_with_features(g, feature);
}

int feature_edges(const FeatureGraph& h) {
  int n = 0;
  for (Eigen::Index k = 0; k < h.curve_edges.rows(); ++k) n += h.edge_kind[k] == CurveKind::Feature;
  return n;
}

}  // namespace

TEST_CASE("a crease one row from the boundary, along its whole length, goes", "[features]") {
  // The row y = -0.9 from boundary to boundary: every point 0.1 from the boundary edge y = -1.
  const auto g = specquad::test::planar_grid(20, 0.0);
  const FeatureGraph graph = grid_with_rows(g, {1}, 0, 20);
  REQUIRE(feature_edges(graph) == 20);
  PruneReport report;
  const FeatureGraph out = prune_close_features(
      g.V, g.F, graph, Eigen::VectorXd::Constant(g.V.rows(), 0.15), {}, 40.0, &report);
  CHECK(report.n_curves_removed == 1);
  CHECK(report.n_edges_removed == 20);
  CHECK(report.length_removed == Approx(2.0));
  CHECK(feature_edges(out) == 0);
  CHECK(out.n_boundary_loops == 1);
  CHECK(out.corners.size() == 4);  // the crease's feet on the boundary are no longer junctions
  // Farther than the separation (0.05 < 0.1): kept.
  const FeatureGraph kept = prune_close_features(
      g.V, g.F, graph, Eigen::VectorXd::Constant(g.V.rows(), 0.05), {}, 40.0, &report);
  CHECK(report.n_curves_removed == 0);
  CHECK(kept.curve_edges == graph.curve_edges);
}

TEST_CASE("a curve close to others only in part, or protected, stays", "[features]") {
  const auto g = specquad::test::planar_grid(20, 0.0);
  // The middle row meets the boundary at its ends but is 1.0 from it in the middle.
  const FeatureGraph middle = grid_with_rows(g, {10}, 0, 20);
  PruneReport report;
  prune_close_features(g.V, g.F, middle, Eigen::VectorXd::Constant(g.V.rows(), 0.3), {}, 40.0,
                       &report);
  CHECK(report.n_curves_removed == 0);
  // A user edge protects the crease beside the boundary.
  const FeatureGraph close = grid_with_rows(g, {1}, 0, 20);
  const std::vector<std::array<int, 2>> user = {{g.index(5, 1), g.index(6, 1)}};
  prune_close_features(g.V, g.F, close, Eigen::VectorXd::Constant(g.V.rows(), 0.15), user, 40.0,
                       &report);
  CHECK(report.n_curves_removed == 0);
}

TEST_CASE("of two creases shadowing each other, one stays", "[features]") {
  // Rows y = 0 and y = 0.1 from x = -0.8 to 0.8: each within 0.1 of the other.
  const auto g = specquad::test::planar_grid(20, 0.0);
  const FeatureGraph graph = grid_with_rows(g, {10, 11}, 2, 18);
  REQUIRE(feature_edges(graph) == 32);
  PruneReport report;
  const FeatureGraph out = prune_close_features(
      g.V, g.F, graph, Eigen::VectorXd::Constant(g.V.rows(), 0.15), {}, 40.0, &report);
  CHECK(report.n_curves_removed == 1);
  CHECK(feature_edges(out) == 16);
  // The same on a second call: the survivor has nothing left close to it.
  prune_close_features(g.V, g.F, out, Eigen::VectorXd::Constant(g.V.rows(), 0.15), {}, 40.0,
                       &report);
  CHECK(report.n_curves_removed == 0);
}

namespace {

/// The row y = 0 (j = 10) from i = 2 to 18, and a bump above it from i = 5 to 8 one row high:
/// together they enclose a lens of three cells (area 0.03) between the straight piece i = 5..8
/// (0.3 long) and the bump (0.5). Corner angle 100 degrees: only the two junctions are corners.
std::vector<std::array<int, 2>> line_with_bump(const specquad::test::PlanarGrid& g) {
  std::vector<std::array<int, 2>> feature;
  for (int i = 2; i < 18; ++i) feature.push_back({g.index(i, 10), g.index(i + 1, 10)});
  feature.push_back({g.index(5, 10), g.index(5, 11)});
  for (int i = 5; i < 8; ++i) feature.push_back({g.index(i, 11), g.index(i + 1, 11)});
  feature.push_back({g.index(8, 11), g.index(8, 10)});
  return feature;
}

int feature_curves(const FeatureGraph& h) {
  int n = 0;
  for (int c = 0; c < h.n_curves(); ++c) n += h.curve_kind[c] == CurveKind::Feature;
  return n;
}

}  // namespace

TEST_CASE("a lens smaller than the threshold loses its shorter side", "[features]") {
  const auto g = specquad::test::planar_grid(20, 0.0);
  const FeatureGraph graph = grid_with_features(g, line_with_bump(g), 100.0);
  REQUIRE(feature_edges(graph) == 21);
  REQUIRE(feature_curves(graph) == 4);
  PruneReport report;
  const FeatureGraph out = prune_small_regions(
      g.V, g.F, graph, Eigen::VectorXd::Constant(g.V.rows(), 0.05), {}, 100.0, &report);
  CHECK(report.n_curves_removed == 1);
  CHECK(report.n_edges_removed == 3);
  CHECK(report.length_removed == Approx(0.3));
  CHECK(feature_edges(out) == 18);
  CHECK(feature_curves(out) == 1);  // the line now runs over the bump, one curve from end to end
  // A threshold below the lens's area keeps everything.
  const FeatureGraph kept = prune_small_regions(
      g.V, g.F, graph, Eigen::VectorXd::Constant(g.V.rows(), 0.02), {}, 100.0, &report);
  CHECK(report.n_curves_removed == 0);
  CHECK(kept.curve_edges == graph.curve_edges);
}

TEST_CASE("a protected side of a small lens stays and the other side goes", "[features]") {
  const auto g = specquad::test::planar_grid(20, 0.0);
  const FeatureGraph graph = grid_with_features(g, line_with_bump(g), 100.0);
  const std::vector<std::array<int, 2>> user = {{g.index(6, 10), g.index(7, 10)}};
  PruneReport report;
  const FeatureGraph out = prune_small_regions(
      g.V, g.F, graph, Eigen::VectorXd::Constant(g.V.rows(), 0.05), user, 100.0, &report);
  CHECK(report.n_curves_removed == 1);
  CHECK(report.length_removed == Approx(0.5));  // the bump
  CHECK(feature_edges(out) == 16);
  // Regions bounded only by the boundary (the whole square here) are never touched.
  const FeatureGraph plain = grid_with_features(g, {});
  prune_small_regions(g.V, g.F, plain, Eigen::VectorXd::Constant(g.V.rows(), 100.0), {}, 40.0,
                      &report);
  CHECK(report.n_curves_removed == 0);
}
