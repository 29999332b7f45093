#include "specquad/mesh/edge_topology.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include <Eigen/Geometry>

#include "specquad/core/errors.hpp"

namespace specquad::mesh {

int EdgeTopology::find(int a, int b) const {
  if (a > b) std::swap(a, b);
  if (a < 0 || a + 1 >= static_cast<int>(vertex_edge_offsets.size())) return -1;
  for (int e = vertex_edge_offsets[a]; e < vertex_edge_offsets[a + 1]; ++e)
    if (E(e, 1) == b) return e;
  return -1;
}

EdgeTopology edge_topology(const Eigen::MatrixXi& F, int n_vertices) {
  // Half-edges (min, max, face, slot), bucketed by their smaller vertex (a counting sort) and
  // sorted within each bucket, so that equal edges are adjacent and edges come out sorted.
  const std::size_t n_half = static_cast<std::size_t>(F.rows()) * 3;
  std::vector<std::size_t> start(static_cast<std::size_t>(n_vertices) + 1, 0);
  for (int f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) ++start[std::min(F(f, k), F(f, (k + 1) % 3)) + 1];
  for (int v = 0; v < n_vertices; ++v) start[v + 1] += start[v];
  std::vector<std::array<int, 4>> half(n_half);
  std::vector<std::size_t> fill(start.begin(), start.end() - 1);
  for (int f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, k), b = F(f, (k + 1) % 3);
      half[fill[std::min(a, b)]++] = {std::min(a, b), std::max(a, b), f, k};
    }
  for (int v = 0; v < n_vertices; ++v)
    std::sort(half.begin() + static_cast<std::ptrdiff_t>(start[v]),
              half.begin() + static_cast<std::ptrdiff_t>(start[v + 1]));

  EdgeTopology t;
  t.FE.resize(F.rows(), 3);
  std::vector<std::array<int, 4>> edges;  // a, b, f0, f1
  for (std::size_t i = 0; i < half.size();) {
    std::size_t j = i;
    while (j < half.size() && half[j][0] == half[i][0] && half[j][1] == half[i][1]) ++j;
    if (j - i > 2)
      throw TopologyError("non-manifold edge (" + std::to_string(half[i][0]) + ", " +
                          std::to_string(half[i][1]) + "): shared by " + std::to_string(j - i) +
                          " faces");
    const int e = static_cast<int>(edges.size());
    edges.push_back({half[i][0], half[i][1], half[i][2], j - i == 2 ? half[i + 1][2] : -1});
    for (std::size_t h = i; h < j; ++h) t.FE(half[h][2], half[h][3]) = e;
    i = j;
  }
  t.E.resize(static_cast<Eigen::Index>(edges.size()), 2);
  t.EF.resize(static_cast<Eigen::Index>(edges.size()), 2);
  t.vertex_edge_offsets.assign(static_cast<std::size_t>(n_vertices) + 1, 0);
  for (std::size_t e = 0; e < edges.size(); ++e) {
    t.E.row(e) << edges[e][0], edges[e][1];
    t.EF.row(e) << edges[e][2], edges[e][3];
    if (edges[e][0] < n_vertices) ++t.vertex_edge_offsets[edges[e][0] + 1];
  }
  for (int v = 0; v < n_vertices; ++v) t.vertex_edge_offsets[v + 1] += t.vertex_edge_offsets[v];
  return t;
}

std::vector<std::vector<int>> boundary_loops(const Eigen::MatrixXi& F, const EdgeTopology& topo) {
  // next[a] = b for every boundary half-edge a->b in face orientation.
  std::vector<std::pair<int, int>> next;
  for (int f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      if (topo.is_boundary(topo.FE(f, k))) next.emplace_back(F(f, k), F(f, (k + 1) % 3));
  std::sort(next.begin(), next.end());
  auto successor = [&](int a) {
    auto it = std::lower_bound(next.begin(), next.end(), std::make_pair(a, -1));
    return (it != next.end() && it->first == a) ? it->second : -1;
  };
  std::vector<char> used(next.size(), 0);
  std::vector<std::vector<int>> loops;
  for (std::size_t i = 0; i < next.size(); ++i) {
    if (used[i]) continue;
    std::vector<int> loop;
    int v = next[i].first;
    const int start = v;
    while (true) {
      auto it = std::lower_bound(next.begin(), next.end(), std::make_pair(v, -1));
      if (it == next.end() || it->first != v) break;
      const std::size_t idx = static_cast<std::size_t>(it - next.begin());
      if (used[idx]) break;
      used[idx] = 1;
      loop.push_back(v);
      v = successor(v);
      if (v == start || v < 0) break;
    }
    if (!loop.empty()) loops.push_back(std::move(loop));
  }
  std::sort(loops.begin(), loops.end(), [](const auto& a, const auto& b) {
    return *std::min_element(a.begin(), a.end()) < *std::min_element(b.begin(), b.end());
  });
  return loops;
}

Eigen::VectorXd face_areas(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) {
  Eigen::VectorXd A(F.rows());
  for (int f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
    A(f) = 0.5 * (b - a).cross(c - a).norm();
  }
  return A;
}

Eigen::MatrixXd face_normals(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) {
  Eigen::MatrixXd N(F.rows(), 3);
  for (int f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
    Eigen::Vector3d n = (b - a).cross(c - a);
    const double len = n.norm();
    N.row(f) = len > 0 ? Eigen::Vector3d(n / len) : Eigen::Vector3d::Zero();
  }
  return N;
}

Eigen::VectorXd smallest_angles_deg(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) {
  Eigen::VectorXd smallest = Eigen::VectorXd::Constant(F.rows(), 180.0);
  for (int f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d p = V.row(F(f, k));
      const Eigen::Vector3d u = Eigen::Vector3d(V.row(F(f, (k + 1) % 3))) - p;
      const Eigen::Vector3d w = Eigen::Vector3d(V.row(F(f, (k + 2) % 3))) - p;
      const double angle = std::atan2(u.cross(w).norm(), u.dot(w));
      smallest(f) = std::min(smallest(f), angle * 180.0 / std::numbers::pi);
    }
  return smallest;
}

double min_triangle_angle_deg(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F) {
  return F.rows() ? smallest_angles_deg(V, F).minCoeff() : 180.0;
}

int euler_characteristic(const Eigen::MatrixXi& F, int n_vertices) {
  std::vector<char> referenced(static_cast<std::size_t>(n_vertices), 0);
  for (int f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) referenced[F(f, k)] = 1;
  int nv = 0;
  for (char r : referenced) nv += r;
  const EdgeTopology t = edge_topology(F, n_vertices);
  return nv - static_cast<int>(t.E.rows()) + static_cast<int>(F.rows());
}

}  // namespace specquad::mesh
