#pragma once
// A discrete gradient (Forman) of a vertex function on a triangle mesh, built from lower stars
// (Robins, Wood & Sheppard 2011) and stratified by the boundary and feature curves: curve vertices
// and curve edges are paired only among themselves (a 1D gradient along each curve, computed
// first), so every descending path that reaches a curve runs along it, no ascending path crosses
// a curve, and each curve is a chain of separatrices. Corners are never paired: they are minima.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "specquad/mesh/edge_topology.hpp"

namespace specquad::msc {

/// The cell complex of a manifold triangle mesh: vertices, edges E (with incident faces EF), and
/// faces F (with their edges FE), plus which edges lie on curves and which vertices are corners.
struct MeshComplex {
  Eigen::MatrixXi F;               ///< #F x 3
  mesh::EdgeTopology topo;         ///< E, EF, FE
  std::vector<char> curve_edge;    ///< #E: edge lies on a boundary or feature curve
  std::vector<char> curve_vertex;  ///< #V: vertex lies on a curve
  std::vector<char> corner;        ///< #V: corner vertex (forced minimum)
  /// Corners given to mesh_complex where a curve ends inside the surface (one curve edge): kept as
  /// curve vertices, not forced minima.
  int n_free_curve_ends = 0;
  std::vector<int> edge_curve;  ///< #E: curve id of a curve edge (-1 if unknown or none)
  int n_vertices() const { return static_cast<int>(curve_vertex.size()); }
  int n_edges() const { return static_cast<int>(topo.E.rows()); }
  int n_faces() const { return static_cast<int>(F.rows()); }
  /// The endpoint of edge e that is not v.
  int other_vertex(int e, int v) const { return topo.E(e, 0) == v ? topo.E(e, 1) : topo.E(e, 0); }
  /// The face across edge e from face f, or -1.
  int other_face(int e, int f) const { return topo.EF(e, 0) == f ? topo.EF(e, 1) : topo.EF(e, 0); }
};

/// Builds the complex. curve_edges is #C x 2 (vertex pairs) with curve ids curve_ids (#C, or
/// empty), corners lists corner vertices (those with a single curve edge become free curve ends,
/// see MeshComplex::n_free_curve_ends). Throws TopologyError for a non-manifold mesh,
/// InvalidInput if a curve pair is not an edge.
MeshComplex mesh_complex(const Eigen::MatrixXi& F, int n_vertices,
                         const Eigen::MatrixXi& curve_edges, const std::vector<int>& corners,
                         const std::vector<int>& curve_ids = {});

/// The gradient pairs. -1 means "not paired"; a cell that is not paired is critical.
struct DiscreteGradient {
  std::vector<int> vertex_edge;  ///< #V: edge paired with the vertex
  std::vector<int> edge_vertex;  ///< #E: vertex paired with the edge
  std::vector<int> edge_face;    ///< #E: face paired with the edge
  std::vector<int> face_edge;    ///< #F: edge paired with the face
  bool vertex_critical(int v) const { return vertex_edge[v] < 0; }
  bool edge_critical(int e) const { return edge_vertex[e] < 0 && edge_face[e] < 0; }
  bool face_critical(int f) const { return face_edge[f] < 0; }
};

/// The simulation-of-simplicity total order: rank[v] is v's position when vertices are sorted by
/// (f, index). Every later comparison uses ranks, never raw values.
std::vector<int> vertex_ranks(const Eigen::VectorXd& f);

/// The stratified lower-star gradient of f (#V) on the complex (see the file comment).
DiscreteGradient discrete_gradient(const MeshComplex& complex, const std::vector<int>& rank);

}  // namespace specquad::msc
