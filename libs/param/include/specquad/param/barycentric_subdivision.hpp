#pragma once
// The barycentric subdivision of a triangle mesh, on which the Morse-Smale cells live: every
// triangle t is split into six small triangles around its barycentre. The cells of the complex
// are unions of small triangles and its arcs run along their edges (extract-msc's sector_cell).

#include <vector>

#include <Eigen/Core>

#include "specquad/mesh/edge_topology.hpp"

namespace specquad::param {

/// Vertices: the mesh's vertices (0 .. nV-1), then edge midpoints (nV + e), then face
/// barycentres (nV + nE + t). Small triangle s = 6t + 2k + j of face t lies along edge slot k
/// (the edge from F(t,k) to F(t,k+1)): j = 0 is (F(t,k), midpoint, barycentre), j = 1 is
/// (midpoint, F(t,k+1), barycentre); both counter-clockwise like t. Corner i's opposite edge is
/// edge i+1; edge i runs from corner i to corner i+1.
struct BarycentricSubdivision {
  int n_vertices = 0, n_edges = 0, n_faces = 0;
  Eigen::MatrixXd X;              ///< (nV + nE + nF) x 3, in the mesh's coordinates
  Eigen::MatrixXi T;              ///< 6 nF x 3
  Eigen::MatrixXi twin_triangle;  ///< 6 nF x 3: small triangle across edge i, -1 on the boundary
  Eigen::MatrixXi twin_edge;      ///< 6 nF x 3: that triangle's edge index
  Eigen::MatrixXi F;              ///< the mesh's faces (for face coordinates)
  Eigen::VectorXi mesh_edge;      ///< 6 nF: the mesh edge that edge 0 of each small triangle halves
  int edge_vertex(int e) const { return n_vertices + e; }
  int face_vertex(int t) const { return n_vertices + n_edges + t; }
  int n_points() const { return static_cast<int>(X.rows()); }
  int n_triangles() const { return static_cast<int>(T.rows()); }
  /// True if edge i of small triangle s lies on a mesh edge (half of it), namely FE(s/6, k).
  static bool on_mesh_edge(int i) { return i == 0; }
  /// Barycentric coordinates in face s/6 (weights of F(t,0..2)) of the point with weights w on
  /// small triangle s's corners.
  Eigen::Vector3d face_coordinates(int s, const Eigen::Vector3d& w) const;
};

/// The corners (3 s + i: corner i of small triangle s) at each subdivision point, CSR.
struct PointCorners {
  std::vector<int> offsets, corners;
  /// Calls f(corner) for every corner at point x, in increasing order.
  template <class F>
  void for_each(int x, F&& f) const {
    for (int i = offsets[x]; i < offsets[x + 1]; ++i) f(corners[i]);
  }
};
PointCorners point_corners(const BarycentricSubdivision& bs);

/// Builds the subdivision of (V #V x 3, F #F x 3) with its edge topology.
BarycentricSubdivision barycentric_subdivision(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                                               const mesh::EdgeTopology& topo);

}  // namespace specquad::param
