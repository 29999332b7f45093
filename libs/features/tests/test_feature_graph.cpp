// Feature curves on the planar examples and procedural meshes; user feature edges and the
// feature-edge file reader.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <queue>
#include <set>
#include <vector>

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include "load_off.hpp"
#include "specquad/core/errors.hpp"
#include "specquad/features/feature_graph.hpp"
#include "specquad/mesh/edge_topology.hpp"
#include "specquad/testing/testing.hpp"

using namespace specquad::features;
using specquad::InvalidInput;
using test_support::load_example;

namespace {

/// An n x n grid of the unit square [0,1]^2 (z = 0), two CCW triangles per cell.
test_support::OffMesh grid(int n) {
  test_support::OffMesh m;
  m.V.resize((n + 1) * (n + 1), 3);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.V.row(j * (n + 1) + i) << double(i) / n, double(j) / n, 0.0;
  m.F.resize(2 * n * n, 3);
  for (int j = 0, f = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      m.F.row(f++) << a, b, d;
      m.F.row(f++) << a, d, c;
    }
  return m;
}

/// The vertex nearest to p.
int nearest_vertex(const Eigen::MatrixXd& V, const Eigen::RowVector3d& p) {
  Eigen::Index best = 0;
  (V.rowwise() - p).rowwise().squaredNorm().minCoeff(&best);
  return static_cast<int>(best);
}

/// Shortest edge path from a to b (Dijkstra on edge lengths), as a vertex list.
std::vector<int> edge_path(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, int a, int b) {
  const auto topo = specquad::mesh::edge_topology(F, static_cast<int>(V.rows()));
  std::vector<std::vector<int>> adj(V.rows());
  for (int e = 0; e < topo.E.rows(); ++e) {
    adj[topo.E(e, 0)].push_back(topo.E(e, 1));
    adj[topo.E(e, 1)].push_back(topo.E(e, 0));
  }
  std::vector<double> dist(V.rows(), 1e300);
  std::vector<int> prev(V.rows(), -1);
  std::priority_queue<std::pair<double, int>, std::vector<std::pair<double, int>>, std::greater<>>
      q;
  dist[a] = 0;
  q.push({0, a});
  while (!q.empty()) {
    auto [d, v] = q.top();
    q.pop();
    if (d > dist[v]) continue;
    for (int w : adj[v]) {
      const double nd = d + (V.row(v) - V.row(w)).norm();
      if (nd < dist[w]) dist[w] = nd, prev[w] = v, q.push({nd, w});
    }
  }
  std::vector<int> path{b};
  while (path.back() != a) path.push_back(prev[path.back()]);
  std::reverse(path.begin(), path.end());
  return path;
}

double turning_deg(const Eigen::MatrixXd& V, int p, int v, int n) {
  const Eigen::Vector3d a = V.row(v) - V.row(p), b = V.row(n) - V.row(v);
  return std::atan2(a.cross(b).norm(), a.dot(b)) * 180 / std::numbers::pi;
}

/// Checks the structural promises of a FeatureGraph against its own curve edges.
void check_graph_consistency(const FeatureGraph& g) {
  std::vector<int> uses(g.curve_edges.rows(), 0);
  for (int c = 0; c < g.n_curves(); ++c) {
    const auto& chain = g.curves[c];
    REQUIRE(chain.size() >= 2);
    for (std::size_t k = 1; k < chain.size(); ++k) {
      int row = -1;
      for (int i = 0; i < g.curve_edges.rows(); ++i)
        if (g.curve_edges(i, 0) == std::min(chain[k - 1], chain[k]) &&
            g.curve_edges(i, 1) == std::max(chain[k - 1], chain[k]))
          row = i;
      REQUIRE(row >= 0);
      CHECK(g.edge_curve(row) == c);
      ++uses[row];
      if (k + 1 < chain.size()) CHECK(g.vertex_tag[chain[k]] != std::uint8_t(VertexTag::Corner));
    }
  }
  for (int u : uses) CHECK(u == 1);  // every curve edge in exactly one curve, once
}

}  // namespace

TEST_CASE("square: one boundary loop split into 4 curves at the 4 corners", "[features]") {
  const auto m = load_example("square", false);
  FeatureReport report;
  const FeatureGraph g = detect_features(m.V, m.F, FeatureOptions{}, &report);
  CHECK(g.n_boundary_loops == 1);
  CHECK(g.n_curves() == 4);
  REQUIRE(g.corners.size() == 4);
  CHECK(g.n_feature_edges() == 0);
  CHECK(report.n_sharp_edges == 0);
  for (int c : g.corners) {  // the corners are the square's corners (+-1, +-1)
    CHECK(std::abs(std::abs(m.V(c, 0)) - 1) < 1e-12);
    CHECK(std::abs(std::abs(m.V(c, 1)) - 1) < 1e-12);
  }
  for (int c = 0; c < 4; ++c) {
    CHECK(g.curve_kind[c] == CurveKind::Boundary);
    CHECK(g.curves[c].front() != g.curves[c].back());
  }
  // Boundary vertices (|x| = 1 or |y| = 1) are tagged Boundary or Corner, all others Interior.
  for (int v = 0; v < m.V.rows(); ++v) {
    const bool on_boundary =
        std::abs(std::abs(m.V(v, 0)) - 1) < 1e-12 || std::abs(std::abs(m.V(v, 1)) - 1) < 1e-12;
    const auto tag = VertexTag(g.vertex_tag[v]);
    CHECK((on_boundary ? tag != VertexTag::Interior : tag == VertexTag::Interior));
    if (tag == VertexTag::Boundary) CHECK(g.vertex_curve(v) >= 0);
  }
  check_graph_consistency(g);
}

TEST_CASE("star: one boundary loop, 10 corners (5 tips, 5 concave), 10 curves", "[features]") {
  const auto m = load_example("star", false);
  const FeatureGraph g = detect_features(m.V, m.F, FeatureOptions{});
  CHECK(g.n_boundary_loops == 1);
  CHECK(g.n_curves() == 10);
  REQUIRE(g.corners.size() == 10);
  int tips = 0, inner = 0;  // radii 1 and 0.381966
  for (int c : g.corners) {
    const double radius = m.V.row(c).norm();
    tips += std::abs(radius - 1.0) < 1e-6;
    inner += std::abs(radius - 0.381966) < 1e-5;
  }
  CHECK(tips == 5);
  CHECK(inner == 5);
  check_graph_consistency(g);
}

TEST_CASE("closed corner-free loops start at their smallest vertex; forced corners split",
          "[features]") {
  const auto m = grid(4);
  const auto topo = specquad::mesh::edge_topology(m.F, static_cast<int>(m.V.rows()));
  std::vector<int> rows;
  for (int e = 0; e < topo.E.rows(); ++e)
    if (topo.is_boundary(e)) rows.push_back(e);
  Eigen::MatrixXi edges(rows.size(), 2);
  for (std::size_t i = 0; i < rows.size(); ++i) edges.row(i) = topo.E.row(rows[i]);
  const std::vector<CurveKind> kinds(rows.size(), CurveKind::Boundary);

  // Corner angle 100 > 90: the grid's corners do not count, one closed curve remains.
  const FeatureGraph loop = build_feature_graph(m.V, m.F, edges, kinds, {}, 100.0);
  REQUIRE(loop.n_curves() == 1);
  CHECK(loop.corners.empty());
  const auto& chain = loop.curves[0];
  CHECK(chain.size() == rows.size() + 1);
  CHECK(chain.front() == 0);
  CHECK(chain.back() == 0);
  CHECK(chain[1] == 1);  // toward the smaller neighbour (1 rather than 5)

  // The default 40 degrees: 4 corners, 4 curves; plus a forced corner in the middle of a side.
  const FeatureGraph four = build_feature_graph(m.V, m.F, edges, kinds, {}, 40.0);
  CHECK(four.corners == std::vector<int>{0, 4, 20, 24});
  CHECK(four.n_curves() == 4);
  const FeatureGraph five = build_feature_graph(m.V, m.F, edges, kinds, {2}, 40.0);
  CHECK(five.n_curves() == 5);
  CHECK(five.vertex_tag[2] == std::uint8_t(VertexTag::Corner));
  // Curve ids ordered by their smallest edge row; chains start at their smaller end.
  for (int c = 0; c + 1 < five.n_curves(); ++c) {
    int min_row_c = 1 << 30, min_row_d = 1 << 30;
    for (int i = 0; i < five.curve_edges.rows(); ++i) {
      if (five.edge_curve(i) == c) min_row_c = std::min(min_row_c, i);
      if (five.edge_curve(i) == c + 1) min_row_d = std::min(min_row_d, i);
    }
    CHECK(min_row_c < min_row_d);
  }
  for (const auto& c : five.curves) CHECK(c.front() < c.back());
  check_graph_consistency(five);
}

TEST_CASE("a user feature file with a polyline on the square adds its feature curves",
          "[features]") {
  const auto m = load_example("square", false);
  const int a = nearest_vertex(m.V, {-1, -1, 0}), b = nearest_vertex(m.V, {1, 1, 0});
  const std::vector<int> path = edge_path(m.V, m.F, a, b);
  REQUIRE(path.size() > 50);

  // Written as a user feature file, with a duplicate (reversed) edge that must be merged.
  std::string text = "# diagonal polyline\n";
  for (std::size_t k = 1; k < path.size(); ++k)
    text += std::to_string(path[k - 1]) + " " + std::to_string(path[k]) + "\n";
  text += std::to_string(path[1]) + " " + std::to_string(path[0]) + "\n";
  specquad::testing::ScratchDir dir("features-user");
  specquad::testing::write_text(dir / "diagonal.txt", text);
  FeatureOptions options;
  options.user_edges = read_feature_edges((dir / "diagonal.txt").string(), int(m.V.rows()));
  REQUIRE(options.user_edges.size() == path.size());
  FeatureReport report;
  const FeatureGraph g = detect_features(m.V, m.F, options, &report);

  // Expected from the path's own geometry: its interior vertices that turn by more than the
  // corner angle become corners and split the diagonal into more curves.
  int turning_corners = 0;
  for (std::size_t k = 1; k + 1 < path.size(); ++k)
    turning_corners += turning_deg(m.V, path[k - 1], path[k], path[k + 1]) > 40.0;
  INFO("diagonal: " << path.size() - 1 << " edges, " << turning_corners << " turning corners");
  CHECK(report.n_user_edges == int(path.size()) - 1);
  CHECK(g.n_feature_edges() == int(path.size()) - 1);
  CHECK(g.corners.size() == 4u + turning_corners);
  CHECK(g.n_curves() == 4 + 1 + turning_corners);
  int feature_curves = 0;
  for (auto k : g.curve_kind) feature_curves += k == CurveKind::Feature;
  CHECK(feature_curves == 1 + turning_corners);
  CHECK(g.vertex_tag[path[path.size() / 2]] != std::uint8_t(VertexTag::Interior));
  check_graph_consistency(g);
}

TEST_CASE("user edges that are not mesh edges are rejected, naming them", "[features]") {
  const auto m = load_example("square", false);
  const int a = nearest_vertex(m.V, {-1, -1, 0}), b = nearest_vertex(m.V, {1, 1, 0});
  FeatureOptions options;
  options.user_edges = {{a, b}};
  const std::string pair = "(" + std::to_string(a) + ", " + std::to_string(b) + ")";
  CHECK_THROWS_WITH(detect_features(m.V, m.F, options),
                    Catch::Contains("not edges of the mesh") && Catch::Contains(pair));
  options.user_edges = {{0, int(m.V.rows())}};
  CHECK_THROWS_AS(detect_features(m.V, m.F, options), InvalidInput);
}

TEST_CASE("a user edge on the boundary stays a boundary edge", "[features]") {
  const auto m = grid(3);
  FeatureOptions options;
  options.user_edges = {{0, 1}};
  FeatureReport report;
  const FeatureGraph g = detect_features(m.V, m.F, options, &report);
  CHECK(report.n_user_edges == 1);
  CHECK(g.n_feature_edges() == 0);
  CHECK(g.n_curves() == 4);
}

TEST_CASE("tiny isolated sharp fragments are removed and counted", "[features]") {
  // A flat grid with one vertex lifted: the edges around it are sharp, forming a closed fragment
  // of 6 edges (its link) plus the 6 spokes; total length ~ 12 * 0.1 = 1.2 in grid units.
  auto m = grid(10);
  m.V(5 * 11 + 5, 2) = 0.1;
  FeatureOptions options;
  options.feature_angle_deg = 10;
  options.min_fragment_length = 10.0;
  FeatureReport report;
  const FeatureGraph dropped = detect_features(m.V, m.F, options, &report);
  CHECK(report.n_sharp_edges > 0);
  CHECK(report.n_fragments_removed == 1);
  CHECK(report.n_fragment_edges_removed == report.n_sharp_edges);
  CHECK(dropped.n_feature_edges() == 0);
  CHECK(dropped.n_curves() == 4);

  options.min_fragment_length = 0.01;
  const FeatureGraph kept = detect_features(m.V, m.F, options, &report);
  CHECK(report.n_fragments_removed == 0);
  CHECK(kept.n_feature_edges() == report.n_sharp_edges);
}

TEST_CASE("read_feature_edges parses pairs, comments and blank lines", "[features]") {
  specquad::testing::ScratchDir dir("features-read");
  const auto file = (dir / "edges.txt").string();
  specquad::testing::write_text(file, "# user features\n0 1\n\n  2\t3   # a comment\n4 5\n");
  const auto edges = read_feature_edges(file, 6);
  REQUIRE(edges.size() == 3);
  CHECK(edges[1] == std::array<int, 2>{2, 3});

  auto rejects = [&](const std::string& text, const std::string& message) {
    specquad::testing::write_text(file, text);
    CHECK_THROWS_WITH(read_feature_edges(file, 6), Catch::Contains(message));
  };
  rejects("0 1\n1 2\n3\n", file + ":3: expected two vertex indices");
  rejects("0 1\n1 x\n", file + ":2: 'x' is not an integer");
  rejects("0 1.5\n", file + ":1: '1.5' is not an integer");
  rejects("0 6\n", file + ":1: vertex index 6 is outside [0, 6)");
  rejects("-1 2\n", file + ":1: vertex index -1");
  rejects("2 2\n", file + ":1: edge (2, 2) joins a vertex to itself");
  rejects("0 1 2\n", file + ":1: expected two vertex indices \"i j\", found 3 fields");
  rejects("# nothing\n\n", "lists no edges");
  CHECK_THROWS_WITH(read_feature_edges((dir / "missing.txt").string(), 6),
                    Catch::Contains("cannot open"));
}
