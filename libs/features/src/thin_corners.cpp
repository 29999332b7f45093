// Corners at the element size (thin_corners.hpp).

#include "specquad/features/thin_corners.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

namespace specquad::features {
namespace {

/// Curve neighbours of every vertex: (neighbour, kind of the edge to it).
struct CurveAdjacency {
  std::vector<std::vector<std::pair<int, CurveKind>>> next;
  int degree(int v) const { return static_cast<int>(next[v].size()); }
};

CurveAdjacency curve_adjacency(const FeatureGraph& g, int n_vertices) {
  CurveAdjacency adj{
      std::vector<std::vector<std::pair<int, CurveKind>>>(static_cast<std::size_t>(n_vertices))};
  for (Eigen::Index k = 0; k < g.curve_edges.rows(); ++k) {
    const int a = g.curve_edges(k, 0), b = g.curve_edges(k, 1);
    adj.next[a].emplace_back(b, g.edge_kind[k]);
    adj.next[b].emplace_back(a, g.edge_kind[k]);
  }
  return adj;
}

/// A corner only by its turning angle: two curve edges of one kind meet there.
bool angle_corner(const CurveAdjacency& adj, int v) {
  return adj.degree(v) == 2 && adj.next[v][0].second == adj.next[v][1].second;
}

/// Calls visit(w, arc length from v to w) for the vertices along the curve from v through its
/// neighbour `first`, up to arc length `length` (the first vertex beyond it included), stopping
/// after a vertex of degree other than 2 or on returning to v. Returns the point at arc length
/// `length`, or the last vertex reached if the walk stopped before.
template <class Visit>
Eigen::Vector3d walk_along(const Eigen::MatrixXd& V, const CurveAdjacency& adj, int v, int first,
                           double length, Visit&& visit) {
  int prev = v, w = first;
  double travelled = 0.0;
  while (true) {
    const double edge = (V.row(w) - V.row(prev)).norm();
    if (travelled + edge >= length && edge > 0) {
      visit(w, travelled + edge);
      const double t = (length - travelled) / edge;
      return (1.0 - t) * V.row(prev).transpose() + t * V.row(w).transpose();
    }
    travelled += edge;
    visit(w, travelled);
    if (w == v || adj.degree(w) != 2) return V.row(w).transpose();
    const int next = adj.next[w][0].first == prev ? adj.next[w][1].first : adj.next[w][0].first;
    prev = w;
    w = next;
  }
}

/// Turning angle at v between the chords from the point `window` before v and to the point
/// `window` after it, degrees.
double windowed_turning_deg(const Eigen::MatrixXd& V, const CurveAdjacency& adj, int v,
                            double window) {
  auto ignore = [](int, double) {};
  const Eigen::Vector3d before = walk_along(V, adj, v, adj.next[v][0].first, window, ignore);
  const Eigen::Vector3d after = walk_along(V, adj, v, adj.next[v][1].first, window, ignore);
  const Eigen::Vector3d in = V.row(v).transpose() - before, out = after - V.row(v).transpose();
  return std::atan2(in.cross(out).norm(), in.dot(out)) * 180.0 / std::numbers::pi;
}

/// True if a vertex flagged in `kept` lies within arc length `window` of v along its curve.
bool kept_corner_nearby(const Eigen::MatrixXd& V, const CurveAdjacency& adj,
                        const std::vector<char>& kept, int v, double window) {
  bool found = false;
  auto check = [&](int w, double distance) { found = found || (distance < window && kept[w]); };
  for (const auto& [first, kind] : adj.next[v]) walk_along(V, adj, v, first, window, check);
  return found;
}

}  // namespace

FeatureGraph thin_corners(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                          const FeatureGraph& graph, const Eigen::VectorXd& window,
                          double corner_angle_deg, CornerThinningReport* report) {
  const int n = static_cast<int>(V.rows());
  const CurveAdjacency adj = curve_adjacency(graph, n);
  std::vector<char> kept(static_cast<std::size_t>(n), 0);
  std::vector<std::pair<double, int>> candidates;  // (-turning, v): sharpest first
  for (int v : graph.corners) {
    if (!angle_corner(adj, v)) {
      kept[v] = 1;
      continue;
    }
    const double turning = windowed_turning_deg(V, adj, v, window(v));
    if (turning > corner_angle_deg) candidates.emplace_back(-turning, v);
  }
  std::sort(candidates.begin(), candidates.end());
  for (const auto& [negative_turning, v] : candidates)
    if (!kept_corner_nearby(V, adj, kept, v, window(v))) kept[v] = 1;

  std::vector<int> removed;
  int n_candidates = 0;
  for (int v : graph.corners) {
    n_candidates += angle_corner(adj, v);
    if (!kept[v]) removed.push_back(v);
  }
  if (report) *report = {n_candidates, static_cast<int>(removed.size()), removed};
  if (removed.empty()) return graph;
  return build_feature_graph(V, F, graph.curve_edges, graph.edge_kind, {}, corner_angle_deg,
                             removed);
}

}  // namespace specquad::features
