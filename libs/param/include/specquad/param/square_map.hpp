#pragma once
// Rigid maps between the unit-square frames of neighbouring cells: a rotation by a multiple of
// 90 degrees and a translation (the transition functions of a globally smooth
// parameterisation). Corner k of a cell's square is square_corner(k): (0,0), (1,0), (1,1),
// (0,1), counter-clockwise; side k runs from corner k to corner k+1.

#include <cstdint>

#include <Eigen/Core>

namespace specquad::param {

/// Corner k (0..3) of the unit square.
Eigen::Vector2d square_corner(int k);

/// p -> R(quarter_turns) p + shift. Every map between unit-square frames that side transitions
/// compose to has an integer shift, so it is stored as two small integers: param-relax keeps one
/// map per corner of the barycentric subdivision (five million on beetle), 8 bytes each instead
/// of 24.
struct SquareMap {
  std::int32_t quarter_turns = 0;  ///< 0..3, counter-clockwise
  std::int16_t shift_u = 0, shift_v = 0;

  /// The translation part.
  Eigen::Vector2d shift() const { return {shift_u, shift_v}; }
  /// The image of p.
  Eigen::Vector2d apply(const Eigen::Vector2d& p) const;
  /// The rotation as a matrix.
  Eigen::Matrix2d rotation() const;
  /// next after this: p -> next(this(p)).
  SquareMap then(const SquareMap& next) const;
  SquareMap inverse() const;
  bool operator==(const SquareMap& o) const = default;
};

/// The map from cell A's frame to cell B's when side `side_a` of A is side `side_b` of B (the
/// same arc, traversed the other way): A's corner side_a goes to B's corner side_b + 1.
SquareMap side_transition(int side_a, int side_b);

}  // namespace specquad::param
