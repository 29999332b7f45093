#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "specquad/param/cell_parameterisation.hpp"

namespace specquad::param {

Eigen::MatrixXd harmonic_weights(const BarycentricSubdivision& bs, double min_weight) {
  Eigen::MatrixXd w(bs.n_triangles(), 3);
#pragma omp parallel for schedule(static)
  for (int s = 0; s < bs.n_triangles(); ++s)
    for (int i = 0; i < 3; ++i) {
      // Edge i joins corners i and i+1; the angle opposite it sits at corner i+2.
      const Eigen::Vector3d o = bs.X.row(bs.T(s, (i + 2) % 3));
      const Eigen::Vector3d a = Eigen::Vector3d(bs.X.row(bs.T(s, i))) - o;
      const Eigen::Vector3d b = Eigen::Vector3d(bs.X.row(bs.T(s, (i + 1) % 3))) - o;
      const double cross = a.cross(b).norm();
      const double cot = cross > 0 ? a.dot(b) / cross : 0.0;
      w(s, i) = std::max(0.5 * cot, min_weight);
    }
  return w;
}

}  // namespace specquad::param
