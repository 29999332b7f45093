#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "specquad/features/feature_graph.hpp"
#include "specquad/features/prune_features.hpp"
#include "specquad/features/thin_corners.hpp"

using namespace specquad::features;

namespace {

/// A closed polyline with vertices `points` (in order) as one boundary loop, no faces.
struct Loop {
  Eigen::MatrixXd V;
  Eigen::MatrixXi F = Eigen::MatrixXi(0, 3);
  Eigen::MatrixXi edges;
  std::vector<CurveKind> kinds;
  explicit Loop(const std::vector<Eigen::Vector3d>& points) {
    const int n = static_cast<int>(points.size());
    V.resize(n, 3);
    edges.resize(n, 2);
    for (int i = 0; i < n; ++i) {
      V.row(i) = points[i].transpose();
      edges.row(i) << i, (i + 1) % n;
    }
    kinds.assign(n, CurveKind::Boundary);
  }
};

/// The unit square's boundary, 40 edges a side (0.025 long), every vertex but the square's
/// corners pushed alternately 0.01 in and out: measured per edge the curve turns by 77 degrees
/// at every vertex.
std::vector<Eigen::Vector3d> zigzag_square() {
  std::vector<Eigen::Vector3d> p;
  const Eigen::Vector3d corner[4] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  for (int side = 0; side < 4; ++side) {
    const Eigen::Vector3d a = corner[side], b = corner[(side + 1) % 4];
    const Eigen::Vector3d normal = Eigen::Vector3d(-(b - a).y(), (b - a).x(), 0.0);
    for (int k = 0; k < 40; ++k)
      p.push_back(a + (b - a) * (k / 40.0) + (k == 0 ? 0.0 : (k % 2 ? 0.01 : -0.01)) * normal);
  }
  return p;
}

}  // namespace

TEST_CASE("a zigzag boundary keeps only the corners that turn over the window", "[features]") {
  const Loop loop(zigzag_square());
  const FeatureGraph raw = build_feature_graph(loop.V, loop.F, loop.edges, loop.kinds, {}, 40.0);
  REQUIRE(raw.corners.size() == 160);  // every vertex, by its per-edge turning
  CornerThinningReport report;
  const Eigen::VectorXd window = Eigen::VectorXd::Constant(loop.V.rows(), 0.1);
  const FeatureGraph thin = thin_corners(loop.V, loop.F, raw, window, 40.0, &report);
  CHECK(report.n_candidates == 160);
  CHECK(report.n_removed == 156);
  REQUIRE(thin.corners.size() == 4);
  CHECK(thin.n_curves() == 4);
  for (int v : thin.corners) {  // each within one edge of a corner of the square
    const double x = loop.V(v, 0), y = loop.V(v, 1);
    CHECK(std::min(std::abs(x), std::abs(1 - x)) < 0.03);
    CHECK(std::min(std::abs(y), std::abs(1 - y)) < 0.03);
  }
  // A rebuild that passes the dropped corners as smooth vertices does not bring them back.
  const FeatureGraph again = build_feature_graph(loop.V, loop.F, thin.curve_edges, thin.edge_kind,
                                                 {}, 40.0, report.removed);
  CHECK(again.corners == thin.corners);
}

TEST_CASE("a window shorter than the edges keeps every angle corner", "[features]") {
  const Loop loop(zigzag_square());
  const FeatureGraph raw = build_feature_graph(loop.V, loop.F, loop.edges, loop.kinds, {}, 40.0);
  CornerThinningReport report;
  const Eigen::VectorXd window = Eigen::VectorXd::Constant(loop.V.rows(), 1e-6);
  const FeatureGraph thin = thin_corners(loop.V, loop.F, raw, window, 40.0, &report);
  CHECK(report.n_removed == 0);
  CHECK(thin.corners == raw.corners);
}

TEST_CASE("junctions stay corners, and the sharpest of two close angle corners wins",
          "[features]") {
  // A straight boundary line along x (0.1 edges) from 0 to 2, and a feature polyline that
  // leaves it at x = 1 (a junction) and bends by 60 degrees at 0.3 and by 90 degrees at 0.35.
  std::vector<Eigen::Vector3d> p;
  for (int i = 0; i <= 20; ++i) p.emplace_back(0.1 * i, 0.0, 0.0);
  const auto polar = [](double degrees) {
    const double a = degrees * M_PI / 180.0;
    return Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
  };
  Eigen::Vector3d q = p[10];
  std::vector<int> chain{10};
  for (int k = 0; k < 3; ++k) p.push_back(q += 0.1 * polar(90)), chain.push_back(int(p.size()) - 1);
  p.push_back(q += 0.05 * polar(30)), chain.push_back(int(p.size()) - 1);  // turned by 60
  for (int k = 0; k < 3; ++k)
    p.push_back(q += 0.1 * polar(-60)), chain.push_back(int(p.size()) - 1);  // turned by 90
  Eigen::MatrixXd V(static_cast<int>(p.size()), 3);
  for (int i = 0; i < V.rows(); ++i) V.row(i) = p[i].transpose();
  Eigen::MatrixXi edges(20 + static_cast<int>(chain.size()) - 1, 2);
  std::vector<CurveKind> kinds;
  for (int i = 0; i < 20; ++i) edges.row(i) << i, i + 1, kinds.push_back(CurveKind::Boundary);
  for (std::size_t k = 1; k < chain.size(); ++k)
    edges.row(19 + static_cast<int>(k)) << chain[k - 1], chain[k],
        kinds.push_back(CurveKind::Feature);
  const Eigen::MatrixXi F(0, 3);
  const FeatureGraph raw = build_feature_graph(V, F, edges, kinds, {}, 40.0);
  const int bend60 = chain[3], bend90 = chain[4];
  REQUIRE(raw.vertex_tag[bend60] == static_cast<std::uint8_t>(VertexTag::Corner));
  REQUIRE(raw.vertex_tag[bend90] == static_cast<std::uint8_t>(VertexTag::Corner));
  const Eigen::VectorXd window = Eigen::VectorXd::Constant(V.rows(), 0.08);
  const FeatureGraph thin = thin_corners(V, F, raw, window, 40.0);
  CHECK(thin.vertex_tag[10] == static_cast<std::uint8_t>(VertexTag::Corner));  // junction
  CHECK(thin.vertex_tag[bend90] == static_cast<std::uint8_t>(VertexTag::Corner));
  CHECK(thin.vertex_tag[bend60] != static_cast<std::uint8_t>(VertexTag::Corner));
}

TEST_CASE("a closed feature loop shorter than the threshold is pruned", "[features]") {
  // A boundary line (never pruned) and a small triangle of feature edges hanging off its
  // vertex 10; with the triangle's two other vertices smooth it is one closed curve, 0.3 long.
  std::vector<Eigen::Vector3d> p;
  for (int i = 0; i <= 20; ++i) p.emplace_back(0.1 * i, 0.0, 0.0);
  p.emplace_back(1.05, 0.0866, 0.0);
  p.emplace_back(0.95, 0.0866, 0.0);
  Eigen::MatrixXd V(static_cast<int>(p.size()), 3);
  for (int i = 0; i < V.rows(); ++i) V.row(i) = p[i].transpose();
  Eigen::MatrixXi edges(23, 2);
  std::vector<CurveKind> kinds;
  for (int i = 0; i < 20; ++i) edges.row(i) << i, i + 1, kinds.push_back(CurveKind::Boundary);
  edges.row(20) << 10, 21;
  edges.row(21) << 21, 22;
  edges.row(22) << 22, 10;
  kinds.insert(kinds.end(), 3, CurveKind::Feature);
  const Eigen::MatrixXi F(0, 3);
  const std::vector<int> smooth{21, 22};
  const FeatureGraph g = build_feature_graph(V, F, edges, kinds, {}, 40.0, smooth);
  REQUIRE(g.n_curves() == 3);  // the line's two halves and the loop
  PruneReport report;
  const Eigen::VectorXd min_length = Eigen::VectorXd::Constant(V.rows(), 0.35);
  const FeatureGraph out = prune_short_features(V, F, g, min_length, {}, 40.0, &report, smooth);
  CHECK(report.n_curves_removed == 1);
  CHECK(report.length_removed == Approx(0.3).epsilon(1e-3));
  CHECK(out.n_feature_edges() == 0);
}
