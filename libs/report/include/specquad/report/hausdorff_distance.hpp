#pragma once
// Two-sided distance between a quad mesh and the input surface (docs/QUALITY.md, "Distance").

#include <Eigen/Core>

#include "specquad/report/polygon_mesh.hpp"
#include "specquad/spatial/closest_point.hpp"

namespace specquad::report {

using spatial::SurfaceHit;
using spatial::TriangleQuery;

/// The quad mesh's surface as triangles: every face (quad or polygon) as the fan of triangles
/// (p_i, p_{i+1}, c) around its centre c (the mean of its corners; for a quad the centre of its
/// bilinear patch). Returns the vertices (V then one centre per face) and the triangles.
void face_fan_triangles(const Eigen::MatrixXd& V, const Polygons& faces, Eigen::MatrixXd& TV,
                        Eigen::MatrixXi& TF);

/// Distance figures, in the units of V and as fractions of the input's bounding-box diagonal.
struct DistanceFigures {
  double diagonal = 0;                 ///< input bounding-box diagonal, input units
  double hausdorff = 0;                ///< max of the two one-sided distances, input units
  double hausdorff_quad_to_input = 0;  ///< max over quad-surface samples of the distance
  double hausdorff_input_to_quad = 0;  ///< max over input samples of the distance
  double mean_distance = 0;            ///< mean of the two area-weighted mean distances
  /// Where the two maxima are: the quad-surface sample farthest from the input, and the input
  /// sample farthest from the quads (the first in sampling order among equals), input units.
  Eigen::Vector3d farthest_quad_sample = Eigen::Vector3d::Zero();
  Eigen::Vector3d farthest_input_sample = Eigen::Vector3d::Zero();
  double sample_spacing = 0;  ///< target spacing of quad-surface samples, input units
  long n_quad_samples = 0;
  long n_input_samples = 0;
};

/// Samples the quad surface (TV, TF) -- each triangle on a barycentric grid of m x m
/// sub-triangles, m = clamp(ceil(longest edge / spacing), 1, 32) -- and the input (vertices and
/// triangle centroids), and measures each sample's distance to the other surface.
/// `spacing` is the sample spacing (input units; quality_report uses the input's mean edge length).
DistanceFigures distance_figures(const TriangleQuery& quad_surface, const TriangleQuery& input,
                                 double spacing);

}  // namespace specquad::report
