#pragma once
// The build-operators stage as one call: L_r and its mass, local frames and charts, derivative
// stencils, and the curve constraints B f = C, from a prep state's mesh, density and curves.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "specquad/core/phase_timer.hpp"
#include "specquad/operators/cotangent_laplacian.hpp"
#include "specquad/operators/curve_constraints.hpp"
#include "specquad/operators/derivative_stencils.hpp"

namespace specquad::operators {

/// Options of build-operators; each field is a flag and a manifest parameter.
struct OperatorOptions {
  /// Lumped areas of L_r = diag(r A)^-1 W. --mass voronoi|barycentric. Voronoi by default: on
  /// the longest-edge-bisection meshes prep-features makes, the barycentric lumping of eq. 8 leaves
  /// a 31% pointwise residual on the exact square QE (Voronoi 7.7%; docs/DESIGN.md).
  MassLumping mass = MassLumping::Voronoi;
  StencilOptions stencil;
  ConstraintOptions constraints;
};

/// The prep state's arrays this stage uses (normalised coordinates).
struct OperatorInput {
  Eigen::MatrixXd V;  ///< #V x 3
  Eigen::MatrixXi F;  ///< #F x 3
  Eigen::VectorXd r;  ///< #V density, min 1
  CurveInput curves;
  /// The QE's lambda (< 0; 0 = unknown): sets the local wave numbers sqrt(-lambda r) that
  /// --curve-fit-radius scales the curve vertices' neighbourhoods by.
  double lambda = 0.0;
};

struct Operators {
  CotanLaplacian cot;             ///< W, vertex areas
  SparseMatrix L;                 ///< L_r (eq. 8), #V x #V
  Eigen::VectorXd mass;           ///< r_i A_i / 3, so L = diag(mass)^-1 W
  DerivativeStencils stencils;    ///< D_u ... D_vv and the charts
  Eigen::MatrixXd frames;         ///< #V x 9: e_u, e_v, normal (3D, normalised coordinates)
  Eigen::VectorXd angle_scale;    ///< #V: factor on the one-ring angles of each chart
  Eigen::VectorXi stencil_rings;  ///< #V: rings of the neighbourhood each fit used
  CurveConstraints constraints;   ///< B, C and what each row means
};

/// Builds every operator. Throws InvalidInput for inconsistent input sizes, SolverError where a
/// stencil cannot be fitted.
Operators build_operators(const OperatorInput& input, const OperatorOptions& options,
                          PhaseTimer* timer = nullptr);

/// Tangent frames: e_u along the chart's u axis (towards the first ring vertex), e_v = n x e_u,
/// n the area-weighted vertex normal. #V x 9 (row: e_u, e_v, n).
Eigen::MatrixXd vertex_frames(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                              const std::vector<VertexFan>& fans);

/// How each vertex's chart and stencil are set up, from its fan, the curves and the local wave
/// number sqrt(-lambda r) (r #V, the density).
std::vector<VertexRole> vertex_roles(const std::vector<VertexFan>& fans, const CurveInput& curves,
                                     double lambda, const Eigen::VectorXd& r);

}  // namespace specquad::operators
