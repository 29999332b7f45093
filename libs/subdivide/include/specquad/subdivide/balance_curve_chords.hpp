#pragma once
// Curve vertices slide along their curves so that the straight edges of the quad mesh stray less
// from the boundary and feature curves they stand for (the Hausdorff distance of a quad mesh with
// exact curves is often one long chord across a bend).

#include "specquad/subdivide/catmull_clark.hpp"

namespace specquad::subdivide {

struct ChordBalance {
  int n_moves = 0;              ///< accepted slides
  double max_gap_before = 0.0;  ///< largest distance from a curve to its edge's chord
  double max_gap_after = 0.0;   ///< (target coordinates)
};

/// Largest distance from the curve between two consecutive curve vertices to the straight edge
/// joining them, over all curve edges of `m` (0 if none can be measured). The curves are the
/// polylines of `target.curve_edges`; a curve that branches is not measured.
double max_curve_chord_gap(const ProjectionTarget& target, const quadmesh::QuadMesh& m);

/// Sweeps (at most `max_sweeps`) over the curve vertices that are not corners and have two curve
/// edges on their own curve. Where one of its two chords strays from the curve by more than 3%
/// of the edges' mean length, the vertex slides along its curve, between its two curve
/// neighbours, to lower the larger gap (pattern search on arc length, from a quarter of the span
/// down to 1/64) until both are within 1%; alone, or with its interior edge neighbours following
/// half-way (projected onto the surface). A slide is kept only if no quad it changes becomes
/// inverted and each keeps a scaled Jacobian of at least min(its value before, `min_quality`).
/// Curve vertices land exactly on the input curve. `m` is in the target's coordinates.
ChordBalance balance_curve_chords(const ProjectionTarget& target, quadmesh::QuadMesh& m,
                                  double min_quality = 0.5, int max_sweeps = 10);

}  // namespace specquad::subdivide
