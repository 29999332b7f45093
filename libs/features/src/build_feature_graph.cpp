// Chaining curve edges into curves split at corners (feature_graph.hpp).

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "specquad/core/errors.hpp"
#include "specquad/features/feature_graph.hpp"
#include "specquad/mesh/edge_topology.hpp"

namespace specquad::features {

int FeatureGraph::n_feature_edges() const {
  return static_cast<int>(std::count(edge_kind.begin(), edge_kind.end(), CurveKind::Feature));
}

namespace {

/// One curve edge in canonical form (a < b) with its kind.
struct CurveEdge {
  int a, b;
  CurveKind kind;
};

/// Normalises, sorts and de-duplicates the given edges (Boundary wins over Feature for duplicates).
std::vector<CurveEdge> canonical_edges(const Eigen::MatrixXi& curve_edges,
                                       const std::vector<CurveKind>& edge_kind, int n_vertices) {
  if (static_cast<std::size_t>(curve_edges.rows()) != edge_kind.size() ||
      (curve_edges.rows() > 0 && curve_edges.cols() != 2))
    throw InvalidInput("feature graph: " + std::to_string(curve_edges.rows()) +
                       " curve edges but " + std::to_string(edge_kind.size()) + " edge kinds");
  std::vector<CurveEdge> edges;
  edges.reserve(static_cast<std::size_t>(curve_edges.rows()));
  for (int i = 0; i < curve_edges.rows(); ++i) {
    const int a = curve_edges(i, 0), b = curve_edges(i, 1);
    if (a < 0 || b < 0 || a >= n_vertices || b >= n_vertices || a == b)
      throw InvalidInput("feature graph: curve edge " + std::to_string(i) + " (" +
                         std::to_string(a) + ", " + std::to_string(b) +
                         ") is not an edge between two distinct vertices of the mesh");
    edges.push_back({std::min(a, b), std::max(a, b), edge_kind[i]});
  }
  std::sort(edges.begin(), edges.end(), [](const CurveEdge& x, const CurveEdge& y) {
    return std::tie(x.a, x.b, x.kind) < std::tie(y.a, y.b, y.kind);
  });
  // Boundary (0) sorts before Feature (1), so keeping the first of equal pairs keeps Boundary.
  auto same = [](const CurveEdge& x, const CurveEdge& y) { return x.a == y.a && x.b == y.b; };
  edges.erase(std::unique(edges.begin(), edges.end(), same), edges.end());
  return edges;
}

/// Per-vertex incident curve edges (edge rows), ascending; CSR.
struct Incidence {
  std::vector<int> offsets;
  std::vector<int> rows;
  int degree(int v) const { return offsets[v + 1] - offsets[v]; }
};

Incidence incidence(const std::vector<CurveEdge>& edges, int n_vertices) {
  Incidence inc;
  inc.offsets.assign(static_cast<std::size_t>(n_vertices) + 1, 0);
  for (const CurveEdge& e : edges) {
    ++inc.offsets[e.a + 1];
    ++inc.offsets[e.b + 1];
  }
  for (int v = 0; v < n_vertices; ++v) inc.offsets[v + 1] += inc.offsets[v];
  inc.rows.resize(static_cast<std::size_t>(inc.offsets.back()));
  std::vector<int> fill(inc.offsets.begin(), inc.offsets.end() - 1);
  for (std::size_t i = 0; i < edges.size(); ++i) {
    inc.rows[fill[edges[i].a]++] = static_cast<int>(i);
    inc.rows[fill[edges[i].b]++] = static_cast<int>(i);
  }
  return inc;
}

int other_end(const CurveEdge& e, int v) {
  return e.a == v ? e.b : e.a;
}

/// Turning angle at v between the edge from `prev` into v and the edge from v to `next`, degrees
/// (0 for a straight curve, 180 for a curve that folds back).
double turning_angle_deg(const Eigen::MatrixXd& V, int prev, int v, int next) {
  const Eigen::Vector3d in = V.row(v) - V.row(prev);
  const Eigen::Vector3d out = V.row(next) - V.row(v);
  return std::atan2(in.cross(out).norm(), in.dot(out)) * 180.0 / std::numbers::pi;
}

/// Corner flags: degree != 2, forced, kind changes, or turning by more than the corner angle
/// (except at `smooth_vertices`).
std::vector<char> find_corners(const Eigen::MatrixXd& V, const std::vector<CurveEdge>& edges,
                               const Incidence& inc, const std::vector<int>& forced_corners,
                               double corner_angle_deg, const std::vector<int>& smooth_vertices) {
  const int n = static_cast<int>(V.rows());
  std::vector<char> corner(static_cast<std::size_t>(n), 0);
  std::vector<char> smooth(static_cast<std::size_t>(n), 0);
  for (int v : smooth_vertices)
    if (v >= 0 && v < n) smooth[v] = 1;
  for (int v = 0; v < n; ++v) {
    const int deg = inc.degree(v);
    if (deg == 0) continue;
    if (deg != 2) {
      corner[v] = 1;
      continue;
    }
    const CurveEdge& e0 = edges[inc.rows[inc.offsets[v]]];
    const CurveEdge& e1 = edges[inc.rows[inc.offsets[v] + 1]];
    if (e0.kind != e1.kind ||
        (!smooth[v] &&
         turning_angle_deg(V, other_end(e0, v), v, other_end(e1, v)) > corner_angle_deg))
      corner[v] = 1;
  }
  for (int v : forced_corners) {
    if (v < 0 || v >= n)
      throw InvalidInput("feature graph: forced corner " + std::to_string(v) +
                         " is not a vertex of the mesh");
    if (inc.degree(v) > 0) corner[v] = 1;
  }
  return corner;
}

/// Walks from vertex `v` away along edge row `row` until a corner or `stop_row` is reached;
/// appends the visited vertices (excluding v) and marks the edges.
void walk(const std::vector<CurveEdge>& edges, const Incidence& inc,
          const std::vector<char>& corner, int v, int row, int stop_row,
          std::vector<char>& edge_used, std::vector<int>& chain, std::vector<int>& chain_rows) {
  while (true) {
    edge_used[row] = 1;
    chain_rows.push_back(row);
    const int w = other_end(edges[row], v);
    chain.push_back(w);
    if (corner[w]) return;
    const int r0 = inc.rows[inc.offsets[w]], r1 = inc.rows[inc.offsets[w] + 1];
    const int next = r0 == row ? r1 : r0;
    if (next == stop_row) return;  // closed loop without corners
    v = w;
    row = next;
  }
}

/// Puts a closed corner-free loop (first vertex repeated at the end) into canonical form:
/// starting at its smallest vertex, heading to the smaller of that vertex's two neighbours.
std::vector<int> canonical_loop(std::vector<int> loop) {
  loop.pop_back();
  const auto smallest = std::min_element(loop.begin(), loop.end());
  std::rotate(loop.begin(), smallest, loop.end());
  if (loop.size() > 2 && loop.back() < loop[1]) std::reverse(loop.begin() + 1, loop.end());
  loop.push_back(loop.front());
  return loop;
}

/// Orients an open chain (or a loop through one corner) deterministically: from the smaller end
/// vertex; for equal ends, toward the smaller second vertex.
void orient_chain(std::vector<int>& chain) {
  const bool flip = chain.back() < chain.front() ||
                    (chain.back() == chain.front() && chain[chain.size() - 2] < chain[1]);
  if (flip) std::reverse(chain.begin(), chain.end());
}

/// Fills vertex_tag, vertex_curve and corners of g (its edge_curve must be set).
void tag_vertices(const std::vector<CurveEdge>& edges, const std::vector<char>& corner,
                  FeatureGraph& g) {
  const int n = static_cast<int>(corner.size());
  g.vertex_tag.assign(static_cast<std::size_t>(n), static_cast<std::uint8_t>(VertexTag::Interior));
  g.vertex_curve = Eigen::VectorXi::Constant(n, -1);
  for (std::size_t i = 0; i < edges.size(); ++i)
    for (int v : {edges[i].a, edges[i].b}) {
      const auto t =
          edges[i].kind == CurveKind::Boundary ? VertexTag::Boundary : VertexTag::Feature;
      g.vertex_tag[v] = std::max(g.vertex_tag[v], static_cast<std::uint8_t>(t));
      if (!corner[v]) g.vertex_curve(v) = g.edge_curve(static_cast<Eigen::Index>(i));
    }
  for (int v = 0; v < n; ++v)
    if (corner[v]) {
      g.vertex_tag[v] = static_cast<std::uint8_t>(VertexTag::Corner);
      g.corners.push_back(v);
    }
}

}  // namespace

FeatureGraph build_feature_graph(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                                 const Eigen::MatrixXi& curve_edges,
                                 const std::vector<CurveKind>& edge_kind,
                                 const std::vector<int>& forced_corners, double corner_angle_deg,
                                 const std::vector<int>& smooth_vertices) {
  const int n = static_cast<int>(V.rows());
  const std::vector<CurveEdge> edges = canonical_edges(curve_edges, edge_kind, n);
  const Incidence inc = incidence(edges, n);
  const std::vector<char> corner =
      find_corners(V, edges, inc, forced_corners, corner_angle_deg, smooth_vertices);

  FeatureGraph g;
  const int n_edges = static_cast<int>(edges.size());
  g.curve_edges.resize(n_edges, 2);
  g.edge_kind.resize(static_cast<std::size_t>(n_edges));
  g.edge_curve = Eigen::VectorXi::Constant(n_edges, -1);
  for (int i = 0; i < n_edges; ++i) {
    g.curve_edges.row(i) << edges[i].a, edges[i].b;
    g.edge_kind[i] = edges[i].kind;
  }

  // Rows in ascending order: the first row met of each curve is its smallest, so curve ids are
  // ordered by their smallest edge row.
  std::vector<char> edge_used(static_cast<std::size_t>(n_edges), 0);
  for (int row = 0; row < n_edges; ++row) {
    if (edge_used[row]) continue;
    const int a = edges[row].a;
    std::vector<int> forward{a}, forward_rows, backward, backward_rows;
    walk(edges, inc, corner, a, row, row, edge_used, forward, forward_rows);
    const bool closed_free = !corner[forward.back()] && forward.back() == a;
    if (!closed_free && !corner[a]) {
      // a is an interior chain vertex: walk the other way from a too.
      const int r0 = inc.rows[inc.offsets[a]], r1 = inc.rows[inc.offsets[a] + 1];
      walk(edges, inc, corner, a, r0 == row ? r1 : r0, row, edge_used, backward, backward_rows);
    }
    std::vector<int> chain(backward.rbegin(), backward.rend());
    chain.insert(chain.end(), forward.begin(), forward.end());
    if (closed_free)
      chain = canonical_loop(std::move(chain));
    else
      orient_chain(chain);

    const int id = g.n_curves();
    bool any_boundary = false;
    for (const auto* rows : {&forward_rows, &backward_rows})
      for (int r : *rows) {
        g.edge_curve(r) = id;
        any_boundary = any_boundary || edges[r].kind == CurveKind::Boundary;
      }
    g.curves.push_back(std::move(chain));
    g.curve_kind.push_back(any_boundary ? CurveKind::Boundary : CurveKind::Feature);
  }

  tag_vertices(edges, corner, g);
  const mesh::EdgeTopology topo = mesh::edge_topology(F, n);
  g.n_boundary_loops = static_cast<int>(mesh::boundary_loops(F, topo).size());
  return g;
}

}  // namespace specquad::features
