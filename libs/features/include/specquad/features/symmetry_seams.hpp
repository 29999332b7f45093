#pragma once
// Seams that break a rotational symmetry. A region between the curves whose border is round and
// has no corner has nothing that breaks its rotational symmetry, and on a surface of revolution
// the constrained QE, the unique minimiser of a symmetric problem, is symmetric too: a radial or
// axial wave whose crests are rings, not points, and a layout of a handful of cells or of nodes
// with dozens of arcs (docs/DESIGN.md "Surfaces of revolution", "Round disks"). A feature curve
// across the region gives its border corners and the QE a pattern around it:
// - a tube (an annulus between two closed curves without corners: an open cylinder, a boss's side
//   wall) gets a seam along it, from one rim to the other;
// - a round disk (a disk bounded by one closed curve without corners: a circular plate, a dome)
//   gets a seam across it, from rim to rim.

#include <Eigen/Core>

#include "specquad/features/feature_graph.hpp"

namespace specquad::features {

/// The feature graph g of (V, F) with a seam added across every tube: a region (faces joined
/// across edges that are not curve edges) of Euler characteristic 0 whose border is exactly two
/// closed curves, neither with a corner. The seam is the shortest chain of the region's interior
/// edges from one rim to the other (Dijkstra on edge lengths, ties to the smaller vertex index),
/// through vertices on no curve; its ends become corners. The other curves and corners are kept
/// as they are (no angle corners are added). `n_seams`, if given, gets the number added.
/// Deterministic.
FeatureGraph add_tube_seams(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                            const FeatureGraph& g, int* n_seams = nullptr);

/// The feature graph g of (V, F) with a seam added across every round disk: a region of Euler
/// characteristic 1 whose border is exactly one closed curve without a corner. The seam runs from
/// the rim vertex farthest from the rim's centroid (a) to the rim vertex farthest from a (b),
/// both Euclidean in V's units, ties to the smaller index, through the interior vertex farthest
/// from the rim along the region's edges (c): the shortest chain of interior edges from a to c,
/// then from c to b off the first, through vertices on no curve (Dijkstra on edge lengths; the
/// shortest chain from a to b if that fails). A diameter of a circle, the major axis of an
/// ellipse, a meridian over a dome or a test tube (whose shortest chain from a to b would run
/// around the rim). a and b become corners. Otherwise as add_tube_seams.
FeatureGraph add_disk_seams(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                            const FeatureGraph& g, int* n_seams = nullptr);

}  // namespace specquad::features
