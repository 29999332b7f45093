#pragma once
// The boundary conditions of paper eqs. 6 and 10-11 as linear constraints B f = C: on every
// boundary and feature curve, df/dn = 0 and d2f/dn2 = 1, with n the curve's unit normal in the
// vertex's chart. At a corner (where curves meet or turn) the gradient vanishes and
// d2f/dn_k2 = 1 holds across every incident curve k, making the corner a minimum (DESIGN.md).

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "specquad/operators/derivative_stencils.hpp"

namespace specquad::operators {

/// What a constraint row states (constraint_kind.npy, uint8).
enum class ConstraintKind : std::uint8_t {
  NormalSlope = 0,      ///< df/dn = 0 at a curve vertex
  NormalCurvature = 1,  ///< d2f/dn2 = 1 at a curve vertex, or across one curve at a corner
  SlopeU = 2,           ///< df/du = 0 at a corner
  SlopeV = 3,           ///< df/dv = 0 at a corner
};

/// The curves as build-operators sees them (from the prep state).
struct CurveInput {
  Eigen::MatrixXi curve_edges;  ///< #C x 2 boundary and feature edges
  std::vector<int> corners;     ///< corner vertices
};

/// Options (build-operators flags).
struct ConstraintOptions {
  /// A row whose unit-normalised version lies within this distance of the span of the rows kept
  /// before it (in a reverse Cuthill-McKee order of the rows) is dropped. --dependence-tolerance
  double dependence_tolerance = 1e-4;
};

struct CurveConstraints {
  SparseMatrix B;                    ///< #B x #V
  Eigen::VectorXd C;                 ///< #B
  std::vector<int> vertex;           ///< #B: the vertex each row belongs to
  std::vector<ConstraintKind> kind;  ///< #B
  Eigen::MatrixXd normal;            ///< #B x 2: n in the vertex's chart (0,0 for SlopeU/V)
  int n_candidate_rows = 0;          ///< rows before dropping dependent ones
  int n_dropped = 0;                 ///< rows dropped as (nearly) linearly dependent
  int n_constrained_vertices = 0;
  int n_corners = 0;
};

/// Builds B and C from the stencils and drops (nearly) dependent rows.
/// Throws InvalidInput if a non-corner curve vertex does not have exactly two curve neighbours.
CurveConstraints curve_constraints(const DerivativeStencils& stencils, const CurveInput& curves,
                                   int n_vertices, const ConstraintOptions& options);

/// Indices of a maximal set of rows of B that are linearly independent up to `tolerance`,
/// ascending: Gram-Schmidt of the unit-normalised rows in reverse Cuthill-McKee order keeps a row
/// if its distance to the span of the rows kept before it exceeds `tolerance`. Empty rows are
/// dropped. Deterministic.
std::vector<int> independent_rows(const SparseMatrix& B, double tolerance);

}  // namespace specquad::operators
