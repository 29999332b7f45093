#include <Eigen/SVD>
#include <cmath>
#include <limits>

#include "specquad/operators/derivative_stencils.hpp"

namespace specquad::operators {

QuadraticFit fit_quadratic(const LocalChart& chart) {
  const Eigen::Index n = static_cast<Eigen::Index>(chart.uv.size());
  double radius = 0.0;
  for (const auto& p : chart.uv) radius = std::max(radius, p.norm());
  if (!(radius > 0)) radius = 1.0;
  Eigen::MatrixXd A(n, 6);
  for (Eigen::Index j = 0; j < n; ++j) {
    const double u = chart.uv[j].x() / radius, v = chart.uv[j].y() / radius;
    A.row(j) << 0.5 * u * u, u * v, 0.5 * v * v, u, v, 1.0;
  }
  QuadraticFit fit;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const auto& s = svd.singularValues();
  const double smin = n >= 6 ? s(5) : 0.0;
  fit.condition = smin > 0 ? s(0) / smin : std::numeric_limits<double>::infinity();
  if (!std::isfinite(fit.condition)) {
    fit.coefficients.setZero(6, n);
    return fit;
  }
  // Pseudo-inverse rows (6 x n), then undo the coordinate scaling.
  Eigen::MatrixXd pinv = svd.matrixV() * s.head(6).cwiseInverse().asDiagonal() *
                         svd.matrixU().leftCols(6).transpose();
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
