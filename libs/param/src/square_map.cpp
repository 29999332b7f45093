#include "specquad/param/square_map.hpp"

namespace specquad::param {

Eigen::Vector2d square_corner(int k) {
  static const double u[4] = {0, 1, 1, 0}, v[4] = {0, 0, 1, 1};
  k = ((k % 4) + 4) % 4;
  return {u[k], v[k]};
}

namespace {

constexpr int kCos[4] = {1, 0, -1, 0}, kSin[4] = {0, 1, 0, -1};

/// R(turns) (u, v), exactly, in integers.
void rotate(int turns, int u, int v, int& ru, int& rv) {
  ru = kCos[turns] * u - kSin[turns] * v;
  rv = kSin[turns] * u + kCos[turns] * v;
}

SquareMap make_map(int turns, int u, int v) {
  SquareMap m;
  m.quarter_turns = turns;
  m.shift_u = static_cast<std::int16_t>(u);
  m.shift_v = static_cast<std::int16_t>(v);
  return m;
}

}  // namespace

Eigen::Matrix2d SquareMap::rotation() const {
  Eigen::Matrix2d r;
  r << kCos[quarter_turns], -kSin[quarter_turns], kSin[quarter_turns], kCos[quarter_turns];
  return r;
}

Eigen::Vector2d SquareMap::apply(const Eigen::Vector2d& p) const {
  return rotation() * p + shift();
}

SquareMap SquareMap::then(const SquareMap& next) const {
  int u = 0, v = 0;
  rotate(next.quarter_turns, shift_u, shift_v, u, v);
  return make_map((quarter_turns + next.quarter_turns) % 4, u + next.shift_u, v + next.shift_v);
}

SquareMap SquareMap::inverse() const {
  const int turns = (4 - quarter_turns) % 4;
  int u = 0, v = 0;
  rotate(turns, shift_u, shift_v, u, v);
  return make_map(turns, -u, -v);
}

SquareMap side_transition(int side_a, int side_b) {
  const int turns = ((side_b - side_a + 2) % 4 + 4) % 4;
  const Eigen::Vector2d a = square_corner(side_a), b = square_corner(side_b + 1);
  int u = 0, v = 0;
  rotate(turns, static_cast<int>(a(0)), static_cast<int>(a(1)), u, v);
  return make_map(turns, static_cast<int>(b(0)) - u, static_cast<int>(b(1)) - v);
}

}  // namespace specquad::param
