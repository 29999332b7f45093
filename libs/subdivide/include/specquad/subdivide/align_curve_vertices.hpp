#pragma once
// Curve vertices slide along their curves to where the straight edges of the quad mesh lie on
// the boundary and feature curves (mesh-report's feature alignment): on a curve that bends at
// the input's polyline vertices, a chord whose ends sit on two bends follows it exactly, while a
// chord that cuts a bend strays along all its length.

#include "specquad/subdivide/catmull_clark.hpp"

namespace specquad::subdivide {

struct CurveAlignment {
  int n_moves = 0;              ///< curve vertices moved
  double aligned_before = 1.0;  ///< curve_alignment before the slides
  double aligned_after = 1.0;   ///< and after
};

/// Fraction of the curve length covered by `m`'s curve edges that lies within 1% of the edge's
/// length from the edge standing for it (the curve between the edge's ends): mesh-report's
/// feature alignment, measured against each edge's own stretch of curve.
double curve_alignment(const ProjectionTarget& target, const quadmesh::QuadMesh& m);

/// For every chain of curve vertices between two fixed vertices (corners, vertices where curves
/// meet, or one chosen vertex of a closed curve without corners), chooses new arc-length
/// positions by dynamic programming that maximise the curve length within 1% of its chord,
/// less a small charge for moving (0.01 per unit of arc length moved), each vertex choosing
/// among its own position and the input polyline's vertices within 0.4 of its curve edges either
/// side (so that the order along the curve stays). A new chord may stray from the curve by no
/// more than 1% of its length or the largest gap of the old chords next to it, so the largest
/// chord gap never grows. Each vertex then moves there alone, or with
/// its interior edge neighbours following half-way; a move is kept only if no quad it changes
/// becomes inverted and each keeps a scaled Jacobian of at least min(its value before,
/// `min_quality`). Vertices that cannot move stay fixed in the next of at most `max_rounds`
/// rounds. `m` is in the target's coordinates; its curve vertices are on the target's curves.
CurveAlignment align_curve_vertices(const ProjectionTarget& target, quadmesh::QuadMesh& m,
                                    double min_quality = 0.5, int max_rounds = 3);

}  // namespace specquad::subdivide
