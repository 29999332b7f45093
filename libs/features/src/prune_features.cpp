// Removal of feature curves shorter than the element size (prune_features.hpp).

#include "specquad/features/prune_features.hpp"

#include "specquad/features/curve_regions.hpp"
#include "specquad/mesh/edge_topology.hpp"
#include "specquad/spatial/closest_point.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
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

/// The points of a chain at which its distance to other curves is measured: its interior vertices
/// and its edges' midpoints (ends excluded: they lie on the curves it meets), with the vertex whose
/// `separation` applies.
std::vector<std::pair<Eigen::RowVector3d, int>> probe_points(const Eigen::MatrixXd& V,
                                                             const std::vector<int>& chain) {
  std::vector<std::pair<Eigen::RowVector3d, int>> out;
  for (std::size_t k = 1; k < chain.size(); ++k) {
    out.emplace_back(0.5 * (V.row(chain[k - 1]) + V.row(chain[k])), chain[k]);
    if (k + 1 < chain.size()) out.emplace_back(V.row(chain[k]), chain[k]);
  }
  return out;
}

/// max over the probe points of curve c of (distance to the nearest edge of another curve) /
/// separation at that point; below 1 means c runs closer to other curves than `separation`
/// everywhere.
double closeness_ratio(const Eigen::MatrixXd& V, const FeatureGraph& g, int c,
                       const Eigen::VectorXd& separation) {
  double worst = 0.0;
  for (const auto& [p, v] : probe_points(V, g.curves[c])) {
    double nearest = std::numeric_limits<double>::infinity();
    for (int o = 0; o < g.n_curves(); ++o) {
      if (o == c) continue;
      const auto& chain = g.curves[o];
      for (std::size_t k = 1; k < chain.size(); ++k)
        nearest = std::min(nearest, std::sqrt(spatial::squared_distance_to_segment(
                                        p.transpose(), V.row(chain[k - 1]).transpose(),
                                        V.row(chain[k]).transpose())));
    }
    worst = std::max(worst, nearest / separation(v));
    if (worst >= 1.0) return worst;
  }
  return worst;
}

/// The removable curve lying closest to other curves along its whole length, if any lies within
/// `separation`: -1 if none. One per round, so that of two curves that shadow each other one stays.
int closest_shadowed_curve(const Eigen::MatrixXd& V, const FeatureGraph& g,
                           const Eigen::VectorXd& separation, const EdgeSet& protected_edges) {
  int best = -1;
  double best_ratio = 1.0;
  for (int c = 0; c < g.n_curves(); ++c) {
    if (!removable(g, c, protected_edges)) continue;
    const double ratio = closeness_ratio(V, g, c, separation);
    if (ratio < best_ratio) best_ratio = ratio, best = c;
  }
  return best;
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

/// The graph without the curves marked in `remove`, rebuilt (corner angle, smooth vertices as in
/// prune_short_features); adds what went to `rep`.
FeatureGraph without_curves(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                            const FeatureGraph& g, const std::vector<char>& remove,
                            double corner_angle_deg, const std::vector<int>& smooth_vertices,
                            PruneReport& rep) {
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
  return build_feature_graph(V, F, kept, kinds, {}, corner_angle_deg, smooth_vertices);
}

/// The curve to remove for the smallest region below its area threshold (prune_small_regions),
/// or -1 if no such region has a removable curve on its border.
int curve_closing_small_region(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                               const mesh::EdgeTopology& topo, const Eigen::VectorXd& face_area,
                               const FeatureGraph& g, const Eigen::VectorXd& min_area,
                               const EdgeSet& protected_edges) {
  const std::vector<int> curve_of_edge = curve_of_edges(topo, g);
  int n_regions = 0;
  const int n_faces = static_cast<int>(F.rows());
  const std::vector<int> region = curve_regions(topo, curve_of_edge, n_faces, n_regions);
  // threshold: the sum of area times min_area, divided by the area below.
  std::vector<double> area(n_regions, 0.0), threshold(n_regions, 0.0);
  for (int f = 0; f < n_faces; ++f) {
    area[region[f]] += face_area(f);
    threshold[region[f]] +=
        face_area(f) * (min_area(F(f, 0)) + min_area(F(f, 1)) + min_area(F(f, 2))) / 3.0;
  }
  std::vector<double> length(g.curves.size(), -1.0);  // of removable curves only
  for (int c = 0; c < g.n_curves(); ++c)
    if (removable(g, c, protected_edges)) length[c] = curve_length(V, g.curves[c]);
  // Per region, its shortest removable curve with another region beyond it (ties: lower id).
  std::vector<int> candidate(n_regions, -1);
  auto offer = [&](int reg, int c) {
    int& best = candidate[reg];
    if (best < 0 || length[c] < length[best] || (length[c] == length[best] && c < best)) best = c;
  };
  for (Eigen::Index e = 0; e < topo.E.rows(); ++e) {
    const int c = curve_of_edge[e];
    if (c < 0 || length[c] < 0 || topo.is_boundary(static_cast<int>(e))) continue;
    const int a = region[topo.EF(e, 0)], b = region[topo.EF(e, 1)];
    if (a == b) continue;
    offer(a, c);
    offer(b, c);
  }
  int pick = -1;
  double best_ratio = 1.0;
  for (int reg = 0; reg < n_regions; ++reg) {
    if (candidate[reg] < 0 || !(threshold[reg] > 0.0)) continue;
    const double mean_threshold = threshold[reg] / area[reg];
    const double ratio = area[reg] / mean_threshold;
    if (ratio < best_ratio) best_ratio = ratio, pick = candidate[reg];
  }
  return pick;
}

EdgeSet edge_set(const std::vector<std::array<int, 2>>& edges) {
  EdgeSet out;
  for (const auto& [a, b] : edges) out.insert(ordered(a, b));
  return out;
}

/// Removes what `pick` marks (a mask over the current graph's curves, all zero when done) and
/// rebuilds, until nothing is marked; `rep` (reset first) adds up what went.
template <class Pick>
FeatureGraph prune_until_done(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                              const FeatureGraph& graph, double corner_angle_deg,
                              const std::vector<int>& smooth_vertices, PruneReport& rep,
                              Pick pick) {
  rep = PruneReport{};
  FeatureGraph g = graph;
  while (true) {
    const std::vector<char> remove = pick(g);
    if (std::find(remove.begin(), remove.end(), 1) == remove.end()) return g;
    g = without_curves(V, F, g, remove, corner_angle_deg, smooth_vertices, rep);
  }
}

/// prune_until_done removing one curve per round: `pick` returns its id, or -1 when done.
template <class PickOne>
FeatureGraph prune_one_at_a_time(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                                 const FeatureGraph& graph, double corner_angle_deg,
                                 const std::vector<int>& smooth_vertices, PruneReport& rep,
                                 PickOne pick) {
  return prune_until_done(V, F, graph, corner_angle_deg, smooth_vertices, rep,
                          [&](const FeatureGraph& g) {
                            std::vector<char> remove(g.curves.size(), 0);
                            if (const int c = pick(g); c >= 0) remove[c] = 1;
                            return remove;
                          });
}

}  // namespace

FeatureGraph prune_short_features(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                                  const FeatureGraph& graph, const Eigen::VectorXd& min_length,
                                  const std::vector<std::array<int, 2>>& protected_edges,
                                  double corner_angle_deg, PruneReport* report,
                                  const std::vector<int>& smooth_vertices) {
  PruneReport local;
  const EdgeSet protect = edge_set(protected_edges);
  const bool active = min_length.size() == V.rows() && min_length.maxCoeff() > 0;
  return prune_until_done(V, F, graph, corner_angle_deg, smooth_vertices, report ? *report : local,
                          [&](const FeatureGraph& g) {
                            return active ? curves_to_remove(V, g, min_length, protect)
                                          : std::vector<char>(g.curves.size(), 0);
                          });
}

FeatureGraph prune_close_features(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                                  const FeatureGraph& graph, const Eigen::VectorXd& separation,
                                  const std::vector<std::array<int, 2>>& protected_edges,
                                  double corner_angle_deg, PruneReport* report,
                                  const std::vector<int>& smooth_vertices) {
  PruneReport local;
  const EdgeSet protect = edge_set(protected_edges);
  const bool active = separation.size() == V.rows() && separation.maxCoeff() > 0;
  return prune_one_at_a_time(V, F, graph, corner_angle_deg, smooth_vertices,
                             report ? *report : local, [&](const FeatureGraph& g) {
                               return active ? closest_shadowed_curve(V, g, separation, protect)
                                             : -1;
                             });
}

FeatureGraph prune_small_regions(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                                 const FeatureGraph& graph, const Eigen::VectorXd& min_area,
                                 const std::vector<std::array<int, 2>>& protected_edges,
                                 double corner_angle_deg, PruneReport* report,
                                 const std::vector<int>& smooth_vertices) {
  PruneReport local;
  const EdgeSet protect = edge_set(protected_edges);
  const bool active = min_area.size() == V.rows() && min_area.maxCoeff() > 0;
  const mesh::EdgeTopology topo = mesh::edge_topology(F, static_cast<int>(V.rows()));
  const Eigen::VectorXd face_area = mesh::face_areas(V, F);
  return prune_one_at_a_time(V, F, graph, corner_angle_deg, smooth_vertices,
                             report ? *report : local, [&](const FeatureGraph& g) {
                               return active ? curve_closing_small_region(V, F, topo, face_area, g,
                                                                          min_area, protect)
                                             : -1;
                             });
}

}  // namespace specquad::features
