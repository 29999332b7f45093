// Boundary, sharp and user feature edges; removal of tiny isolated fragments (feature_graph.hpp).

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "specquad/core/errors.hpp"
#include "specquad/features/feature_graph.hpp"
#include "specquad/mesh/edge_topology.hpp"

namespace specquad::features {
namespace {

/// What an edge of the mesh is, for curve purposes.
enum class EdgeRole : std::uint8_t { None, Boundary, Sharp, User };

/// Angle between the normals of the two faces of interior edge e, degrees.
double dihedral_turn_deg(const Eigen::MatrixXd& N, const mesh::EdgeTopology& topo, int e) {
  const Eigen::Vector3d n0 = N.row(topo.EF(e, 0)), n1 = N.row(topo.EF(e, 1));
  return std::atan2(n0.cross(n1).norm(), n0.dot(n1)) * 180.0 / std::numbers::pi;
}

/// Marks user edges (except boundary edges, which stay Boundary) as User; throws InvalidInput
/// naming the pairs that are not edges of the mesh. Returns the number of distinct user edges.
int merge_user_edges(const std::vector<std::array<int, 2>>& user_edges,
                     const mesh::EdgeTopology& topo, int n_vertices, std::vector<EdgeRole>& role) {
  std::vector<int> user_rows;
  std::vector<std::string> bad;
  for (const auto& [i, j] : user_edges) {
    const bool in_range = i >= 0 && j >= 0 && i < n_vertices && j < n_vertices;
    const int e = in_range ? topo.find(i, j) : -1;
    if (e < 0) {
      bad.push_back("(" + std::to_string(i) + ", " + std::to_string(j) + ")");
      continue;
    }
    user_rows.push_back(e);
  }
  if (!bad.empty()) {
    std::string list;
    for (std::size_t k = 0; k < bad.size() && k < 5; ++k) list += (k ? ", " : "") + bad[k];
    if (bad.size() > 5) list += ", ...";
    throw InvalidInput(std::to_string(bad.size()) +
                       " user feature edge(s) are not edges of the mesh: " + list);
  }
  std::sort(user_rows.begin(), user_rows.end());
  user_rows.erase(std::unique(user_rows.begin(), user_rows.end()), user_rows.end());
  for (int e : user_rows)
    if (role[e] != EdgeRole::Boundary) role[e] = EdgeRole::User;  // a user edge is never dropped
  return static_cast<int>(user_rows.size());
}

/// Union-find root with path halving.
int find_root(std::vector<int>& parent, int v) {
  while (parent[v] != v) v = parent[v] = parent[parent[v]];
  return v;
}

/// Drops connected groups of curve edges that contain no boundary edge and no user edge and whose
/// total length is below min_length; updates the report.
void remove_fragments(const Eigen::MatrixXd& V, const mesh::EdgeTopology& topo, double min_length,
                      std::vector<EdgeRole>& role, FeatureReport& report) {
  const int n = static_cast<int>(V.rows());
  std::vector<int> parent(static_cast<std::size_t>(n));
  std::iota(parent.begin(), parent.end(), 0);
  const int n_edges = static_cast<int>(topo.E.rows());
  for (int e = 0; e < n_edges; ++e)
    if (role[e] != EdgeRole::None)
      parent[find_root(parent, topo.E(e, 0))] = find_root(parent, topo.E(e, 1));

  std::vector<double> length(static_cast<std::size_t>(n), 0.0);
  std::vector<char> keep(static_cast<std::size_t>(n), 0);  // has a boundary or user edge
  auto edge_length = [&](int e) { return (V.row(topo.E(e, 0)) - V.row(topo.E(e, 1))).norm(); };
  for (int e = 0; e < n_edges; ++e) {
    if (role[e] == EdgeRole::None) continue;
    const int root = find_root(parent, topo.E(e, 0));
    length[root] += edge_length(e);
    if (role[e] != EdgeRole::Sharp) keep[root] = 1;
  }
  std::vector<char> counted(static_cast<std::size_t>(n), 0);
  for (int e = 0; e < n_edges; ++e) {
    if (role[e] == EdgeRole::None) continue;
    const int root = find_root(parent, topo.E(e, 0));
    if (keep[root] || length[root] >= min_length) continue;
    if (!counted[root]) {
      counted[root] = 1;
      ++report.n_fragments_removed;
      report.removed_fragment_length += length[root];
    }
    ++report.n_fragment_edges_removed;
    role[e] = EdgeRole::None;
  }
}

}  // namespace

FeatureGraph detect_features(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                             const FeatureOptions& options, FeatureReport* report) {
  const int n = static_cast<int>(V.rows());
  if (!(options.feature_angle_deg >= 0 && options.feature_angle_deg <= 180))
    throw InvalidInput("feature angle " + std::to_string(options.feature_angle_deg) +
                       " degrees is outside [0, 180] (0 disables sharp-edge detection)");
  if (!(options.corner_angle_deg >= 0 && options.corner_angle_deg <= 180))
    throw InvalidInput("corner angle " + std::to_string(options.corner_angle_deg) +
                       " degrees is outside [0, 180]");
  const mesh::EdgeTopology topo = mesh::edge_topology(F, n);
  const Eigen::MatrixXd N = mesh::face_normals(V, F);
  const int n_edges = static_cast<int>(topo.E.rows());

  FeatureReport local;
  FeatureReport& rep = report ? *report : local;
  rep = FeatureReport{};
  std::vector<EdgeRole> role(static_cast<std::size_t>(n_edges), EdgeRole::None);
  for (int e = 0; e < n_edges; ++e) {
    if (topo.is_boundary(e)) {
      role[e] = EdgeRole::Boundary;
    } else if (options.feature_angle_deg > 0 &&
               dihedral_turn_deg(N, topo, e) > options.feature_angle_deg) {
      role[e] = EdgeRole::Sharp;
      ++rep.n_sharp_edges;
    }
  }
  rep.n_user_edges = merge_user_edges(options.user_edges, topo, n, role);
  remove_fragments(V, topo, options.min_fragment_length, role, rep);

  std::vector<int> rows;
  for (int e = 0; e < n_edges; ++e)
    if (role[e] != EdgeRole::None) rows.push_back(e);
  Eigen::MatrixXi curve_edges(static_cast<Eigen::Index>(rows.size()), 2);
  std::vector<CurveKind> kinds;
  kinds.reserve(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    curve_edges.row(static_cast<Eigen::Index>(i)) = topo.E.row(rows[i]);
    kinds.push_back(role[rows[i]] == EdgeRole::Boundary ? CurveKind::Boundary : CurveKind::Feature);
  }
  return build_feature_graph(V, F, curve_edges, kinds, {}, options.corner_angle_deg);
}

}  // namespace specquad::features
