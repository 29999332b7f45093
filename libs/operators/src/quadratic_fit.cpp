#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "specquad/operators/derivative_stencils.hpp"

namespace specquad::operators {
namespace {

/// Exponent pairs (i, j) of the monomials u^i v^j of total degree <= d; the first six are
/// u^2, uv, v^2, u, v, 1 in the order of QuadraticTerm.
std::vector<std::pair<int, int>> monomials(int degree) {
  std::vector<std::pair<int, int>> m = {{2, 0}, {1, 1}, {0, 2}, {1, 0}, {0, 1}, {0, 0}};
  for (int t = 3; t <= degree; ++t)
    for (int i = t; i >= 0; --i) m.emplace_back(i, t - i);
  return m;
}

}  // namespace

QuadraticFit fit_quadratic(const LocalChart& chart) {
  return fit_polynomial(chart, 2);
}

QuadraticFit fit_polynomial(const LocalChart& chart, int degree) {
  const auto terms = monomials(degree);
  const auto p = static_cast<Eigen::Index>(terms.size());
  const Eigen::Index n = static_cast<Eigen::Index>(chart.uv.size());
  QuadraticFit fit;
  fit.condition = std::numeric_limits<double>::infinity();
  fit.coefficients.setZero(6, n);
  if (n < p) return fit;
  double radius = 0.0;
  for (const auto& q : chart.uv) radius = std::max(radius, q.norm());
  if (!(radius > 0)) return fit;
  Eigen::MatrixXd A(n, p);
  std::vector<double> pu(static_cast<std::size_t>(std::max(degree, 2)) + 1), pv(pu.size());
  for (Eigen::Index j = 0; j < n; ++j) {
    // Powers by repeated multiplication (std::pow was 6% of build-operators).
    pu[0] = pv[0] = 1.0;
    for (std::size_t e = 1; e < pu.size(); ++e) {
      pu[e] = pu[e - 1] * (chart.uv[j].x() / radius);
      pv[e] = pv[e - 1] * (chart.uv[j].y() / radius);
    }
    for (Eigen::Index k = 0; k < p; ++k) A(j, k) = pu[terms[k].first] * pv[terms[k].second];
  }
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(A);
  const Eigen::MatrixXd R = qr.matrixQR().topRows(p).triangularView<Eigen::Upper>();
  const double rmax = R.diagonal().cwiseAbs().maxCoeff();
  if (!(R.diagonal().cwiseAbs().minCoeff() > 1e-14 * rmax)) return fit;
  // Pseudo-inverse R^-1 Q^T (p x n); only the rows of the six quadratic terms are kept.
  const Eigen::MatrixXd Q = qr.householderQ() * Eigen::MatrixXd::Identity(n, p);
  const Eigen::MatrixXd pinv = R.triangularView<Eigen::Upper>().solve(Q.transpose());
  // Frobenius condition number ||A||_F ||A^+||_F: within a factor p of the 2-norm one, and cheap.
  fit.condition = A.norm() * pinv.norm();
  if (!std::isfinite(fit.condition)) {
    fit.condition = std::numeric_limits<double>::infinity();
    return fit;
  }
  // f~ = (a_uu u^2 + 2 a_uv uv + a_vv v^2)/2 + ...: a_uu is twice the u^2 coefficient; undo the
  // coordinate scaling.
  const double h2 = radius * radius;
  fit.coefficients.row(kUU) = 2.0 * pinv.row(0) / h2;
  fit.coefficients.row(kUV) = pinv.row(1) / h2;
  fit.coefficients.row(kVV) = 2.0 * pinv.row(2) / h2;
  fit.coefficients.row(kU) = pinv.row(3) / radius;
  fit.coefficients.row(kV) = pinv.row(4) / radius;
  fit.coefficients.row(kC) = pinv.row(5);
  return fit;
}

}  // namespace specquad::operators
