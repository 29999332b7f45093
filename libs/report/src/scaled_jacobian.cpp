#include "specquad/report/element_shape.hpp"

namespace specquad::report {

QuadCorners quad_corners(const Eigen::MatrixXd& V, const Eigen::MatrixXi& Q, int q) {
  QuadCorners p;
  for (int k = 0; k < 4; ++k) p[k] = V.row(Q(q, k)).transpose();
  return p;
}

Eigen::Vector3d quad_normal(const QuadCorners& p) {
  const Eigen::Vector3d n = (p[2] - p[0]).cross(p[3] - p[1]);
  const double len = n.norm();
  return len > 0 ? Eigen::Vector3d(n / len) : Eigen::Vector3d::Zero();
}

double corner_scaled_jacobian(const QuadCorners& p, int i) {
  const Eigen::Vector3d e1 = p[(i + 1) % 4] - p[i], e2 = p[(i + 3) % 4] - p[i];
  const double scale = e1.norm() * e2.norm();
  if (!(scale > 0)) return 0;
  return quad_normal(p).dot(e1.cross(e2)) / scale;
}

double scaled_jacobian(const QuadCorners& p) {
  double sj = corner_scaled_jacobian(p, 0);
  for (int i = 1; i < 4; ++i) sj = std::min(sj, corner_scaled_jacobian(p, i));
  return sj;
}

}  // namespace specquad::report
