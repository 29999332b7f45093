#pragma once
// Procedural quad meshes for the report's analytic tests: an n x n grid of squares of side h in
// the plane z = 0 (optionally sheared or lifted), and its own triangulation as the input surface.

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "specquad/quadmesh/quad_mesh.hpp"
#include "specquad/report/surface_reference.hpp"

namespace specquad::report::test {

inline int grid_index(int n, int i, int j) {
  return j * (n + 1) + i;
}

/// The grid's vertices: x = h (i + j sin(shear)), y = h j cos(shear), z = lift.
inline Eigen::MatrixXd grid_vertices(int n, double h, double shear = 0, double lift = 0) {
  Eigen::MatrixXd V((n + 1) * (n + 1), 3);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      V.row(grid_index(n, i, j)) << h * (i + j * std::sin(shear)), h * j * std::cos(shear), lift;
  return V;
}

/// The grid's quads, counter-clockwise seen from +z.
inline Eigen::MatrixXi grid_quads(int n) {
  Eigen::MatrixXi Q(n * n, 4);
  for (int j = 0, q = 0; j < n; ++j)
    for (int i = 0; i < n; ++i, ++q)
      Q.row(q) << grid_index(n, i, j), grid_index(n, i + 1, j), grid_index(n, i + 1, j + 1),
          grid_index(n, i, j + 1);
  return Q;
}

/// The grid's boundary edges (one boundary curve per side) and its four corners.
inline void grid_boundary(int n, Eigen::MatrixXi& edges, Eigen::VectorXi& curve,
                          Eigen::VectorXi& corners) {
  edges.resize(4 * n, 2);
  curve.resize(4 * n);
  for (int i = 0, e = 0; i < n; ++i) {
    const int rows[4][2] = {{grid_index(n, i, 0), grid_index(n, i + 1, 0)},
                            {grid_index(n, n, i), grid_index(n, n, i + 1)},
                            {grid_index(n, i, n), grid_index(n, i + 1, n)},
                            {grid_index(n, 0, i), grid_index(n, 0, i + 1)}};
    for (int s = 0; s < 4; ++s, ++e) {
      edges.row(e) << rows[s][0], rows[s][1];
      curve[e] = s;
    }
  }
  corners.resize(4);
  corners << grid_index(n, 0, 0), grid_index(n, n, 0), grid_index(n, n, n), grid_index(n, 0, n);
}

/// The quad mesh of the grid with its boundary as four boundary curves.
inline quadmesh::QuadMesh grid_quad_mesh(int n, double h, double shear = 0, double lift = 0) {
  quadmesh::QuadMesh m;
  m.V = grid_vertices(n, h, shear, lift);
  m.Q = grid_quads(n);
  grid_boundary(n, m.curve_edges, m.curve_edge_curve, m.corners);
  m.curve_kind.assign(4, quadmesh::CurveKind::Boundary);
  m.vertex_curve = Eigen::VectorXi::Constant(m.V.rows(), -1);
  for (Eigen::Index e = 0; e < m.curve_edges.rows(); ++e)
    for (int k = 0; k < 2; ++k) m.vertex_curve[m.curve_edges(e, k)] = m.curve_edge_curve[e];
  return m;
}

/// The grid (unsheared, z = 0) triangulated (each square split along a diagonal), uniform r = 1,
/// its boundary as curves.
inline SurfaceReference grid_surface(int n, double h) {
  SurfaceReference s;
  s.V = grid_vertices(n, h);
  const Eigen::MatrixXi Q = grid_quads(n);
  s.F.resize(2 * Q.rows(), 3);
  for (Eigen::Index q = 0; q < Q.rows(); ++q) {
    s.F.row(2 * q) << Q(q, 0), Q(q, 1), Q(q, 2);
    s.F.row(2 * q + 1) << Q(q, 0), Q(q, 2), Q(q, 3);
  }
  s.r = Eigen::VectorXd::Ones(s.V.rows());
  grid_boundary(n, s.curve_edges, s.curve_edge_curve, s.corners);
  s.curve_kind.assign(4, quadmesh::CurveKind::Boundary);
  return s;
}

}  // namespace specquad::report::test
