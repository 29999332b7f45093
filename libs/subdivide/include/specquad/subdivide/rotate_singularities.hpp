#pragma once
// Fewer irregular vertices in the layout quad mesh by edge rotations. The layout's irregular
// vertices are the QE's extrema with other than four arcs; most come as valence 3-5 pairs next to
// each other, and two such pairs, or a pair and a lone irregular vertex, often cancel when one or
// two edges between them turn. An edge rotation takes the two quads (p, q, a, b) and (q, p, c, d)
// on an edge (p, q), a hexagon p c d q a b, and re-splits it along the diagonal (c, a) or (d, b):
// p and q lose an edge, the diagonal's ends gain one. Vertex positions are then smoothed around the
// change and projected back onto the input, and the change is kept only if every quad near it
// keeps a usable shape.

#include <Eigen/Core>

#include "specquad/quadmesh/quad_mesh.hpp"
#include "specquad/subdivide/catmull_clark.hpp"

namespace specquad::subdivide {

struct SingularityRotationOptions {
  int depth = 2;  ///< edge rotations per sequence tried around each irregular vertex (1 to 3)
  /// A sequence is kept only if every quad it reshapes (its quads and those around the vertices
  /// it smooths) has a scaled Jacobian of at least this after smoothing, ...
  double min_quality = 0.3;
  /// ... and they are no further from the input surface than before, nor the surface under them
  /// further from them, by more than this fraction of their mean edge length.
  double surface_slack = 0.01;
  /// ... and, for the longer search's sequences, their largest aspect ratio (longest / shortest
  /// edge) is at most this or what it was.
  double max_aspect_ratio = 3.0;
  int max_tries = 8;    ///< sequences tried on the geometry per vertex, best first
  int max_sweeps = 10;  ///< passes over the irregular vertices, until one keeps nothing
  /// The longer search (rotate_singularities): rotations per sequence (0: none), ...
  int travel_depth = 6;
  int travel_rings = 5;      ///< ... within this many edges of the vertex it starts from, ...
  int travel_states = 4000;  ///< ... and at most this many states per level
  int travel_tries = 4;      ///< sequences of the longer search tried on the geometry per vertex
};

struct SingularityRotation {
  int n_before = 0;     ///< irregular vertices before (corners not counted; see irregularity)
  int n_after = 0;      ///< and after
  int n_sequences = 0;  ///< sequences kept
  int n_rotations = 0;  ///< edge rotations in them
  int n_sweeps = 0;     ///< passes made
  int n_travels = 0;    ///< sequences of the longer search kept (counted in n_sequences too)
};

/// What an irregular vertex costs: 0 if its valence is regular (4 edges inside the surface, on a
/// feature curve too; 3 on the boundary) or it is a corner (whose valence its angle decides), else
/// 16 plus the squared difference. The vertices where it is > 0 are mesh-report's singularities:
/// the sum counts them first, and among equal counts prefers valences near regular (a valence-6
/// vertex costs more than a 5). rotate_singularities lowers the sum.
int irregularity(int valence, bool on_boundary, bool corner);

/// Lowers the mesh's total irregularity by sequences of edge rotations. For each irregular vertex
/// in index order, every sequence of at most o.depth rotations of edges within two edges of it is
/// tried: no curve edge turns, no corner gains or loses an edge, p and q keep at least three edges,
/// the new diagonal must not be an edge already. The sequences that lower the irregularity are
/// then tried on the geometry, the best first (the first found among equals), at most
/// o.max_tries: the vertices of its quads that are neither corners nor on a curve move three times
/// halfway to the mean of the points that would make each of their quads a parallelogram, each
/// projected onto the input, and the first sequence whose quads pass o.min_quality and
/// o.surface_slack (above) is kept; if none does, the vertex is left as it is. Sweeps repeat until
/// one keeps nothing or o.max_sweeps. Then a longer search lets an irregular pair travel to its
/// partner: from each irregular vertex, breadth first, sequences of up to o.travel_depth
/// rotations of the edges of the quads at irregular vertices within o.travel_rings edges of it,
/// every rotation but the last leaving the number of irregular vertices as it was (states with
/// the same irregular vertices and valences are visited once) and the last lowering it; the
/// shortest (best first among equal lengths, at most o.travel_tries) are tried on the geometry
/// as above, with the aspect-ratio test too, and sweeps repeat as before. `mesh` is in the target's
/// coordinates and on the input; its vertices, curves and corners are unchanged, Q and V change.
SingularityRotation rotate_singularities(const ProjectionTarget& target, quadmesh::QuadMesh& mesh,
                                         const SingularityRotationOptions& o = {});

}  // namespace specquad::subdivide
