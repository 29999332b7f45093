#pragma once
// Seams across tubes. A region between the curves that is an annulus bounded by two closed
// curves without corners (an open cylinder, a boss's side wall between two circles) has nothing
// that breaks its rotational symmetry, and on a surface of revolution the constrained QE, the
// unique minimiser of a symmetric problem, is symmetric too: an axial wave whose crests are rings,
// a layout of a handful of cells (docs/DESIGN.md "Surfaces of revolution"). A feature curve along
// the tube, from one rim to the other, gives each rim a corner and the QE a pattern around it.

#include <Eigen/Core>

#include "specquad/features/feature_graph.hpp"

namespace specquad::features {

/// The feature graph g of (V, F) with a seam added across every tube: a region (faces joined
/// across edges that are not curve edges) of Euler characteristic 0 whose border is exactly two
/// closed curves, neither with a corner. The seam is the shortest chain of the region's interior
/// edges from one rim to the other (Dijkstra on edge lengths, ties to the smaller vertex index);
/// its ends become corners. The other curves and corners are kept as they are (no angle corners
/// are added). `n_seams`, if given, gets the number added. Deterministic.
FeatureGraph add_tube_seams(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                            const FeatureGraph& g, int* n_seams = nullptr);

}  // namespace specquad::features
