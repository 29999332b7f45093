#pragma once
// First and second derivatives at each vertex as sparse linear combinations of vertex values,
// from least-squares quadratic fits on the vertex's local chart (paper eq. 9).

#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "specquad/operators/cotangent_laplacian.hpp"
#include "specquad/operators/local_chart.hpp"

namespace specquad::operators {

/// Coefficients of f~(u,v) = (a_uu u^2 + 2 a_uv uv + a_vv v^2)/2 + a_u u + a_v v + a_c as rows
/// over the chart's vertices: a_k = coefficients.row(k) . f(chart.vertices).
/// Row order: uu, uv, vv, u, v, c. Units: 1/length^2 for second, 1/length for first derivatives.
struct QuadraticFit {
  Eigen::Matrix<double, 6, Eigen::Dynamic> coefficients;
  /// Frobenius condition number ||A||_F ||A^+||_F of the scaled design matrix A (within a factor
  /// 6 of the 2-norm condition number; inf if rank < 6).
  double condition = 0.0;
};

enum QuadraticTerm { kUU = 0, kUV = 1, kVV = 2, kU = 3, kV = 4, kC = 5 };

/// The least-squares quadratic through the chart's points. Coordinates are scaled by the chart's
/// radius before the fit so the condition number does not depend on the mesh's units.
QuadraticFit fit_quadratic(const LocalChart& chart);

/// The same from a least-squares polynomial of total degree `degree` (>= 2): its first and second
/// derivatives at the centre, in the same rows. Still exact for quadratics; a quartic removes the
/// one-sided truncation error of the quadratic at boundary vertices.
QuadraticFit fit_polynomial(const LocalChart& chart, int degree);

/// Options of the stencil computation (build-operators flags).
struct StencilOptions {
  /// A fit whose scaled design matrix has a larger condition number is redone on one more ring.
  double max_condition = 1e4;  ///< --max-stencil-condition
  int max_rings = 4;           ///< never grow a neighbourhood beyond this many rings
  /// Degree of the fit at curve vertices (2 is the paper's quadratic; 4, the default, is exact
  /// for quartics and cuts the constraint rows' truncation error about tenfold). --curve-fit-degree
  int curve_fit_degree = 4;
  /// A curve vertex's neighbourhood grows by whole rings until it has this many points (for
  /// degree > 2). --curve-fit-points
  int curve_fit_points = 40;
  /// Wave-number-scaled radius c (dimensionless; 0 = off): a curve vertex's neighbourhood then
  /// takes a further ring only while that ring's radius R keeps k R <= c, k the vertex's local
  /// wave number (VertexRole::wave_number), between curve_fit_min_points and curve_fit_points.
  /// --curve-fit-radius
  double curve_fit_radius = 0.0;
  /// With curve_fit_radius > 0, a curve vertex's neighbourhood grows to at least this many points
  /// whatever its radius (a quartic has 15 coefficients).
  std::size_t curve_fit_min_points = 18;
  /// An interior vertex whose one-ring fit is not well conditioned takes at least this many
  /// points (itself, its one-ring, the nearest second-ring points), more until it is.
  std::size_t compact_fit_points = 8;
};

/// Stencils of every vertex, in that vertex's chart frame (rows = vertices).
struct DerivativeStencils {
  SparseMatrix Du, Dv, Duu, Duv, Dvv;  ///< each #V x #V
  std::vector<LocalChart> charts;      ///< the chart each vertex's fit used
  int n_enlarged = 0;                  ///< fits redone on a larger neighbourhood
  int n_ill_conditioned = 0;           ///< fits still above max_condition at max_rings
  double max_condition = 0.0;          ///< largest condition number of a fit that was kept
  /// Points in the curve vertices' neighbourhoods (all 0 without curve vertices).
  int curve_fit_points_min = 0, curve_fit_points_max = 0;
  double curve_fit_points_mean = 0.0;
};

/// Per vertex: whether it lies on a boundary/feature curve (two-ring neighbourhood, paper's
/// "diameter-2") and how its one-ring angles are scaled.
struct VertexRole {
  bool on_curve = false;
  AngleScaling scaling = AngleScaling::FullTurn;
  /// Local wave number k = sqrt(-lambda r) of the QE at this vertex (1/length; 0 = unknown, which
  /// never limits a neighbourhood's radius).
  double wave_number = 0.0;
};

/// Computes all stencils. V (#V x 3), F (#F x 3), fans from vertex_fans(V, F), roles (#V).
/// Throws SolverError naming the vertex if a fit is impossible even at max_rings (fewer than 6
/// points or rank < 6).
DerivativeStencils derivative_stencils(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                                       const std::vector<VertexFan>& fans,
                                       const std::vector<VertexRole>& roles,
                                       const StencilOptions& options);

}  // namespace specquad::operators
