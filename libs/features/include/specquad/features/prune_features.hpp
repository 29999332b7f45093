#pragma once
// Feature curves too short for the element size. A quad mesh can follow a curve only with whole
// element edges: a sharp-edge curve shorter than one quad edge that ends inside the surface, or a
// whole group of feature edges shorter than that, cannot be followed, and in the Morse-Smale
// complex it leaves a minimum with a single arc, i.e. a cell that meets itself (docs/DESIGN.md,
// "Short features").

#include <array>
#include <vector>

#include <Eigen/Core>

#include "specquad/features/feature_graph.hpp"

namespace specquad::features {

struct PruneReport {
  int n_curves_removed = 0;     ///< dangling curves and short groups removed
  int n_edges_removed = 0;      ///< their edges
  double length_removed = 0.0;  ///< their total length, V's units
};

/// Removes, repeatedly until none is left, every feature curve (kind Feature) shorter than
/// `min_length` that ends at a free end (a vertex with one curve edge) or is closed (a loop
/// through at most one corner), and every connected group of feature curves that touches no
/// boundary and is shorter than `min_length` in total.
/// `min_length` is per vertex (#V, V's units: the local quad edge length times a factor), averaged
/// over a curve's vertices (and, length-weighted, over a group's curves). Curves
/// holding a user edge (`protected_edges`, vertex pairs) and boundary curves are never removed.
/// The curves are rebuilt with build_feature_graph (corner angle `corner_angle_deg`, never an
/// angle corner at `smooth_vertices`). Returns the new graph; `report` (optional) says what went
/// (and is reset).
FeatureGraph prune_short_features(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                                  const FeatureGraph& graph, const Eigen::VectorXd& min_length,
                                  const std::vector<std::array<int, 2>>& protected_edges,
                                  double corner_angle_deg, PruneReport* report = nullptr,
                                  const std::vector<int>& smooth_vertices = {});

/// Removes, one at a time (closest first) until none is left, every feature curve (kind Feature,
/// no protected edge) that runs closer than `separation` to other curves along its whole length:
/// every interior vertex and edge midpoint lies within `separation` (per vertex, #V, V's units) of
/// an edge of another curve. Such a curve doubles another at a distance the element size cannot
/// resolve (a crease one triangle from a boundary, a short bridge hugging the two curves it joins):
/// the strip between them would be one row of sliver quads (docs/DESIGN.md, "Close features").
/// One per round, so that of two feature curves shadowing each other one stays. Rebuilds and
/// reports as prune_short_features.
FeatureGraph prune_close_features(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                                  const FeatureGraph& graph, const Eigen::VectorXd& separation,
                                  const std::vector<std::array<int, 2>>& protected_edges,
                                  double corner_angle_deg, PruneReport* report = nullptr,
                                  const std::vector<int>& smooth_vertices = {});

/// Removes, one at a time until none is left, a feature curve bounding each region of the surface
/// enclosed by curves whose area is below its threshold: the regions are the faces joined across
/// edges that are not curve edges, a region's threshold is the area-weighted mean over its faces
/// of `min_area` (per vertex, #V, V's units squared, averaged over a face's corners), and of the
/// regions below it the one with the smallest ratio area / threshold goes first, losing its
/// shortest removable curve (kind Feature, no protected edge) that has another region on its
/// other side (ties by curve id). Such a region (a triangle or a sliver lens between noisy creases,
/// a fraction of one element's area) cannot hold a quad: the layout gives it one flat quad
/// (docs/DESIGN.md, "Small regions"). A region with no removable curve on its border stays.
/// Rebuilds and reports as prune_short_features.
FeatureGraph prune_small_regions(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                                 const FeatureGraph& graph, const Eigen::VectorXd& min_area,
                                 const std::vector<std::array<int, 2>>& protected_edges,
                                 double corner_angle_deg, PruneReport* report = nullptr,
                                 const std::vector<int>& smooth_vertices = {});

}  // namespace specquad::features
