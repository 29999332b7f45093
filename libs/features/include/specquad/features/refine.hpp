#pragma once
// Refinement of the input triangulation where it is too coarse for the target quad size
// (paper section 3.3, end): edges longer than mu * pi / sqrt(-lambda * r) are split at their
// midpoint by longest-edge bisection. The surface is kept exactly (new vertices lie on old edges);
// curve edges split into two curve edges; r is interpolated linearly. Afterwards, edges between
// coplanar triangles are flipped to make flat regions Delaunay (delaunay_flips.hpp): the surface
// does not change, and the valence-4/8 pattern of bisection gives way to a near-regular one.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "specquad/features/feature_graph.hpp"

namespace specquad::features {

struct RefineOptions {
  double mu = 0.25;                       ///< --refine-mu
  std::int64_t max_vertices = 4'000'000;  ///< refuse (InvalidInput) rather than exhaust memory
};

struct RefineResult {
  Eigen::MatrixXd V;            ///< refined vertices; the first #V_old rows are the old ones
  Eigen::MatrixXi F;            ///< refined faces, orientation kept
  Eigen::VectorXd r;            ///< density at every vertex (old values kept, new interpolated)
  Eigen::MatrixXi curve_edges;  ///< refined curve edges (a < b), sorted
  std::vector<CurveKind> edge_kind;
  Eigen::MatrixXi
      parent_edge;  ///< #V x 2: the old-or-new edge each new vertex split; -1 -1 for old
  std::int64_t n_splits = 0;
  std::int64_t n_flips = 0;  ///< edges flipped after the bisection (0 if nothing was split)
};

/// The target edge length at density r: mu * pi / sqrt(-lambda * r).
double max_edge_length(double lambda, double r, double mu);

/// Splits every edge longer than max_edge_length(lambda, r_edge, mu), with r_edge the mean of its
/// endpoints' densities, longest first, until none is left. `features` provides the curve edges
/// to carry over. lambda < 0. Deterministic.
RefineResult refine_for_wavelength(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                                   const Eigen::VectorXd& r, const FeatureGraph& features,
                                   double lambda, const RefineOptions& options);

}  // namespace specquad::features
