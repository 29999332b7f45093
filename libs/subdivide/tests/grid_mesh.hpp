#pragma once
// Small quad meshes for the subdivide tests.

#include <array>
#include <vector>

#include <algorithm>

#include "specquad/quadmesh/quad_mesh.hpp"
#include "specquad/spatial/closest_point.hpp"
#include "specquad/subdivide/catmull_clark.hpp"
#include "specquad/subdivide/untangle.hpp"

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

/// The square [0, side]^2 in the plane z = 0 as two triangles, with its four sides as one closed
/// curve (curve 0): the surface under grid(side), ready to project onto.
struct SquareTarget {
  spatial::TriangleQuery surface;
  ProjectionTarget target;
  explicit SquareTarget(double side = 3)
      : surface(
            (Eigen::MatrixXd(4, 3) << 0, 0, 0, side, 0, 0, side, side, 0, 0, side, 0).finished(),
            (Eigen::MatrixXi(2, 3) << 0, 1, 2, 0, 2, 3).finished()),
        target{&surface, (Eigen::MatrixXi(4, 2) << 0, 1, 1, 2, 2, 3, 3, 0).finished(),
               Eigen::VectorXi::Zero(4)} {}
  SquareTarget(const SquareTarget&) = delete;
  SquareTarget& operator=(const SquareTarget&) = delete;
};

/// A strip of three quads (k, k+1, k+5, k+4), k = 0..2, at the rows of `V` (8 x 3): vertices 0..3
/// run along curve 0 (a boundary), 4..7 opposite them; corners 0, 3, 4, 7.
inline quadmesh::QuadMesh three_quad_strip(const Eigen::MatrixXd& V) {
  quadmesh::QuadMesh m;
  m.V = V;
  m.Q.resize(3, 4);
  for (int k = 0; k < 3; ++k) m.Q.row(k) << k, k + 1, k + 5, k + 4;
  m.curve_edges.resize(3, 2);
  m.curve_edges << 0, 1, 1, 2, 2, 3;
  m.curve_edge_curve = Eigen::VectorXi::Zero(3);
  m.curve_kind = {quadmesh::CurveKind::Boundary};
  m.corners.resize(4);
  m.corners << 0, 3, 4, 7;
  m.vertex_curve = Eigen::VectorXi::Constant(8, -1);
  m.vertex_curve.head(4).setZero();
  return m;
}

/// The scaled Jacobians of every quad of m.
inline std::vector<double> quad_qualities(const quadmesh::QuadMesh& m) {
  std::vector<double> s;
  for (Eigen::Index q = 0; q < m.Q.rows(); ++q)
    s.push_back(scaled_jacobian(m, static_cast<int>(q)));
  return s;
}

/// Whether every quad of m keeps a scaled Jacobian of at least min(before[q], floor).
inline bool keeps_quality(const quadmesh::QuadMesh& m, const std::vector<double>& before,
                          double floor) {
  const std::vector<double> now = quad_qualities(m);
  for (std::size_t q = 0; q < now.size(); ++q)
    if (now[q] < std::min(before[q], floor) - 1e-12) return false;
  return true;
}

}  // namespace specquad::subdivide::test
