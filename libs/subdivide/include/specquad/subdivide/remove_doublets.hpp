#pragma once
// Doublet removal on the layout quad mesh: an interior vertex of valence 2 whose two quads share
// both of its edges is dissolved, the two quads becoming one.

#include <vector>

#include "specquad/quadmesh/quad_mesh.hpp"

namespace specquad::subdivide {

/// What remove_doublets did.
struct DoubletRemoval {
  int n_removed = 0;  ///< doublet vertices dissolved
  /// Doublets left in the result: their vertex is a curve vertex or a corner, or merging their
  /// quads would give a degenerate quad (a repeated vertex) or one that is already there.
  int n_kept = 0;
  std::vector<int> old_vertex;  ///< per vertex of the result: its index in the input mesh
};

/// Dissolves the doublets of `mesh` (a valid pure quad mesh) until none can be dissolved. A
/// doublet is a vertex v in exactly two quads (v,a,b,c) and (v,c,d,a); they become the one quad
/// (a,b,c,d), with the same orientation, and v is dropped. Vertices that are corners, have a
/// curve id (vertex_curve >= 0) or are an end of a curve edge are never dissolved. Dissolving
/// lowers the valence of a and c, so new doublets are dissolved in turn. On return the vertices
/// are renumbered without gaps (in their old order) and Q, curve_edges, corners and vertex_curve
/// follow; positions, curve edges, curve ids and corners are otherwise unchanged.
DoubletRemoval remove_doublets(quadmesh::QuadMesh& mesh);

}  // namespace specquad::subdivide
