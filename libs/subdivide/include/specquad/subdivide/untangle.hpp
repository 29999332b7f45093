#pragma once
// A last, local repair of the final mesh: vertices of inverted or badly shaped quads move towards
// the point that makes each of their quads a parallelogram, projected back onto the input surface
// (curve vertices onto their curve, corners fixed), or towards the average of its neighbours, or
// (while a quad around it is inverted or below the threshold) by a small pattern search in the
// plane of its quads; a
// move is kept only if it improves the quads around the vertex: fewer inverted ones, or as many
// and a better worst scaled Jacobian.

#include "specquad/subdivide/catmull_clark.hpp"

namespace specquad::subdivide {

/// Scaled Jacobian of quad q: the smallest over its corners of the normalised cross product of
/// the corner's two edges, projected on the quad's normal (cross product of its diagonals).
/// 1 for a square, <= 0 for an inverted corner.
double scaled_jacobian(const quadmesh::QuadMesh& m, int q);

/// Scaled Jacobian figures of a whole mesh, the ones the two orders are judged by.
struct MeshQuality {
  int n_inverted = 0;  ///< quads with scaled Jacobian <= 0
  double worst = 1.0;  ///< the smallest scaled Jacobian
  double p01 = 1.0;    ///< the 1st percentile (the value at index floor(0.01 (n - 1)), sorted)
};

/// The figures of `m` (no quads: all defaults).
MeshQuality mesh_quality(const quadmesh::QuadMesh& m);

struct UntangleResult {
  int n_moves = 0;            ///< accepted vertex moves
  int iterations = 0;         ///< sweeps done
  double min_before = 0.0;    ///< worst scaled Jacobian before
  double min_after = 0.0;     ///< and after
  int n_inverted_before = 0;  ///< quads with scaled Jacobian <= 0
  int n_inverted_after = 0;
  int n_patches = 0;  ///< patches around quads still below the threshold moved together
};

/// The last step of untangle: around each quad still below `threshold` (worst first), the free
/// vertices of the quads sharing a vertex with it move together, by a pattern search on a soft
/// minimum of their quads' scaled Jacobians, each projected back onto the input. A patch's moves
/// are kept only if its worst quad is better and no more of its quads are inverted, so the
/// mesh's worst quad never gets worse. Returns the patches kept. `m` is in the target's
/// coordinates; corners stay put.
int optimise_patches(const ProjectionTarget& target, quadmesh::QuadMesh& m, double threshold);

/// Sweeps (at most `max_sweeps` each) over the vertices of quads whose scaled Jacobian is below
/// `threshold`, then over those of quads below `threshold` + 0.1. A restrained sweep keeps a move
/// that makes no quad less inverted only if it takes the vertex's quads (their centres and the
/// midpoints of its edges) no further from the input surface than they were, or than 1% of
/// their edges. Two orders are run from the same start: restrained, free, restrained at + 0.1;
/// and free, restrained at + 0.1. The first is kept unless it leaves more quads inverted
/// or its worst scaled Jacobian is lower by more than 0.01. Then optimise_patches, and at most 4
/// restrained sweeps over the vertices of quads below 0.75. No move (here or in
/// optimise_patches) leaves an edge at a moved vertex shorter than 5% of the mean of its edges
/// before the move, or than its shortest edge then if that was shorter: the scaled Jacobian
/// cannot see an edge collapse. `m` is in the coordinates of the projection target.
UntangleResult untangle(const ProjectionTarget& target, quadmesh::QuadMesh& m,
                        double threshold = 0.3, int max_sweeps = 20);

/// untangle(target, m, threshold, max_sweeps) with every curve vertex (vertex_curve >= 0) held in
/// place like the corners: only interior vertices move. For after the curve vertices have slid
/// to where they should be (balance_curve_chords, align_curve_vertices), to reshape the quads
/// the slides sheared without undoing them.
UntangleResult untangle_with_curves_held(const ProjectionTarget& target, quadmesh::QuadMesh& m,
                                         double threshold = 0.3, int max_sweeps = 20);

}  // namespace specquad::subdivide
