#include <catch2/catch.hpp>

#include <Eigen/LU>

#include "specquad/param/square_map.hpp"

using specquad::param::side_transition;
using specquad::param::square_corner;
using specquad::param::SquareMap;

TEST_CASE("square maps: a side transition takes the shared side onto itself, reversed") {
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b) {
      const SquareMap m = side_transition(a, b);
      // A's corner a goes to B's corner b + 1, A's corner a + 1 to B's corner b.
      CHECK((m.apply(square_corner(a)) - square_corner(b + 1)).norm() == 0.0);
      CHECK((m.apply(square_corner(a + 1)) - square_corner(b)).norm() == 0.0);
      // The map is rigid: a quarter-turn rotation.
      CHECK((m.rotation().transpose() * m.rotation() - Eigen::Matrix2d::Identity()).norm() == 0);
      CHECK(m.rotation().determinant() == 1.0);
    }
}

TEST_CASE("square maps: composition and inverse act like the affine maps they stand for") {
  const Eigen::Vector2d p(0.3, 0.7);
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b)
      for (int c = 0; c < 4; ++c) {
        const SquareMap m = side_transition(a, b), n = side_transition(b, c);
        CHECK((m.then(n).apply(p) - n.apply(m.apply(p))).norm() < 1e-15);
        CHECK((m.inverse().apply(m.apply(p)) - p).norm() < 1e-15);
        CHECK(m.then(m.inverse()) == SquareMap{});
        CHECK(m.inverse().then(m) == SquareMap{});
      }
  // Going back across the same side undoes the transition.
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b)
      CHECK(side_transition(a, b).then(side_transition(b, a)) == SquareMap{});
}

TEST_CASE("square maps: a walk of transitions keeps an integer shift") {
  SquareMap m;
  for (int k = 0; k < 40; ++k) m = m.then(side_transition(k % 4, (3 * k + 1) % 4));
  const Eigen::Vector2d image = m.apply(Eigen::Vector2d::Zero());
  CHECK(image(0) == static_cast<double>(m.shift_u));
  CHECK(image(1) == static_cast<double>(m.shift_v));
  CHECK(sizeof(SquareMap) == 8);
}
