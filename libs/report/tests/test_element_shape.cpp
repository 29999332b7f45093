#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "grid_fixtures.hpp"
#include "specquad/report/element_shape.hpp"

using namespace specquad::report;

TEST_CASE("a regular grid of squares has scaled Jacobian 1, right angles, aspect 1") {
  const auto m = test::grid_quad_mesh(5, 0.3);
  const ShapeFigures s = shape_figures(m.V, m.Q);
  CHECK(s.min_scaled_jacobian == Approx(1.0));
  CHECK(s.p01_scaled_jacobian == Approx(1.0));
  CHECK(s.mean_scaled_jacobian == Approx(1.0));
  CHECK(s.fraction_scaled_jacobian_below_half == 0.0);
  CHECK(s.n_inverted == 0);
  CHECK(s.min_angle_deg == Approx(90.0));
  CHECK(s.max_angle_deg == Approx(90.0));
  CHECK(s.mean_angle_deviation_deg == Approx(0.0).margin(1e-9));
  CHECK(s.max_aspect_ratio == Approx(1.0));
  CHECK(s.mean_aspect_ratio == Approx(1.0));
}

TEST_CASE("a sheared grid has scaled Jacobian cos(shear) and angles 90 -+ shear") {
  const double shear = 25.0 * std::numbers::pi / 180.0;
  const auto m = test::grid_quad_mesh(4, 1.0, shear);
  const ShapeFigures s = shape_figures(m.V, m.Q);
  CHECK(s.min_scaled_jacobian == Approx(std::cos(shear)));
  CHECK(s.mean_scaled_jacobian == Approx(std::cos(shear)));
  CHECK(s.min_angle_deg == Approx(65.0));
  CHECK(s.max_angle_deg == Approx(115.0));
  CHECK(s.mean_angle_deviation_deg == Approx(25.0));
  CHECK(s.max_aspect_ratio == Approx(1.0));
}

TEST_CASE(
    "a quad with a reflex corner is inverted and a rectangle's aspect ratio is its side ratio") {
  Eigen::MatrixXd V(8, 3);
  V << 0, 0, 0, 1, 0, 0, 0.2, 0.2, 0, 0, 1, 0,  // arrowhead: reflex corner at vertex 2
      2, 0, 0, 5, 0, 0, 5, 1, 0, 2, 1, 0;       // 3 x 1 rectangle
  Eigen::MatrixXi Q(2, 4);
  Q << 0, 1, 2, 3, 4, 5, 6, 7;
  CHECK(scaled_jacobian(quad_corners(V, Q, 0)) < 0);
  CHECK(scaled_jacobian(quad_corners(V, Q, 1)) == Approx(1.0));
  CHECK(aspect_ratio(quad_corners(V, Q, 1)) == Approx(3.0));
  const auto angles = corner_angles_deg(quad_corners(V, Q, 0));
  CHECK(angles[2] > 180.0);
  CHECK(angles[0] + angles[1] + angles[2] + angles[3] == Approx(360.0));
  const ShapeFigures s = shape_figures(V, Q);
  CHECK(s.n_inverted == 1);
  CHECK(s.fraction_inverted == Approx(0.5));
  CHECK(s.fraction_scaled_jacobian_below_half == Approx(0.5));
  CHECK(s.max_aspect_ratio == Approx(3.0));
  REQUIRE(s.worst.size() == 2);  // fewer quads than kWorstQuadsListed: all, worst first
  CHECK(s.worst[0].quad == 0);
  CHECK(s.worst[0].scaled_jacobian == s.min_scaled_jacobian);
  CHECK(s.worst[0].centroid.isApprox(Eigen::Vector3d(0.3, 0.3, 0)));
  CHECK(s.worst[1].quad == 1);
  CHECK(s.worst[1].centroid.isApprox(Eigen::Vector3d(3.5, 0.5, 0)));
}

TEST_CASE("the worst quads listed are the lowest scaled Jacobians, ties by index") {
  const double shear = 25.0 * std::numbers::pi / 180.0;
  auto m = test::grid_quad_mesh(5, 1.0, shear);  // 25 quads, all with SJ cos(25 deg)
  // Push one interior vertex so that the quads around it get worse, unequally.
  const int moved = 6 * 2 + 2;  // grid vertex (2, 2) of the 6 x 6 vertices
  m.V(moved, 0) += 0.35;
  const ShapeFigures s = shape_figures(m.V, m.Q);
  REQUIRE(static_cast<int>(s.worst.size()) == kWorstQuadsListed);
  CHECK(s.worst[0].scaled_jacobian == s.min_scaled_jacobian);
  for (std::size_t k = 1; k < s.worst.size(); ++k) {
    const WorstQuad &a = s.worst[k - 1], &b = s.worst[k];
    CHECK((a.scaled_jacobian < b.scaled_jacobian ||
           (a.scaled_jacobian == b.scaled_jacobian && a.quad < b.quad)));
  }
  // The worst quad has the moved vertex among its corners; every listed one is below the rest.
  const WorstQuad& w = s.worst[0];
  CHECK((m.Q.row(w.quad).array() == moved).any());
  int below = 0;
  for (int q = 0; q < m.Q.rows(); ++q)
    below += scaled_jacobian(quad_corners(m.V, m.Q, q)) < s.worst.back().scaled_jacobian;
  CHECK(below < kWorstQuadsListed);
}

TEST_CASE("a non-planar quad's normal is along its diagonals' cross product") {
  const QuadCorners p = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0.2),
                         Eigen::Vector3d(1, 1, 0), Eigen::Vector3d(0, 1, 0.2)};
  const Eigen::Vector3d n = quad_normal(p);
  CHECK(n.z() == Approx(1.0));
  const double sj = scaled_jacobian(p);
  CHECK(sj > 0.9);
  CHECK(sj < 1.0);
}
