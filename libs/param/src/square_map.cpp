#include "specquad/param/square_map.hpp"

#include <cmath>

namespace specquad::param {

Eigen::Vector2d square_corner(int k) {
  static const double u[4] = {0, 1, 1, 0}, v[4] = {0, 0, 1, 1};
  k = ((k % 4) + 4) % 4;
  return {u[k], v[k]};
}

Eigen::Matrix2d SquareMap::rotation() const {
  static const int c[4] = {1, 0, -1, 0}, s[4] = {0, 1, 0, -1};
  Eigen::Matrix2d r;
  r << c[quarter_turns], -s[quarter_turns], s[quarter_turns], c[quarter_turns];
  return r;
}

Eigen::Vector2d SquareMap::apply(const Eigen::Vector2d& p) const {
  return rotation() * p + shift;
}

SquareMap SquareMap::then(const SquareMap& next) const {
  return {(quarter_turns + next.quarter_turns) % 4, next.rotation() * shift + next.shift};
}

SquareMap SquareMap::inverse() const {
  SquareMap inv{(4 - quarter_turns) % 4, Eigen::Vector2d::Zero()};
  inv.shift = -(inv.rotation() * shift);
  return inv;
}

bool SquareMap::operator==(const SquareMap& o) const {
  return quarter_turns == o.quarter_turns && (shift - o.shift).cwiseAbs().maxCoeff() < 1e-12;
}

SquareMap side_transition(int side_a, int side_b) {
  SquareMap m{((side_b - side_a + 2) % 4 + 4) % 4, Eigen::Vector2d::Zero()};
  m.shift = square_corner(side_b + 1) - m.rotation() * square_corner(side_a);
  return m;
}

}  // namespace specquad::param
