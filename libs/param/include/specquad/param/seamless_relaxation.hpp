#pragma once
// Step 2 of param-relax: the relaxation of nodes and arcs, as one global problem. The cells'
// squares are glued by their transition maps (square_map.hpp) into one seamless
// parameterisation of the whole surface, and its Dirichlet energy is minimised with the cell
// boundaries free: an arc may move (its points change cells), a regular node goes where the
// parameterisation puts its corner. Held fixed: corners, and every node around which the
// transitions do not close (a singular node); boundary and feature points keep the coordinate
// across their curve, so they slide along it. This is the fixed point of Dong et al. (2006)'s
// node/arc relaxation (move each node to the centre of its star's chart, retrace its arcs as
// straight lines, repeat), reached in one sparse solve: the energy of a seamless map does not
// depend on where the cuts between cells lie. docs/DESIGN.md, "param-relax".

#include <vector>

#include <Eigen/Core>

#include "specquad/param/cell_parameterisation.hpp"

namespace specquad::param {

struct RelaxationInput {
  const BarycentricSubdivision* bs = nullptr;
  const CellPatches* patches = nullptr;
  const Eigen::MatrixXd* weights = nullptr;  ///< harmonic_weights
  const CornerUV* initial = nullptr;         ///< cell_parameterisation
  std::vector<char> curve_edge;              ///< #E of the mesh: edge on a boundary/feature curve
  std::vector<int> fixed_points;             ///< subdivision points held where they are (corners)
};

struct RelaxationResult {
  CornerUV uv;  ///< per small triangle corner, in the frame of the triangle's (original) cell
  int n_points_fixed = 0;      ///< points held fixed (corners, singular nodes, conflicts)
  int n_singular_points = 0;   ///< points around which transitions do not close
  int n_points_on_curves = 0;  ///< points keeping one coordinate (sliding along a curve)
  int n_unknowns = 0;
  double energy_initial = 0.0;  ///< Dirichlet energy of the per-cell maps (dimensionless)
  double energy_final = 0.0;    ///< of the relaxed seamless map
  double solve_seconds = 0.0;
};

/// Solves the relaxation. Throws SolverError if the factorisation fails.
RelaxationResult seamless_relaxation(const RelaxationInput& in);

/// Dirichlet energy sum over small triangles' edges of w |uv_a - uv_b|^2 (same-cell corners).
double dirichlet_energy(const BarycentricSubdivision& bs, const Eigen::MatrixXd& weights,
                        const CornerUV& uv);

}  // namespace specquad::param
