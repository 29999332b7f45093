#pragma once
// Step 1 of param-relax: every cell mapped onto the unit square on its own. Corners at its four
// nodes (corner k at square_corner(k)), each side by arc length along its arc, the interior by a
// discrete harmonic map with cotangent weights (clamped, see harmonic_weights).

#include <Eigen/Core>

#include "specquad/param/cell_patches.hpp"

namespace specquad::param {

/// Per small triangle, the weight of each edge in the Dirichlet energy: half the cotangent of
/// the angle opposite it, clamped below at `min_weight` so that no weight is negative (a
/// positive-weight harmonic map onto a convex polygon is a bijection, Tutte/Floater).
/// Returns 6 #F x 3; column i is edge i (from corner i to corner i+1).
Eigen::MatrixXd harmonic_weights(const BarycentricSubdivision& bs, double min_weight = 1e-4);

/// (u, v) of every small triangle's corners in its cell's square: 6 #F x 6, columns
/// u0 v0 u1 v1 u2 v2.
using CornerUV = Eigen::MatrixXd;

/// The independent per-cell maps (zero for invalid cells). Throws SolverError naming the cell if
/// a solve fails.
CornerUV cell_parameterisation(const BarycentricSubdivision& bs, const CellPatches& patches,
                               const Eigen::MatrixXd& weights);

}  // namespace specquad::param
