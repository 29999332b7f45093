#pragma once
// Doublet removal on the layout quad mesh: an interior vertex of valence 2 whose two quads share
// both of its edges is dissolved, the two quads becoming one. A doublet on a curve cannot go (its
// two edges are curve edges); each of its quads instead takes a neighbour's edge, rotated to end
// at the vertex.

#include <vector>

#include "specquad/quadmesh/quad_mesh.hpp"

namespace specquad::subdivide {

/// What remove_doublets did.
struct DoubletRemoval {
  int n_removed = 0;  ///< doublet vertices dissolved (off the curves)
  /// Doublets dissolved at a free curve end (a corner where one feature curve ends inside the
  /// surface, with one curve edge and one interior edge): the curve loses that last edge.
  int n_curve_ends_removed = 0;
  /// Doublets left in the result: their vertex is a curve vertex or a corner, or merging their
  /// quads would give a degenerate quad (a repeated vertex) or one that is already there.
  int n_kept = 0;
  /// Curve doublets opened by open_curve_doublets (vertices), and the edge rotations that did it
  /// (at most two per vertex).
  int n_curve_opened = 0;
  int n_rotations = 0;
  std::vector<int> old_vertex;  ///< per vertex of the result: its index in the input mesh
};

/// Dissolves the doublets of `mesh` (a valid pure quad mesh) until none can be dissolved. A
/// doublet is a vertex v in exactly two quads (v,a,b,c) and (v,c,d,a); they become the one quad
/// (a,b,c,d), with the same orientation, and v is dropped. Vertices that are corners, have a
/// curve id (vertex_curve >= 0) or are an end of a curve edge are never dissolved, except a corner
/// at which exactly one curve edge ends (a feature curve's free end): there the two quads share
/// both of the corner's edges and fold over each other or meet at about 180 degrees, so it is
/// dissolved too when the merged quad's scaled Jacobian beats the worse of the two; its curve
/// edge is dropped and that edge's other end becomes a corner in its place (never dissolved in
/// turn). Dissolving
/// lowers the valence of a and c, so new doublets are dissolved in turn. On return the vertices
/// are renumbered without gaps (in their old order) and Q, curve_edges, corners and vertex_curve
/// follow; positions, curve edges, curve ids and corners are otherwise unchanged. Then the curve
/// doublets are opened (open_curve_doublets); n_kept counts the doublets left after both.
DoubletRemoval remove_doublets(quadmesh::QuadMesh& mesh);

/// Opens every doublet at a curve vertex v that is not a corner (both quads around v have a corner
/// of about 180 degrees there, where the curve runs straight, and no vertex move can open it): on
/// each side of the curve, the quad (v,a,b,c) and its neighbour across (a,b) or (b,c) form a
/// hexagon whose shared edge is rotated to the diagonal from v, so that the two quads become
/// (v, h1, h2, h3) and (v, h3, h4, h5) and v gains an edge on that side. Of the two neighbours the
/// one whose new quads have the better worst scaled Jacobian is taken, and only if that beats
/// the worst of the two old quads; the edge given up must not be a curve edge, its ends must keep
/// at least three quads, and the new quads must have four different vertices and not be quads
/// already. Vertices, curves and corners are unchanged; only Q changes. Adds to `r`'s
/// n_curve_opened (vertices with at least one rotation) and n_rotations.
void open_curve_doublets(quadmesh::QuadMesh& mesh, DoubletRemoval& r);

}  // namespace specquad::subdivide
