#pragma once
// Corners and curve vertices for a foreign quad mesh (an OBJ), which carries neither: found by
// proximity to the input's corners and curves.

#include <Eigen/Core>

#include "specquad/report/polygon_mesh.hpp"
#include "specquad/report/surface_reference.hpp"

namespace specquad::report {

/// The vertex of V nearest to each input corner (ascending, duplicates removed).
Eigen::VectorXi snap_corners(const Eigen::MatrixXd& V, const Eigen::MatrixXd& input_V,
                             const Eigen::VectorXi& input_corners);

/// Per vertex of V (#V): the curve id of the nearest input curve edge if that edge is within
/// `tolerance` times the mean length of `edges` (the quad mesh's edges), else -1.
Eigen::VectorXi snap_curve_vertices(const Eigen::MatrixXd& V, const EdgeList& edges,
                                    const SurfaceReference& input, double tolerance = 0.01);

}  // namespace specquad::report
