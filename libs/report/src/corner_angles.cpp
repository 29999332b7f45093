#include <cmath>
#include <numbers>

#include "specquad/report/element_shape.hpp"

namespace specquad::report {

std::array<double, 4> corner_angles_deg(const QuadCorners& p) {
  const Eigen::Vector3d n = quad_normal(p);
  std::array<double, 4> angles{};
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d e1 = p[(i + 1) % 4] - p[i], e2 = p[(i + 3) % 4] - p[i];
    const Eigen::Vector3d c = e1.cross(e2);
    double a = std::atan2(c.norm(), e1.dot(e2)) * 180.0 / std::numbers::pi;
    if (n.dot(c) < 0) a = 360.0 - a;
    angles[i] = a;
  }
  return angles;
}

}  // namespace specquad::report
