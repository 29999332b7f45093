#include "specquad/report/size_fidelity.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include "specquad/report/element_shape.hpp"

namespace specquad::report {
namespace {

/// Area of the fan of four triangles around the quad's centre.
double fan_area(const QuadCorners& p) {
  const Eigen::Vector3d c = 0.25 * (p[0] + p[1] + p[2] + p[3]);
  double area = 0;
  for (int k = 0; k < 4; ++k) area += 0.5 * (p[k] - c).cross(p[(k + 1) % 4] - c).norm();
  return area;
}

}  // namespace

SizeFigures size_fidelity(const Eigen::MatrixXd& V, const Eigen::MatrixXi& Q,
                          const SurfaceReference& input, const TriangleQuery& input_query) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (Q.rows() == 0) return SizeFigures{nan, nan, nan};
  std::vector<double> e;  // finite values only: a zero-area quad has no size
  e.reserve(Q.rows());
  int hint = -1;
  for (Eigen::Index q = 0; q < Q.rows(); ++q) {
    const QuadCorners p = quad_corners(V, Q, static_cast<int>(q));
    const SurfaceHit hit = input_query.closest(0.25 * (p[0] + p[1] + p[2] + p[3]), hint);
    hint = hit.face;
    double r = 0;
    for (int k = 0; k < 3; ++k) r += hit.bary[k] * input.r[input.F(hit.face, k)];
    // log2(sqrt(area) / (1 / sqrt(r))) = (log2(area) + log2(r)) / 2
    const double x = 0.5 * (std::log2(fan_area(p)) + std::log2(r));
    if (std::isfinite(x)) e.push_back(x);
  }
  if (e.empty()) return SizeFigures{nan, nan, nan};
  double c = 0;
  for (double x : e) c += x;
  c /= static_cast<double>(e.size());
  double sq = 0, max_abs = 0;
  for (double x : e) {
    sq += (x - c) * (x - c);
    max_abs = std::max(max_abs, std::abs(x - c));
  }
  return SizeFigures{std::sqrt(sq / static_cast<double>(e.size())), max_abs, std::exp2(c)};
}

}  // namespace specquad::report
