#pragma once
// Isotropic remeshing of a poorly shaped triangulation (CGAL's isotropic_remeshing: edge splits,
// collapses, flips, tangential relaxation and projection onto the input surface), with the curves
// of a feature graph kept: curve edges may be split or collapsed along their curve but never
// flipped, curve vertices never move off their curve's polyline, and corners never move at all.
// Coarse CAD exports (STL) come as fans of long slivers; the QE's operators on such a mesh, even
// after bisection, give a wave with most of its amplitude in a few places (docs/DESIGN.md
// "Remeshing slivers").

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "specquad/features/feature_graph.hpp"

namespace specquad::features {

/// The fraction of the area of (V, F) in triangles whose smallest angle is below
/// `min_angle_deg` degrees; 0 for a mesh without area.
double sliver_area_fraction(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                            double min_angle_deg);

struct RemeshOptions {
  double target_edge_length = 0.0;        ///< in V's units; > 0
  int iterations = 5;                     ///< rounds of split, collapse, flip, relax, project
  std::int64_t max_vertices = 4'000'000;  ///< refuse (InvalidInput) rather than exhaust memory
};

struct RemeshResult {
  Eigen::MatrixXd V;            ///< remeshed vertices (on the input surface)
  Eigen::MatrixXi F;            ///< remeshed faces, orientation kept
  Eigen::VectorXd r;            ///< density: kept vertices keep theirs, others interpolated
  Eigen::VectorXi old_vertex;   ///< #V: the input vertex a vertex is, or -1 for a new one
  Eigen::MatrixXi curve_edges;  ///< the curves' edges on the new mesh (a < b), sorted
  std::vector<CurveKind> edge_kind;
  std::vector<int> corners;  ///< the input's corners, in the new numbering, ascending
};

/// Remeshes (V, F) towards edges of `options.target_edge_length` with the curves of `features`
/// kept (the corners and every vertex where curves do not simply pass through stay where they
/// are). r (#V) is carried over: copied at kept vertices, interpolated at the closest point of
/// the input surface elsewhere. Throws InvalidInput if the estimated vertex count passes
/// max_vertices. Deterministic.
RemeshResult remesh_isotropic(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                              const Eigen::VectorXd& r, const FeatureGraph& features,
                              const RemeshOptions& options);

}  // namespace specquad::features
