#include <Eigen/Geometry>
#include "specquad/operators/build_operators.hpp"

namespace specquad::operators {

Eigen::MatrixXd vertex_frames(const Eigen::MatrixXd& V, const Eigen::MatrixXi& F,
                              const std::vector<VertexFan>& fans) {
  Eigen::MatrixXd normals = Eigen::MatrixXd::Zero(V.rows(), 3);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
    const Eigen::Vector3d n = (b - a).cross(c - a);  // twice the area times the unit normal
    for (int k = 0; k < 3; ++k) normals.row(F(f, k)) += n.transpose();
  }
  Eigen::MatrixXd frames = Eigen::MatrixXd::Zero(V.rows(), 9);
  for (Eigen::Index v = 0; v < V.rows(); ++v) {
    if (fans[v].ring.empty()) continue;
    Eigen::Vector3d n = normals.row(v);
    if (n.norm() > 0) n.normalize();
    Eigen::Vector3d d = V.row(fans[v].ring[0]) - V.row(v);
    Eigen::Vector3d eu = d - d.dot(n) * n;
    if (eu.norm() > 0) eu.normalize();
    const Eigen::Vector3d ev = n.cross(eu);
    frames.row(v) << eu.transpose(), ev.transpose(), n.transpose();
  }
  return frames;
}

}  // namespace specquad::operators
