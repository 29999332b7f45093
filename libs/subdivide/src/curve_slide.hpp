#pragma once
// One curve vertex's trial moves along its curve, judged by the scaled Jacobians of the quads
// they change (balance_curve_chords, align_curve_vertices).

#include <vector>

#include <Eigen/Core>

#include "specquad/subdivide/catmull_clark.hpp"

namespace specquad::subdivide::detail {

/// Per vertex of a quad mesh: whether it is a corner, and the quads around it.
struct VertexNeighbourhoods {
  std::vector<char> corner;
  std::vector<std::vector<int>> quads;
};

/// The corners and vertex quads of `m`.
VertexNeighbourhoods vertex_neighbourhoods(const quadmesh::QuadMesh& m);

/// Trial placements of curve vertex v, alone or with its interior edge neighbours (the
/// followers: not on a curve, not corners) following part of the way. Every quad around v or a
/// follower is judged against its scaled Jacobian when the slide began.
class CurveSlide {
 public:
  /// `around`: vertex_neighbourhoods(m). The mesh is held by reference and changed by place()
  /// and restore_kept().
  CurveSlide(const ProjectionTarget& target, quadmesh::QuadMesh& m,
             const VertexNeighbourhoods& around, int v, double min_quality);

  /// Puts v at x (a point of its curve) and each follower at the surface point closest to its
  /// start plus `drag` times v's move (drag 0: followers stay). True if no judged quad became
  /// inverted and each keeps at least min(its scaled Jacobian at the start, min_quality). The
  /// mesh is left so either way.
  bool place(const Eigen::Vector3d& x, double drag);

  /// Records the current placement as the one restore_kept() returns to (initially the start).
  void keep();

  /// Puts v and its followers back at the kept placement.
  void restore_kept();

 private:
  const ProjectionTarget& target_;
  quadmesh::QuadMesh& m_;
  int v_;
  double min_quality_;
  std::vector<int> followers_, judged_;
  std::vector<double> before_;
  Eigen::Vector3d start_, kept_;
  std::vector<Eigen::Vector3d> follower_start_, follower_kept_;
};

}  // namespace specquad::subdivide::detail
