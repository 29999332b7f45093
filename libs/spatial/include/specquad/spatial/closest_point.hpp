#pragma once
// Closest points on triangles and segments, and a triangle mesh ready for closest-point queries.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "specquad/spatial/aabb_tree.hpp"

namespace specquad::spatial {

/// The point of triangle (a, b, c) closest to p, with its barycentric weights (wa, wb, wc).
Eigen::Vector3d closest_point_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                          const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                                          Eigen::Vector3d* bary = nullptr);

/// Squared distance from p to the segment [a, b] (a point if a == b).
double squared_distance_to_segment(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                   const Eigen::Vector3d& b);

/// The answer of a closest-point query on a triangle mesh.
struct SurfaceHit {
  int face = -1;                                    ///< triangle index, -1 if the mesh is empty
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< closest point
  Eigen::Vector3d bary = Eigen::Vector3d::Zero();   ///< its barycentric weights in F(face, :)
  double distance = 0;                              ///< |query - point|, units of V
};

/// A triangle mesh (V, F copied) with an AABB tree over its triangles.
class TriangleQuery {
 public:
  TriangleQuery(Eigen::MatrixXd V, Eigen::MatrixXi F);
  /// The closest point on the mesh to p. `hint` (a face, or -1) only speeds the search up.
  SurfaceHit closest(const Eigen::Vector3d& p, int hint = -1) const;
  const Eigen::MatrixXd& V() const { return V_; }
  const Eigen::MatrixXi& F() const { return F_; }

 private:
  double squared_distance(int face, const Eigen::Vector3d& p) const;
  Eigen::MatrixXd V_;
  Eigen::MatrixXi F_;
  AabbTree tree_;
};

}  // namespace specquad::spatial
