#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "specquad/report/element_shape.hpp"

namespace specquad::report {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Nearest-rank percentile: the ceil(fraction * n)-th smallest value (at least the first).
double percentile(std::vector<double> values, double fraction) {
  if (values.empty()) return kNaN;
  std::sort(values.begin(), values.end());
  const auto rank = static_cast<std::size_t>(std::ceil(fraction * values.size()));
  return values[std::clamp<std::size_t>(rank, 1, values.size()) - 1];
}

void add_jacobian_figures(const std::vector<double>& sj, ShapeFigures& out) {
  const double n = static_cast<double>(sj.size());
  out.min_scaled_jacobian = *std::min_element(sj.begin(), sj.end());
  out.p01_scaled_jacobian = percentile(sj, 0.01);
  double sum = 0;
  int below = 0;
  for (double s : sj) {
    sum += s;
    below += s < 0.5;
    out.n_inverted += s <= 0;
  }
  out.mean_scaled_jacobian = sum / n;
  out.fraction_scaled_jacobian_below_half = below / n;
  out.fraction_inverted = out.n_inverted / n;
}

/// The `count` quads of lowest scaled Jacobian, lowest first (ties by index).
std::vector<WorstQuad> worst_quads(const Eigen::MatrixXd& V, const Eigen::MatrixXi& Q,
                                   const std::vector<double>& sj, int count) {
  std::vector<int> order(sj.size());
  for (std::size_t q = 0; q < order.size(); ++q) order[q] = static_cast<int>(q);
  const auto listed = std::min<std::size_t>(static_cast<std::size_t>(count), order.size());
  std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(listed), order.end(),
                    [&](int a, int b) { return sj[a] != sj[b] ? sj[a] < sj[b] : a < b; });
  std::vector<WorstQuad> out;
  for (std::size_t k = 0; k < listed; ++k) {
    const int q = order[k];
    const QuadCorners p = quad_corners(V, Q, q);
    out.push_back({q, sj[q], (p[0] + p[1] + p[2] + p[3]) / 4.0});
  }
  return out;
}

}  // namespace

ShapeFigures shape_figures(const Eigen::MatrixXd& V, const Eigen::MatrixXi& Q) {
  ShapeFigures out;
  const int nq = static_cast<int>(Q.rows());
  if (nq == 0) {
    out = ShapeFigures{kNaN, kNaN, kNaN, kNaN, 0, kNaN, kNaN, kNaN, kNaN, kNaN, kNaN};
    return out;
  }
  std::vector<double> sj(nq);
  double min_angle = 360, max_angle = 0, deviation = 0, max_aspect = 0, aspect_sum = 0;
  for (int q = 0; q < nq; ++q) {
    const QuadCorners p = quad_corners(V, Q, q);
    sj[q] = scaled_jacobian(p);
    for (double a : corner_angles_deg(p)) {
      min_angle = std::min(min_angle, a);
      max_angle = std::max(max_angle, a);
      deviation += std::abs(a - 90.0);
    }
    const double ar = aspect_ratio(p);
    max_aspect = std::max(max_aspect, ar);
    aspect_sum += ar;
  }
  add_jacobian_figures(sj, out);
  out.worst = worst_quads(V, Q, sj, kWorstQuadsListed);
  out.min_angle_deg = min_angle;
  out.max_angle_deg = max_angle;
  out.mean_angle_deviation_deg = deviation / (4.0 * nq);
  out.max_aspect_ratio = max_aspect;
  out.mean_aspect_ratio = aspect_sum / nq;
  return out;
}

}  // namespace specquad::report
