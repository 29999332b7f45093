#pragma once
// Internal: the value of f on a cell of the complex, as persistence and the repairs compare them:
// a vertex its own value, an edge (saddle) the higher of its ends, a face the highest corner.
#include <algorithm>

#include <Eigen/Core>

#include "specquad/msc/discrete_gradient.hpp"

namespace specquad::msc::detail {

inline double edge_value(const MeshComplex& c, const Eigen::VectorXd& f, int e) {
  return std::max(f(c.topo.E(e, 0)), f(c.topo.E(e, 1)));
}

inline double face_value(const MeshComplex& c, const Eigen::VectorXd& f, int t) {
  return std::max({f(c.F(t, 0)), f(c.F(t, 1)), f(c.F(t, 2))});
}

}  // namespace specquad::msc::detail
