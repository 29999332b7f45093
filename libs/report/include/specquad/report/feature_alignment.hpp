#pragma once
// How much of the input's boundary and feature curves lies on quad edges (docs/QUALITY.md,
// "Feature alignment").

#include <Eigen/Core>

#include "specquad/report/polygon_mesh.hpp"
#include "specquad/report/surface_reference.hpp"

namespace specquad::report {

/// Aligned fractions of curve length (NaN where the input has no curve of that kind) and the
/// curve lengths (input units).
struct AlignmentFigures {
  double fraction = 0;           ///< all curves
  double fraction_boundary = 0;  ///< boundary curves
  double fraction_feature = 0;   ///< feature (interior crease) curves
  double length_boundary = 0;
  double length_feature = 0;
};

/// Samples every input curve edge at the midpoints of `samples_per_edge` equal pieces (each
/// standing for its piece's length); a sample is aligned if its distance to the nearest edge of
/// the quad mesh (V, edges) is at most `tolerance` times that edge's length.
AlignmentFigures feature_alignment(const Eigen::MatrixXd& V, const EdgeList& edges,
                                   const SurfaceReference& input, int samples_per_edge = 4,
                                   double tolerance = 0.01);

}  // namespace specquad::report
