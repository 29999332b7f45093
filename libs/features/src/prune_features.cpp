// Removal of feature curves shorter than the element size (prune_features.hpp).

#include "specquad/features/prune_features.hpp"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <set>
#include <utility>

namespace specquad::features {
namespace {

using EdgeSet = std::set<std::pair<int, int>>;

std::pair<int, int> ordered(int a, int b) {
  return a < b ? std::pair{a, b} : std::pair{b, a};
}

double curve_length(const Eigen::MatrixXd& V, const std::vector<int>& chain) {
  double length = 0.0;
  for (std::size_t k = 1; k < chain.size(); ++k)
    length += (V.row(chain[k]) - V.row(chain[k - 1])).norm();
  return length;
}

/// Number of curve edges at each vertex.
std::vector<int> curve_degree(const FeatureGraph& g, int n_vertices) {
  std::vector<int> degree(static_cast<std::size_t>(n_vertices), 0);
  for (Eigen::Index k = 0; k < g.curve_edges.rows(); ++k)
    ++degree[g.curve_edges(k, 0)], ++degree[g.curve_edges(k, 1)];
  return degree;
}

/// True if curve c may be removed: a feature curve without a protected edge.
bool removable(const FeatureGraph& g, int c, const EdgeSet& protected_edges) {
  if (g.curve_kind[c] != CurveKind::Feature) return false;
  const auto& chain = g.curves[c];
  for (std::size_t k = 1; k < chain.size(); ++k)
    if (protected_edges.count(ordered(chain[k - 1], chain[k]))) return false;
  return true;
}

/// Union-find root with path halving.
int find_root(std::vector<int>& parent, int v) {
  while (parent[v] != v) v = parent[v] = parent[parent[v]];
  return v;
}

/// Mean of `at` over the vertices of a chain (a closed chain's repeated vertex counted once).
double mean_over(const Eigen::VectorXd& at, const std::vector<int>& chain) {
  const std::size_t n =
      chain.size() > 1 && chain.front() == chain.back() ? chain.size() - 1 : chain.size();
  double sum = 0.0;
  for (std::size_t k = 0; k < n; ++k) sum += at(chain[k]);
  return n ? sum / static_cast<double>(n) : 0.0;
}

/// Curves to remove in this round: short dangling curves and short isolated groups.
std::vector<char> curves_to_remove(const Eigen::MatrixXd& V, const FeatureGraph& g,
                                   const Eigen::VectorXd& min_length,
                                   const EdgeSet& protected_edges) {
  const int n = static_cast<int>(V.rows());
  const std::vector<int> degree = curve_degree(g, n);
  std::vector<double> length(g.curves.size());
  for (int c = 0; c < g.n_curves(); ++c) length[c] = curve_length(V, g.curves[c]);
  // Groups: curves joined at shared vertices.
  std::vector<int> parent(static_cast<std::size_t>(n));
  std::iota(parent.begin(), parent.end(), 0);
  for (const auto& chain : g.curves)
    for (std::size_t k = 1; k < chain.size(); ++k)
      parent[find_root(parent, chain[k])] = find_root(parent, chain[0]);
  std::vector<double> group_length(static_cast<std::size_t>(n), 0.0);
  std::vector<double> group_threshold(static_cast<std::size_t>(n), 0.0);  // length-weighted
  std::vector<char> group_fixed(static_cast<std::size_t>(n), 0);
  std::vector<double> threshold(g.curves.size());
  for (int c = 0; c < g.n_curves(); ++c) {
    const int root = find_root(parent, g.curves[c][0]);
    threshold[c] = mean_over(min_length, g.curves[c]);
    group_length[root] += length[c];
    group_threshold[root] += length[c] * threshold[c];
    if (!removable(g, c, protected_edges)) group_fixed[root] = 1;
  }
  std::vector<char> remove(g.curves.size(), 0);
  for (int c = 0; c < g.n_curves(); ++c) {
    if (!removable(g, c, protected_edges)) continue;
    const auto& chain = g.curves[c];
    const int root = find_root(parent, chain[0]);
    const bool short_group =
        !group_fixed[root] && group_length[root] * group_length[root] < group_threshold[root];
    const bool closed = chain.front() == chain.back();
    const bool dangling = !closed && (degree[chain.front()] == 1 || degree[chain.back()] == 1);
    remove[c] = short_group || ((dangling || closed) && length[c] < threshold[c]);
  }
  return remove;
}

}  // namespace

FeatureGraph prune_short_features(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                                  const FeatureGraph& graph, const Eigen::VectorXd& min_length,
                                  const std::vector<std::array<int, 2>>& protected_edges,
                                  double corner_angle_deg, PruneReport* report,
                                  const std::vector<int>& smooth_vertices) {
  PruneReport local;
  PruneReport& rep = report ? *report : local;
  rep = PruneReport{};
  EdgeSet protect;
  for (const auto& [a, b] : protected_edges) protect.insert(ordered(a, b));
  FeatureGraph g = graph;
  if (min_length.size() != V.rows() || !(min_length.maxCoeff() > 0)) return g;
  while (true) {
    const std::vector<char> remove = curves_to_remove(V, g, min_length, protect);
    if (std::find(remove.begin(), remove.end(), 1) == remove.end()) return g;
    EdgeSet gone;
    for (int c = 0; c < g.n_curves(); ++c) {
      if (!remove[c]) continue;
      ++rep.n_curves_removed;
      rep.length_removed += curve_length(V, g.curves[c]);
      for (std::size_t k = 1; k < g.curves[c].size(); ++k)
        gone.insert(ordered(g.curves[c][k - 1], g.curves[c][k]));
    }
    std::vector<int> rows;
    for (Eigen::Index k = 0; k < g.curve_edges.rows(); ++k)
      if (!gone.count(ordered(g.curve_edges(k, 0), g.curve_edges(k, 1))))
        rows.push_back(static_cast<int>(k));
    rep.n_edges_removed += static_cast<int>(g.curve_edges.rows()) - static_cast<int>(rows.size());
    Eigen::MatrixXi kept(static_cast<Eigen::Index>(rows.size()), 2);
    std::vector<CurveKind> kinds;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      kept.row(static_cast<Eigen::Index>(i)) = g.curve_edges.row(rows[i]);
      kinds.push_back(g.edge_kind[rows[i]]);
    }
    g = build_feature_graph(V, F, kept, kinds, {}, corner_angle_deg, smooth_vertices);
  }
}

}  // namespace specquad::features
