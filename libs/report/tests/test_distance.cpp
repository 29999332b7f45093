#include <catch2/catch.hpp>
#include <cmath>

#include "grid_fixtures.hpp"
#include "specquad/report/hausdorff_distance.hpp"

using namespace specquad::report;

namespace {

DistanceFigures measure(const specquad::quadmesh::QuadMesh& m, const SurfaceReference& s) {
  Eigen::MatrixXd TV;
  Eigen::MatrixXi TF;
  face_fan_triangles(m.V, all_faces(m.Q, {}), TV, TF);
  return distance_figures(TriangleQuery(TV, TF), TriangleQuery(s.V, s.F),
                          mean_edge_length(s.V, s.F));
}

}  // namespace

TEST_CASE("a grid is at Hausdorff distance 0 from its own triangulation") {
  const auto m = test::grid_quad_mesh(6, 0.5);
  const DistanceFigures d = measure(m, test::grid_surface(6, 0.5));
  CHECK(d.hausdorff == Approx(0.0).margin(1e-12));
  CHECK(d.mean_distance == Approx(0.0).margin(1e-12));
  CHECK(d.diagonal == Approx(3.0 * std::sqrt(2.0)));
  CHECK(d.n_quad_samples > 0);
  CHECK(d.n_input_samples == 49 + 72);
}

TEST_CASE("a grid lifted off its plane by d is at Hausdorff distance d") {
  const double lift = 0.07;
  const auto m = test::grid_quad_mesh(6, 0.5, 0.0, lift);
  const DistanceFigures d = measure(m, test::grid_surface(6, 0.5));
  CHECK(d.hausdorff == Approx(lift));
  CHECK(d.hausdorff_quad_to_input == Approx(lift));
  CHECK(d.hausdorff_input_to_quad == Approx(lift));
  CHECK(d.mean_distance == Approx(lift));
  CHECK(d.hausdorff / d.diagonal == Approx(lift / (3.0 * std::sqrt(2.0))));
}

TEST_CASE("a quad mesh covering half the input sees the other half from the input side") {
  // Input: [0,3]^2; quads: [0,3] x [0,1.5]. The farthest input point is 1.5 from the quads.
  const auto s = test::grid_surface(6, 0.5);
  auto m = test::grid_quad_mesh(6, 0.5);
  m.Q = m.Q.topRows(18).eval();
  const DistanceFigures d = measure(m, s);
  CHECK(d.hausdorff_quad_to_input == Approx(0.0).margin(1e-12));
  CHECK(d.hausdorff_input_to_quad == Approx(1.5));
  // The farthest input sample is on the far side y = 3, and it is an input point.
  CHECK(d.farthest_input_sample.y() == Approx(3.0));
  CHECK(d.farthest_input_sample.z() == Approx(0.0).margin(1e-12));
  CHECK(d.farthest_input_sample.x() >= -1e-12);
  CHECK(d.farthest_input_sample.x() <= 3.0 + 1e-12);
}

TEST_CASE("the farthest quad-surface sample is where the quads leave the input") {
  // Quads: the grid with one interior vertex raised by 0.4; the input stays flat. The quad
  // surface's farthest sample is that vertex, at distance 0.4.
  const auto s = test::grid_surface(6, 0.5);
  auto m = test::grid_quad_mesh(6, 0.5);
  const int raised = 3 * 7 + 3;  // (1.5, 1.5)
  m.V(raised, 2) = 0.4;
  const DistanceFigures d = measure(m, s);
  CHECK(d.hausdorff_quad_to_input == Approx(0.4));
  CHECK(d.farthest_quad_sample.x() == Approx(1.5));
  CHECK(d.farthest_quad_sample.y() == Approx(1.5));
  CHECK(d.farthest_quad_sample.z() == Approx(0.4));
}
