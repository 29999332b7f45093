#include <catch2/catch.hpp>

#include <cmath>

#include "grid_problem.hpp"
#include "specquad/vibration/amplitude.hpp"

using namespace specquad::vibration;
using test_support::grid_problem;

TEST_CASE("merged stencils reproduce each stencil's product") {
  const VibrationProblem p = grid_problem(8);
  const StencilBlocks s = merge_stencils(p.Du, p.Dv, p.Duu, p.Duv, p.Dvv);
  const Eigen::Matrix<double, 5, Eigen::Dynamic> x = stencil_values(s, p.f0);
  const SparseMatrix* D[5] = {&p.Du, &p.Dv, &p.Duu, &p.Duv, &p.Dvv};
  for (int k = 0; k < 5; ++k) {
    const Eigen::VectorXd expected = *D[k] * p.f0;
    CHECK((x.row(k).transpose() - expected).norm() <= 1e-12 * (1 + expected.norm()));
  }
}

TEST_CASE("amplitudes of plane waves: A_u^2 + A_v^2 = A^2, and the ratio tells 1D from 2D") {
  const int n = 40;
  VibrationProblem p = grid_problem(n, 0.0);  // regular: second-order accurate fits
  const auto g = specquad::test::planar_grid(n, 0.0);
  const StencilBlocks s = merge_stencils(p.Du, p.Dv, p.Duu, p.Duv, p.Dvv);
  const double k = M_PI;  // k h = 0.16 on this grid
  p.lambda = -k * k;
  Eigen::VectorXd wave_x(g.V.rows()), wave_xy(g.V.rows());
  for (Eigen::Index v = 0; v < g.V.rows(); ++v) {
    // Phases chosen so no vertex sits where both waves' derivatives vanish together.
    wave_x(v) = 0.5 * std::cos(k * g.V(v, 0) + 0.3);
    wave_xy(v) = 0.5 * (std::cos(k * g.V(v, 0) + 0.3) + std::cos(k * g.V(v, 1) + 0.3));
  }
  const Eigen::Matrix<double, 5, Eigen::Dynamic> x = stencil_values(s, wave_x);
  const Eigen::Matrix2Xd q = squared_amplitudes(x, principal_frames(x), p.lambda);
  const Eigen::VectorXd ratio_x = amplitude_ratio(s, wave_x, p.lambda);
  const Eigen::VectorXd ratio_xy = amplitude_ratio(s, wave_xy, p.lambda);
  int checked = 0;
  double mean_ratio_xy = 0;
  for (int v = 0; v < g.V.rows(); ++v) {
    if (!test_support::well_inside(p, n, v, 2)) continue;
    ++checked;
    // One-ring quadratic fits of the wave: a few percent of truncation error.
    CHECK(q(0, v) + q(1, v) == Approx(0.25).epsilon(0.06));
    CHECK(ratio_x(v) < 0.15);
    mean_ratio_xy += ratio_xy(v);
  }
  mean_ratio_xy /= checked;
  CHECK(checked > 300);
  CHECK(mean_ratio_xy > 0.8);
}

TEST_CASE("the amplitude Jacobian matches central finite differences") {
  const VibrationProblem p = grid_problem(8);
  const StencilBlocks s = merge_stencils(p.Du, p.Dv, p.Duu, p.Duv, p.Dvv);
  Eigen::VectorXd f = p.f0;
  for (Eigen::Index v = 0; v < f.size(); ++v) f(v) += 0.01 * std::sin(3.7 * v + 1.1);
  const Eigen::Matrix2Xd frames = principal_frames(stencil_values(s, f));
  const double eps = 1e-6;
  const SparseMatrix J = amplitude_jacobian(s, f, frames, p.lambda, eps);
  const Eigen::MatrixXd Jd = Eigen::MatrixXd(J);
  const double h = 1e-6;
  double worst = 0.0, scale = Jd.cwiseAbs().maxCoeff();
  for (Eigen::Index j = 0; j < f.size(); j += 3) {
    Eigen::VectorXd fp = f, fm = f;
    fp(j) += h;
    fm(j) -= h;
    const Eigen::VectorXd fd = (amplitude_residual(s, fp, frames, p.lambda, eps) -
                                amplitude_residual(s, fm, frames, p.lambda, eps)) /
                               (2 * h);
    worst = std::max(worst, (fd - Jd.col(j)).cwiseAbs().maxCoeff());
  }
  INFO("max |J| = " << scale << ", worst difference " << worst);
  CHECK(scale > 1.0);
  CHECK(worst <= 1e-6 * scale);
}
