#pragma once
// A small real problem for the vibration tests: the planar grid's operators (libs/operators) and a
// start function with a clear amplitude imbalance.

#include <cmath>

#include "specquad/operators/build_operators.hpp"
#include "specquad/testing/planar_grid.hpp"
#include "specquad/vibration/enhance_vibration.hpp"

namespace specquad::vibration::test_support {

/// Operators of an n x n jittered planar grid on [-1,1]^2, lambda = -k^2 with k = 2 pi, and
/// f0 = cos(k x) + 0.2 cos(k y) (vibrates mostly along x).
inline VibrationProblem grid_problem(int n, double jitter = 0.2) {
  const auto g = specquad::test::planar_grid(n, jitter);
  operators::OperatorInput in;
  in.V = g.V;
  in.F = g.F;
  in.r = Eigen::VectorXd::Ones(g.V.rows());
  specquad::test::grid_curves(g, in.curves.curve_edges, in.curves.corners);
  const auto ops = operators::build_operators(in, {});
  VibrationProblem p;
  p.L = ops.L;
  p.B = ops.constraints.B;
  p.C = ops.constraints.C;
  p.lambda = -4 * M_PI * M_PI;
  p.constraint_scale.resize(p.B.rows());
  for (Eigen::Index k = 0; k < p.B.rows(); ++k)
    p.constraint_scale(k) = ops.constraints.kind[k] == operators::ConstraintKind::NormalCurvature
                                ? 1.0
                                : 1.0 / std::sqrt(-p.lambda);
  p.Du = ops.stencils.Du;
  p.Dv = ops.stencils.Dv;
  p.Duu = ops.stencils.Duu;
  p.Duv = ops.stencils.Duv;
  p.Dvv = ops.stencils.Dvv;
  const double k = 2 * M_PI;
  p.f0.resize(g.V.rows());
  for (Eigen::Index v = 0; v < p.f0.size(); ++v)
    p.f0(v) = (std::cos(k * g.V(v, 0)) + 0.2 * std::cos(k * g.V(v, 1))) / (k * k);
  return p;
}

/// Whether vertex v of grid_problem(n)'s mesh is at least `margin` away from the boundary.
inline bool well_inside(const VibrationProblem& p, int n, int v, int margin) {
  const int i = v % (n + 1), j = v / (n + 1);
  (void)p;
  return i >= margin && j >= margin && i <= n - margin && j <= n - margin;
}

}  // namespace specquad::vibration::test_support
