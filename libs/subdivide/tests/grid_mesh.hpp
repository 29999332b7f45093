#pragma once
// Small quad meshes for the subdivide tests.

#include <array>
#include <vector>

#include "specquad/quadmesh/quad_mesh.hpp"

namespace specquad::subdivide::test {

/// An n x n grid of unit squares in the plane z = 0 with its boundary as curve 0 and the four
/// corners as corners.
inline quadmesh::QuadMesh grid(int n) {
  quadmesh::QuadMesh m;
  m.V.resize((n + 1) * (n + 1), 3);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.V.row(j * (n + 1) + i) << i, j, 0;
  m.Q.resize(n * n, 4);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int v = j * (n + 1) + i;
      m.Q.row(j * n + i) << v, v + 1, v + n + 2, v + n + 1;
    }
  std::vector<std::array<int, 2>> e;
  for (int i = 0; i < n; ++i) {
    e.push_back({i, i + 1});
    e.push_back({n * (n + 1) + i, n * (n + 1) + i + 1});
    e.push_back({i * (n + 1), (i + 1) * (n + 1)});
    e.push_back({i * (n + 1) + n, (i + 1) * (n + 1) + n});
  }
  m.curve_edges.resize(static_cast<Eigen::Index>(e.size()), 2);
  for (std::size_t k = 0; k < e.size(); ++k) m.curve_edges.row(k) << e[k][0], e[k][1];
  m.curve_edge_curve = Eigen::VectorXi::Zero(static_cast<Eigen::Index>(e.size()));
  m.curve_kind = {quadmesh::CurveKind::Boundary};
  m.corners.resize(4);
  m.corners << 0, n, n * (n + 1), (n + 1) * (n + 1) - 1;
  m.vertex_curve = Eigen::VectorXi::Constant(m.V.rows(), -1);
  for (const auto& x : e) m.vertex_curve(x[0]) = m.vertex_curve(x[1]) = 0;
  return m;
}

/// The square [0, 3]^2 in the plane z = 0 as two triangles, with its four sides as one closed
/// curve: the surface under grid(3).
struct SquareSurface {
  Eigen::MatrixXd V;
  Eigen::MatrixXi F;
  Eigen::MatrixXi sides;  ///< curve edges (curve 0)
};

inline SquareSurface square_surface() {
  SquareSurface s;
  s.V.resize(4, 3);
  s.V << 0, 0, 0, 3, 0, 0, 3, 3, 0, 0, 3, 0;
  s.F.resize(2, 3);
  s.F << 0, 1, 2, 0, 2, 3;
  s.sides.resize(4, 2);
  s.sides << 0, 1, 1, 2, 2, 3, 3, 0;
  return s;
}

}  // namespace specquad::subdivide::test
