#pragma once
// Edge connectivity of a manifold triangle mesh (libigl's edge_topology, made deterministic).

#include <vector>

#include <Eigen/Core>

namespace specquad::mesh {

/// Unique undirected edges and their incident faces.
struct EdgeTopology {
  Eigen::MatrixXi E;   ///< #E x 2, E(e,0) < E(e,1), rows sorted lexicographically
  Eigen::MatrixXi EF;  ///< #E x 2 incident faces; EF(e,1) = -1 on a boundary edge
  Eigen::MatrixXi FE;  ///< #F x 3: FE(f,k) is the edge from F(f,k) to F(f,(k+1)%3)
  /// Index of edge (a,b) in E (either order), or -1 if it is not an edge.
  int find(int a, int b) const;
  /// True if edge e has one incident face.
  bool is_boundary(int e) const { return EF(e, 1) < 0; }
  std::vector<int> vertex_edge_offsets;  ///< CSR over vertices: edges whose smaller end is v
};

/// Builds the edge topology of F (#F x 3). Throws TopologyError naming the edge if an edge has
/// more than two incident faces.
EdgeTopology edge_topology(const Eigen::MatrixXi& F, int n_vertices);

/// Boundary loops as ordered vertex cycles (each loop lists every vertex once, oriented along
/// the faces' orientation), sorted by their smallest vertex index.
std::vector<std::vector<int>> boundary_loops(const Eigen::MatrixXi& F, const EdgeTopology& topo);

/// Per-face areas (#F), and face unit normals (#F x 3; zero for zero-area faces).
Eigen::VectorXd face_areas(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F);
Eigen::MatrixXd face_normals(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F);

/// Each triangle's smallest interior angle (#F), in degrees.
Eigen::VectorXd smallest_angles_deg(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F);

/// Smallest interior angle over all triangles, in degrees (180 for no triangles).
double min_triangle_angle_deg(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F);

/// V - E + F counting only referenced vertices.
int euler_characteristic(const Eigen::MatrixXi& F, int n_vertices);

}  // namespace specquad::mesh
