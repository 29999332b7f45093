#include "specquad/msc/local_amplitude.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace specquad::msc {

Eigen::VectorXd relative_local_amplitude(const MeshComplex& c, const Eigen::VectorXd& f, int rings,
                                         double floor) {
  Eigen::VectorXd e = f.cwiseAbs();
  Eigen::VectorXd next = e;
  for (int r = 0; r < rings; ++r) {
    for (int k = 0; k < c.n_edges(); ++k) {
      const int a = c.topo.E(k, 0), b = c.topo.E(k, 1);
      next(a) = std::max(next(a), e(b));
      next(b) = std::max(next(b), e(a));
    }
    e = next;
  }
  const double top = e.size() ? e.maxCoeff() : 0.0;
  if (!(top > 0)) return Eigen::VectorXd::Ones(f.size());
  return (e / top).cwiseMax(floor).cwiseMin(1.0);
}

int wavelength_rings(const MeshComplex& c, const Eigen::MatrixXd& V, double lambda, int max_rings) {
  if (!(lambda < 0) || c.n_edges() == 0) return 1;
  double sum = 0.0;
  for (int k = 0; k < c.n_edges(); ++k)
    sum += (V.row(c.topo.E(k, 0)) - V.row(c.topo.E(k, 1))).norm();
  const double mean_edge = sum / c.n_edges();
  const double wavelength = 2.0 * std::numbers::pi / std::sqrt(-lambda);
  const int rings = static_cast<int>(std::ceil(wavelength / mean_edge));
  return std::clamp(rings, 1, max_rings);
}

}  // namespace specquad::msc
