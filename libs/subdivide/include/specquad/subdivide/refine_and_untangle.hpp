#pragma once
// The last steps of subdivide: Catmull-Clark levels with projection onto the input surface,
// untangling, in whichever of two orders gives the better mesh, and the curve vertices' slides
// along their curves.

#include "specquad/subdivide/align_curve_vertices.hpp"
#include "specquad/subdivide/balance_curve_chords.hpp"
#include "specquad/subdivide/untangle.hpp"

namespace specquad::subdivide {

struct RefineOptions {
  int levels = 0;            ///< Catmull-Clark levels
  int max_sweeps = 20;       ///< untangle's sweeps per pass; 0: no untangling
  bool align_curves = true;  ///< slide curve vertices onto the curves' bends (align_curve_vertices)
  bool balance_chords = true;  ///< slide curve vertices along their curves (balance_curve_chords)
  double chord_quality = 0.5;  ///< balance_curve_chords' min_quality
  double align_quality = 0.7;  ///< align_curve_vertices' min_quality
};

struct RefinedMesh {
  quadmesh::QuadMesh mesh;
  CurveAlignment alignment;        ///< curve vertices slid onto the curves' bends (finest level)
  ChordBalance chords;             ///< curve vertices slid along their curves (finest level)
  UntangleResult untangled;        ///< the untangling before the slides
  UntangleResult settled;          ///< after them, curve vertices held (untangle_with_curves_held)
  double projection_move = 0.0;    ///< largest move of a new vertex onto the input
  bool untangled_between = false;  ///< whether the kept order untangled before every level
};

/// `o.levels` Catmull-Clark levels of `coarse` (each projected onto `target`), then untangle(...,
/// 0.3, o.max_sweeps), then (with o.balance_chords) balance_curve_chords(..., o.chord_quality),
/// (with o.align_curves) align_curve_vertices(..., o.align_quality) and (with max_sweeps > 0)
/// untangle_with_curves_held(..., 0.3, o.max_sweeps).
/// With levels > 0 and max_sweeps > 0 this is done twice from the same start: untangling before
/// every level as well, and only at the end. Untangling the coarse mesh first opens cells
/// squeezed at corners that the finer mesh inherits (beetle at one level: worst scaled Jacobian
/// 0.006 -> 0.33); untangling only at the end lets each fine vertex find its own place (bunny
/// 0.36 against 0.23). The one kept has fewer inverted quads, else a worst scaled Jacobian
/// higher by more than 0.01, else the higher 1st percentile (ties: only at the end). `coarse` is
/// in the target's coordinates and already on the input.
RefinedMesh refine_and_untangle(const ProjectionTarget& target, const quadmesh::QuadMesh& coarse,
                                const RefineOptions& o);

}  // namespace specquad::subdivide
