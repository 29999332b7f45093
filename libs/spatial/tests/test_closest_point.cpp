#include <catch2/catch.hpp>

#include "specquad/spatial/closest_point.hpp"

using namespace specquad::spatial;

TEST_CASE("closest point on a triangle: face, edge and vertex regions") {
  const Eigen::Vector3d a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  Eigen::Vector3d w;
  CHECK((closest_point_on_triangle({0.2, 0.3, 5}, a, b, c, &w) - Eigen::Vector3d(0.2, 0.3, 0))
            .norm() < 1e-12);
  CHECK(w.sum() == Approx(1.0));
  CHECK((closest_point_on_triangle({0.5, -2, 1}, a, b, c) - Eigen::Vector3d(0.5, 0, 0)).norm() <
        1e-12);
  CHECK((closest_point_on_triangle({2, 2, 0}, a, b, c) - Eigen::Vector3d(0.5, 0.5, 0)).norm() <
        1e-12);
  CHECK((closest_point_on_triangle({-1, -1, 0}, a, b, c) - a).norm() < 1e-12);
  CHECK(squared_distance_to_segment({0.5, 1, 0}, a, b) == Approx(1.0));
}
