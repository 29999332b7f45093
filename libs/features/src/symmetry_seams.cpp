#include "specquad/features/symmetry_seams.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <set>
#include <utility>
#include <vector>

#include "specquad/features/curve_regions.hpp"
#include "specquad/features/thin_corners.hpp"
#include "specquad/mesh/edge_topology.hpp"

namespace specquad::features {
namespace {

/// A closed curve none of whose vertices is a corner.
bool closed_without_corners(const FeatureGraph& g, int c) {
  const std::vector<int>& chain = g.curves[c];
  if (chain.size() < 3 || chain.front() != chain.back()) return false;
  return std::none_of(chain.begin(), chain.end(), [&](int v) {
    return g.vertex_tag[v] == static_cast<std::uint8_t>(VertexTag::Corner);
  });
}

/// A region between the curves: its faces, and the curves on its border.
struct Region {
  std::vector<int> faces;
  std::set<int> border_curves;
  bool border_off_curves = false;  ///< a border edge that is no curve edge (cannot happen)
};

/// The regions between the curves with their faces and border curves.
std::vector<Region> regions_between(const Eigen::MatrixXi& F, const mesh::EdgeTopology& topo,
                                    const std::vector<int>& curve) {
  int n_regions = 0;
  const std::vector<int> region = curve_regions(topo, curve, static_cast<int>(F.rows()), n_regions);
  std::vector<Region> regions(static_cast<std::size_t>(n_regions));
  for (int f = 0; f < F.rows(); ++f) regions[region[f]].faces.push_back(f);
  for (Eigen::Index e = 0; e < topo.E.rows(); ++e) {
    const int a = topo.EF(e, 0), b = topo.EF(e, 1);
    if (b >= 0 && region[a] == region[b]) continue;  // inside a region
    for (int f : {a, b}) {
      if (f < 0) continue;
      if (curve[e] >= 0)
        regions[region[f]].border_curves.insert(curve[e]);
      else
        regions[region[f]].border_off_curves = true;
    }
  }
  return regions;
}

/// V - E + F of the region's faces.
int euler_characteristic(const Eigen::MatrixXi& F, const std::vector<int>& faces, int n_vertices) {
  Eigen::MatrixXi region(static_cast<Eigen::Index>(faces.size()), 3);
  for (std::size_t i = 0; i < faces.size(); ++i)
    region.row(static_cast<Eigen::Index>(i)) = F.row(faces[i]);
  return mesh::euler_characteristic(region, n_vertices);
}

/// The interior edges of a region (both sides in it, no curve edge) as an adjacency list with
/// edge lengths, and which vertices lie on a curve.
struct RegionGraph {
  std::vector<std::vector<std::pair<int, double>>> next;
  std::vector<char> on_curve;
};

RegionGraph region_graph(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                         const mesh::EdgeTopology& topo, const std::vector<int>& curve,
                         const FeatureGraph& g, const std::vector<int>& faces) {
  const int n = static_cast<int>(V.rows());
  RegionGraph graph;
  graph.next.resize(static_cast<std::size_t>(n));
  graph.on_curve.resize(static_cast<std::size_t>(n));
  for (int v = 0; v < n; ++v)
    graph.on_curve[v] = g.vertex_tag[v] != static_cast<std::uint8_t>(VertexTag::Interior);
  std::vector<char> in_region(static_cast<std::size_t>(F.rows()), 0);
  for (int f : faces) in_region[f] = 1;
  for (Eigen::Index e = 0; e < topo.E.rows(); ++e) {
    const int a = topo.EF(e, 0), b = topo.EF(e, 1);
    if (curve[e] >= 0 || b < 0 || !in_region[a] || !in_region[b]) continue;
    const int u = topo.E(e, 0), w = topo.E(e, 1);
    const double length = (V.row(u) - V.row(w)).norm();
    graph.next[u].emplace_back(w, length);
    graph.next[w].emplace_back(u, length);
  }
  return graph;
}

/// Dijkstra on edge lengths from `sources` through vertices on no curve (a seam crosses no
/// other curve) and not `blocked`, stopping at the first vertex with `target` set (none: every
/// vertex). Among equal distances the smaller vertex index is settled first.
struct ShortestPaths {
  std::vector<double> distance;
  std::vector<int> previous;
  int reached = -1;  ///< the target settled, or -1

  /// The chain from `reached` back to its source; empty if no target was reached.
  std::vector<int> chain() const {
    if (reached < 0) return {};
    std::vector<int> out{reached};
    while (previous[out.back()] >= 0) out.push_back(previous[out.back()]);
    return out;
  }
};

ShortestPaths shortest_paths(const RegionGraph& graph, const std::vector<int>& sources,
                             const std::vector<char>& target, const std::vector<char>& blocked) {
  const std::size_t n = graph.next.size();
  ShortestPaths out;
  out.distance.assign(n, std::numeric_limits<double>::infinity());
  out.previous.assign(n, -1);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  for (int v : sources) {
    out.distance[v] = 0.0;
    queue.emplace(0.0, v);
  }
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > out.distance[v]) continue;
    if (!target.empty() && target[v]) {
      out.reached = v;
      return out;
    }
    if (d > 0.0 && graph.on_curve[v]) continue;
    for (const auto& [w, length] : graph.next[v])
      if (d + length < out.distance[w] && (blocked.empty() || !blocked[w])) {
        out.distance[w] = d + length;
        out.previous[w] = v;
        queue.emplace(out.distance[w], w);
      }
  }
  return out;
}

/// The shortest chain of the region's interior edges from a vertex of `sources` to one with
/// `target[v]` set, through vertices on no curve (and not `blocked`), as a vertex list from the
/// target back to its source; empty if there is none.
std::vector<int> shortest_seam(const RegionGraph& graph, const std::vector<int>& sources,
                               const std::vector<char>& target,
                               const std::vector<char>& blocked = {}) {
  return shortest_paths(graph, sources, target, blocked).chain();
}

/// The vertices of a closed curve, without the repeated first one.
std::vector<int> loop_vertices(const FeatureGraph& g, int c) {
  return {g.curves[c].begin(), g.curves[c].end() - 1};
}

/// A seam from rim to rim across the tube r, or empty if r is not a tube.
std::vector<int> tube_seam(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                           const mesh::EdgeTopology& topo, const std::vector<int>& curve,
                           const FeatureGraph& g, const Region& r) {
  if (r.border_off_curves || r.border_curves.size() != 2) return {};
  const int a = *r.border_curves.begin(), b = *r.border_curves.rbegin();
  if (!closed_without_corners(g, a) || !closed_without_corners(g, b)) return {};
  if (euler_characteristic(F, r.faces, static_cast<int>(V.rows())) != 0) return {};
  std::vector<char> target(static_cast<std::size_t>(V.rows()), 0);
  for (int v : loop_vertices(g, b)) target[v] = 1;
  return shortest_seam(region_graph(V, F, topo, curve, g, r.faces), loop_vertices(g, a), target);
}

/// The vertex of `candidates` farthest from p (ties to the smaller index).
int farthest_from(const Eigen::MatrixXd& V, std::vector<int> candidates,
                  const Eigen::RowVector3d& p) {
  std::sort(candidates.begin(), candidates.end());
  int best = candidates.front();
  double best_distance = -1.0;
  for (int v : candidates) {
    const double d = (V.row(v) - p).squaredNorm();
    if (d > best_distance) best = v, best_distance = d;
  }
  return best;
}

/// A seam across the round disk r (header), or empty if r is not one.
std::vector<int> disk_seam(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                           const mesh::EdgeTopology& topo, const std::vector<int>& curve,
                           const FeatureGraph& g, const Region& r) {
  if (r.border_off_curves || r.border_curves.size() != 1) return {};
  const int c = *r.border_curves.begin();
  if (!closed_without_corners(g, c)) return {};
  if (euler_characteristic(F, r.faces, static_cast<int>(V.rows())) != 1) return {};
  // The rim's centroid, each edge weighted by its length (independent of the rim's sampling).
  const std::vector<int>& chain = g.curves[c];
  Eigen::RowVector3d centroid = Eigen::RowVector3d::Zero();
  double length = 0.0;
  for (std::size_t i = 0; i + 1 < chain.size(); ++i) {
    const double l = (V.row(chain[i + 1]) - V.row(chain[i])).norm();
    centroid += 0.5 * l * (V.row(chain[i]) + V.row(chain[i + 1]));
    length += l;
  }
  if (!(length > 0.0)) return {};
  centroid /= length;
  const std::vector<int> rim = loop_vertices(g, c);
  const int a = farthest_from(V, rim, centroid);
  const int b = farthest_from(V, rim, V.row(a));
  if (a == b) return {};
  const RegionGraph graph = region_graph(V, F, topo, curve, g, r.faces);
  // Through the vertex farthest from the rim (the disk's centre, a dome's top): the shortest
  // chain from a to b alone can run around the rim, a row of edges inside it (a test tube).
  const ShortestPaths from_rim = shortest_paths(graph, rim, {}, {});
  int centre = -1;
  for (int f : r.faces)
    for (int k = 0; k < 3; ++k) {
      const int v = F(f, k);
      if (graph.on_curve[v] || !std::isfinite(from_rim.distance[v])) continue;
      if (centre < 0 || from_rim.distance[v] > from_rim.distance[centre] ||
          (from_rim.distance[v] == from_rim.distance[centre] && v < centre))
        centre = v;
    }
  const auto only = [&](int v) {
    std::vector<char> mask(static_cast<std::size_t>(V.rows()), 0);
    mask[v] = 1;
    return mask;
  };
  if (centre >= 0) {
    const std::vector<int> to_centre = shortest_seam(graph, {a}, only(centre));  // centre .. a
    std::vector<char> blocked(static_cast<std::size_t>(V.rows()), 0);
    for (int v : to_centre) blocked[v] = v != centre;
    const std::vector<int> to_b = shortest_seam(graph, {centre}, only(b), blocked);  // b .. centre
    if (!to_centre.empty() && !to_b.empty()) {
      std::vector<int> seam = to_b;
      seam.insert(seam.end(), to_centre.begin() + 1, to_centre.end());
      return seam;
    }
  }
  return shortest_seam(graph, {a}, only(b));
}

/// g with the given seams added as feature curves, their ends made corners.
FeatureGraph with_seams(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, const FeatureGraph& g,
                        const std::vector<std::vector<int>>& seams) {
  if (seams.empty()) return g;
  std::vector<std::array<int, 3>> edges;  // a < b, kind
  for (Eigen::Index e = 0; e < g.curve_edges.rows(); ++e)
    edges.push_back({g.curve_edges(e, 0), g.curve_edges(e, 1), static_cast<int>(g.edge_kind[e])});
  std::vector<int> corners = g.corners;
  for (const std::vector<int>& seam : seams) {
    for (std::size_t i = 0; i + 1 < seam.size(); ++i)
      edges.push_back({std::min(seam[i], seam[i + 1]), std::max(seam[i], seam[i + 1]),
                       static_cast<int>(CurveKind::Feature)});
    corners.push_back(seam.front());
    corners.push_back(seam.back());
  }
  std::sort(edges.begin(), edges.end());
  std::sort(corners.begin(), corners.end());
  corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
  Eigen::MatrixXi curve_edges(static_cast<Eigen::Index>(edges.size()), 2);
  std::vector<CurveKind> kind;
  for (std::size_t e = 0; e < edges.size(); ++e) {
    curve_edges.row(static_cast<Eigen::Index>(e)) << edges[e][0], edges[e][1];
    kind.push_back(static_cast<CurveKind>(edges[e][2]));
  }
  return build_feature_graph(V, F, curve_edges, kind, corners, kNoAngleCorners);
}

using SeamOfRegion = std::vector<int> (*)(const Eigen::MatrixXd&, const Eigen::MatrixXi&,
                                          const mesh::EdgeTopology&, const std::vector<int>&,
                                          const FeatureGraph&, const Region&);

/// g with the seam `seam_of` gives every region between its curves (none where it gives none).
FeatureGraph add_seams(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F, const FeatureGraph& g,
                       SeamOfRegion seam_of, int* n_seams) {
  if (n_seams) *n_seams = 0;
  const mesh::EdgeTopology topo = mesh::edge_topology(F, static_cast<int>(V.rows()));
  const std::vector<int> curve = curve_of_edges(topo, g);
  std::vector<std::vector<int>> seams;
  for (const Region& r : regions_between(F, topo, curve)) {
    std::vector<int> seam = seam_of(V, F, topo, curve, g, r);
    if (seam.size() >= 2) seams.push_back(std::move(seam));
  }
  if (n_seams) *n_seams = static_cast<int>(seams.size());
  return with_seams(V, F, g, seams);
}

}  // namespace

FeatureGraph add_tube_seams(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                            const FeatureGraph& g, int* n_seams) {
  return add_seams(V, F, g, tube_seam, n_seams);
}

FeatureGraph add_disk_seams(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                            const FeatureGraph& g, int* n_seams) {
  return add_seams(V, F, g, disk_seam, n_seams);
}

}  // namespace specquad::features
