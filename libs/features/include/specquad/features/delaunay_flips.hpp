#pragma once
// Edge flips that make a refined triangulation Delaunay where the surface is flat.
//
// Longest-edge bisection leaves vertices of valence 4 and 8 in regular patterns; on such meshes
// the cotangent Laplacian is a less consistent approximation of the Laplace-Beltrami operator
// (docs/DESIGN.md, "Refinement") and quadratic fits at valence-4 vertices need larger stencils. An
// edge between two coplanar triangles can be flipped without changing the surface, so every such
// edge that is not locally Delaunay is flipped (Lawson's algorithm restricted to flat regions).

#include <cstdint>

#include <Eigen/Core>

namespace specquad::features {

struct FlipOptions {
  /// Two triangles count as coplanar if their normals differ by at most this angle (radians):
  /// flipping their common edge moves the surface by at most about angle * edge length / 4.
  double max_normal_angle = 1e-9;
};

/// Flips, in place, every edge of F that (1) has two faces, (2) is not in `curve_edges`
/// (#C x 2 vertex pairs), (3) lies between coplanar triangles, (4) is not locally Delaunay (the
/// two angles opposite it sum to more than pi), and (5) is longer than the other diagonal, until
/// none is left. V is not changed; face orientation is kept; the number of faces, edges and the
/// Euler characteristic do not change. Condition (5) keeps the longest edge of the mesh from
/// growing, so the refinement's edge-length bound still holds. Deterministic (edges are processed
/// in an order that depends only on V and F). Returns the number of flips.
std::int64_t flip_flat_edges_to_delaunay(const Eigen::MatrixXd& V, Eigen::MatrixXi& F,
                                         const Eigen::MatrixXi& curve_edges,
                                         const FlipOptions& options = {});

}  // namespace specquad::features
