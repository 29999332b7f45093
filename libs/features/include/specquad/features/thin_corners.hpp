#pragma once
// Corners at the element size. A corner is where a curve turns by more than --corner-angle; on a
// scanned mesh a hole's boundary zigzags from triangle to triangle, so measured per edge it turns
// sharply every few edges, and every such "corner" becomes a node of the quad layout: fans of thin
// quads along the hole (docs/DESIGN.md, "Corners at the element size"). A quad mesh sees the curve
// only at the scale of its edges, so an angle corner is kept only if the curve also turns by more
// than the corner angle over a window of that scale, and only the sharpest of the corners within
// one window of each other stays.

#include <vector>

#include <Eigen/Core>

#include "specquad/features/feature_graph.hpp"

namespace specquad::features {

struct CornerThinningReport {
  int n_candidates = 0;  ///< angle corners examined (graph degree 2, one curve kind on both sides)
  int n_removed = 0;     ///< of those, no longer corners
  std::vector<int> removed;  ///< their vertices, ascending (smooth_vertices of later rebuilds)
};

/// Keeps the corners of `graph` that a quad mesh with local edge `window` x 2 can resolve.
/// Corners that are not angle corners (graph degree other than 2, or where a boundary meets a
/// feature curve) always stay. An angle corner v stays if the turning angle between the chords
/// from the curve point at arc length window(v) before v to v and from v to the point at
/// window(v) after v exceeds `corner_angle_deg` (the walk stops early at a vertex of degree other
/// than 2), and no corner kept before it lies closer than window(v) along the curve; candidates
/// are taken sharpest first (ties: lower vertex index). `window` is per vertex (#V, V's units).
/// Returns the graph rebuilt with build_feature_graph, the dropped corners as smooth vertices.
FeatureGraph thin_corners(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                          const FeatureGraph& graph, const Eigen::VectorXd& window,
                          double corner_angle_deg, CornerThinningReport* report = nullptr);

/// Passed as corner_angle_deg to build_feature_graph: no curve vertex turns by more than this, so
/// only graph-degree, kind-change and forced corners are made.
inline constexpr double kNoAngleCorners = 180.0;

}  // namespace specquad::features
