#include <Eigen/QR>
#include <cmath>
#include <limits>

#include "specquad/operators/derivative_stencils.hpp"

namespace specquad::operators {

QuadraticFit fit_quadratic(const LocalChart& chart) {
  const Eigen::Index n = static_cast<Eigen::Index>(chart.uv.size());
  QuadraticFit fit;
  fit.condition = std::numeric_limits<double>::infinity();
  fit.coefficients.setZero(6, n);
  if (n < 6) return fit;
  double radius = 0.0;
  for (const auto& p : chart.uv) radius = std::max(radius, p.norm());
  if (!(radius > 0)) return fit;
  Eigen::Matrix<double, Eigen::Dynamic, 6> A(n, 6);
  for (Eigen::Index j = 0; j < n; ++j) {
    const double u = chart.uv[j].x() / radius, v = chart.uv[j].y() / radius;
    A.row(j) << 0.5 * u * u, u * v, 0.5 * v * v, u, v, 1.0;
  }
  const Eigen::HouseholderQR<Eigen::Matrix<double, Eigen::Dynamic, 6>> qr(A);
  const Eigen::Matrix<double, 6, 6> R =
      qr.matrixQR().topRows<6>().triangularView<Eigen::Upper>();
  const double rmin = R.diagonal().cwiseAbs().minCoeff();
  if (!(rmin > 1e-14 * R.diagonal().cwiseAbs().maxCoeff())) return fit;
  // Pseudo-inverse R^-1 Q^T (6 x n), then undo the coordinate scaling.
  const Eigen::Matrix<double, Eigen::Dynamic, 6> Q =
      qr.householderQ() * Eigen::Matrix<double, Eigen::Dynamic, 6>::Identity(n, 6);
  Eigen::Matrix<double, 6, Eigen::Dynamic> pinv =
      R.triangularView<Eigen::Upper>().solve(Q.transpose());
  // Frobenius condition number ||A||_F ||A^+||_F: within a factor 6 of the 2-norm one, and cheap.
  fit.condition = A.norm() * pinv.norm();
  if (!std::isfinite(fit.condition)) {
    fit.condition = std::numeric_limits<double>::infinity();
    return fit;
  }
  const double h2 = radius * radius;
  pinv.row(kUU) /= h2;
  pinv.row(kUV) /= h2;
  pinv.row(kVV) /= h2;
  pinv.row(kU) /= radius;
  pinv.row(kV) /= radius;
  fit.coefficients = pinv;
  return fit;
}

}  // namespace specquad::operators
