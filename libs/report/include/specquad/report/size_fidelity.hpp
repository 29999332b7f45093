#pragma once
// How closely quad sizes follow the density r (docs/QUALITY.md, "Size fidelity").

#include <Eigen/Core>

#include "specquad/report/surface_reference.hpp"
#include "specquad/spatial/closest_point.hpp"

namespace specquad::report {

using spatial::SurfaceHit;
using spatial::TriangleQuery;

/// Per quad e = log2(achieved / target) with achieved = sqrt(area) (area of the quad's centre
/// fan) and target = 1/sqrt(r), r interpolated at the closest input point to the quad's centre.
/// The global constant c = mean(e) is fitted out. NaN where there are no quads.
struct SizeFigures {
  double rms_log2_size_ratio = 0;      ///< sqrt(mean((e - c)^2)); 0 = sizes follow r exactly
  double max_abs_log2_size_ratio = 0;  ///< max |e - c|
  double size_constant = 0;            ///< 2^c: achieved = size_constant / sqrt(r), input units
};

/// The figures for the quads Q of V against `input`, whose closest-point query is `input_query`
/// (built on input.V, input.F).
SizeFigures size_fidelity(const Eigen::MatrixXd& V, const Eigen::MatrixXi& Q,
                          const SurfaceReference& input, const TriangleQuery& input_query);

}  // namespace specquad::report
