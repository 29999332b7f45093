#include "specquad/subdivide/refine_and_untangle.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace specquad::subdivide {
namespace {

/// How much higher one order's worst scaled Jacobian must be to win on it alone.
constexpr double kWorstMargin = 0.01;

RefinedMesh refine(const ProjectionTarget& target, const quadmesh::QuadMesh& coarse,
                   const RefineOptions& o, bool untangle_between) {
  RefinedMesh r{coarse, {}, {}, {}, {}, 0.0, untangle_between};
  for (int level = 0; level < o.levels; ++level) {
    if (untangle_between) untangle(target, r.mesh, 0.3, o.max_sweeps);
    r.mesh = catmull_clark(r.mesh);
    r.projection_move = std::max(r.projection_move, project_onto_input(target, r.mesh));
  }
  r.untangled = untangle(target, r.mesh, 0.3, o.max_sweeps);
  if (o.balance_chords) {
    r.chords = balance_curve_chords(target, r.mesh, o.chord_quality);
  } else {
    r.chords.max_gap_before = r.chords.max_gap_after = max_curve_chord_gap(target, r.mesh);
  }
  if (o.align_curves) {
    r.alignment = align_curve_vertices(target, r.mesh, o.align_quality);
  } else {
    r.alignment.aligned_before = r.alignment.aligned_after = curve_alignment(target, r.mesh);
  }
  if (o.max_sweeps > 0) r.settled = untangle_with_curves_held(target, r.mesh, 0.3, o.max_sweeps);
  return r;
}

/// Whether quality a is clearly better than b (see refine_and_untangle).
bool better(const MeshQuality& a, const MeshQuality& b) {
  if (a.n_inverted != b.n_inverted) return a.n_inverted < b.n_inverted;
  if (std::abs(a.worst - b.worst) > kWorstMargin) return a.worst > b.worst;
  return a.p01 > b.p01;
}

}  // namespace

RefinedMesh refine_and_untangle(const ProjectionTarget& target, const quadmesh::QuadMesh& coarse,
                                const RefineOptions& o) {
  RefinedMesh at_end = refine(target, coarse, o, false);
  if (o.levels == 0 || o.max_sweeps == 0) return at_end;
  RefinedMesh between = refine(target, coarse, o, true);
  return better(mesh_quality(between.mesh), mesh_quality(at_end.mesh)) ? between : at_end;
}

}  // namespace specquad::subdivide
