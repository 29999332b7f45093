#include "specquad/features/tube_seams.hpp"

#include <algorithm>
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

/// The shortest chain of interior edges of `faces` (both sides in the region, no curve edge) from
/// a vertex of curve `from` to one of curve `to`, as a vertex list; empty if there is none.
std::vector<int> shortest_seam(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                               const mesh::EdgeTopology& topo, const std::vector<int>& curve,
                               const FeatureGraph& g, const std::vector<int>& faces, int from,
                               int to) {
  const int n = static_cast<int>(V.rows());
  std::vector<char> in_region(static_cast<std::size_t>(F.rows()), 0);
  for (int f : faces) in_region[f] = 1;
  std::vector<std::vector<std::pair<int, double>>> next(static_cast<std::size_t>(n));
  for (Eigen::Index e = 0; e < topo.E.rows(); ++e) {
    const int a = topo.EF(e, 0), b = topo.EF(e, 1);
    if (curve[e] >= 0 || b < 0 || !in_region[a] || !in_region[b]) continue;
    const int u = topo.E(e, 0), w = topo.E(e, 1);
    const double length = (V.row(u) - V.row(w)).norm();
    next[u].emplace_back(w, length);
    next[w].emplace_back(u, length);
  }
  std::vector<double> distance(static_cast<std::size_t>(n),
                               std::numeric_limits<double>::infinity());
  std::vector<int> previous(static_cast<std::size_t>(n), -1);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  for (int v : g.curves[from]) {
    distance[v] = 0.0;
    queue.emplace(0.0, v);
  }
  std::vector<char> target(static_cast<std::size_t>(n), 0);
  for (int v : g.curves[to]) target[v] = 1;
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > distance[v]) continue;
    if (target[v]) {
      std::vector<int> chain{v};
      while (previous[chain.back()] >= 0) chain.push_back(previous[chain.back()]);
      return chain;
    }
    for (const auto& [w, length] : next[v])
      if (d + length < distance[w]) {
        distance[w] = d + length;
        previous[w] = v;
        queue.emplace(distance[w], w);
      }
  }
  return {};
}

}  // namespace

FeatureGraph add_tube_seams(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                            const FeatureGraph& g, int* n_seams) {
  if (n_seams) *n_seams = 0;
  const mesh::EdgeTopology topo = mesh::edge_topology(F, static_cast<int>(V.rows()));
  const std::vector<int> curve = curve_of_edges(topo, g);
  std::vector<std::vector<int>> seams;
  for (const Region& r : regions_between(F, topo, curve)) {
    if (r.border_off_curves || r.border_curves.size() != 2) continue;
    const int a = *r.border_curves.begin(), b = *r.border_curves.rbegin();
    if (!closed_without_corners(g, a) || !closed_without_corners(g, b)) continue;
    if (euler_characteristic(F, r.faces, static_cast<int>(V.rows())) != 0) continue;
    std::vector<int> seam = shortest_seam(V, F, topo, curve, g, r.faces, a, b);
    if (seam.size() >= 2) seams.push_back(std::move(seam));
  }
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
  if (n_seams) *n_seams = static_cast<int>(seams.size());
  return build_feature_graph(V, F, curve_edges, kind, corners, kNoAngleCorners);
}

}  // namespace specquad::features
