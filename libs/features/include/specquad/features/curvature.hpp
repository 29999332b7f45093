#pragma once
// Surface curvature for the density: the largest principal curvature per vertex, smoothed over a
// length, and the density r = 1 + alpha * kappa that makes quads smaller where the surface bends
// (docs/DESIGN.md, "Curvature density"). A quad edge of length h spanning a bend of curvature
// kappa strays about h^2 kappa / 8 from the surface; with r proportional to kappa (h^2 ~ 1/r) that
// deviation is the same everywhere the curvature term dominates.

#include <Eigen/Core>

#include "specquad/features/feature_graph.hpp"

namespace specquad::features {

/// Largest absolute principal curvature |H| + sqrt(max(H^2 - K, 0)) at every vertex, in 1/(V's
/// units): H from the cotangent mean-curvature normal, K from the angle defect, both over the
/// mixed Voronoi vertex area. A unit sphere gives 1, a plane 0. Meaningless at boundary vertices
/// (callers give them no weight); vertices in no face get 0.
Eigen::VectorXd max_principal_curvature(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F);

/// Weighted average of `values` over a neighbourhood of radius about `sigma` (V's units): one
/// implicit heat step of time sigma^2 on the cotangent Laplacian (weights clamped at 0, so the
/// result stays between the extremes of the weighted values), applied to weight * value and to the
/// weight, and divided. `weights` >= 0 (#V); where no weight reaches, the result is 0.
Eigen::VectorXd weighted_heat_average(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                                      const Eigen::VectorXd& values, const Eigen::VectorXd& weights,
                                      double sigma);

/// r = 1 + alpha * kappa, kappa the largest principal curvature (V's units, normalised in the
/// pipeline) averaged over `sigma` by weighted_heat_average with weight 0 on the curves' vertices:
/// a crease or a boundary is followed exactly by quad edges, so the bend across it needs no small
/// elements.
Eigen::VectorXd curvature_density(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                                  const FeatureGraph& features, double alpha, double sigma);

}  // namespace specquad::features
