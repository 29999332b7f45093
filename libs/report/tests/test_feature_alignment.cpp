#include <catch2/catch.hpp>

#include "grid_fixtures.hpp"
#include "specquad/report/feature_alignment.hpp"

using namespace specquad::report;

TEST_CASE("a grid's boundary lies on its quad edges") {
  const auto m = test::grid_quad_mesh(5, 0.4);
  const auto a = feature_alignment(m.V, mesh_edges(all_faces(m.Q, {})), test::grid_surface(5, 0.4));
  CHECK(a.fraction == Approx(1.0));
  CHECK(a.fraction_boundary == Approx(1.0));
  CHECK(std::isnan(a.fraction_feature));
  CHECK(a.length_boundary == Approx(8.0));
  CHECK(a.length_feature == 0.0);
}

TEST_CASE("curves away from the quad edges are not aligned and a feature curve is counted apart") {
  // Quads: the grid lifted by 0.1 (edge length 1): no curve sample is within 0.01.
  const auto lifted = test::grid_quad_mesh(3, 1.0, 0.0, 0.1);
  auto s = test::grid_surface(3, 1.0);
  CHECK(feature_alignment(lifted.V, mesh_edges(all_faces(lifted.Q, {})), s).fraction == 0.0);
  // A feature curve along the grid line y = 1 (on quad edges) and one along the diagonal of the
  // first square (not on quad edges except at its ends).
  s.curve_kind.push_back(specquad::quadmesh::CurveKind::Feature);
  const int n = 3;
  Eigen::MatrixXi extra(4, 2);
  extra << test::grid_index(n, 0, 1), test::grid_index(n, 1, 1), test::grid_index(n, 1, 1),
      test::grid_index(n, 2, 1), test::grid_index(n, 2, 1), test::grid_index(n, 3, 1),
      test::grid_index(n, 0, 0), test::grid_index(n, 1, 1);
  s.curve_edges.conservativeResize(s.curve_edges.rows() + 4, 2);
  s.curve_edges.bottomRows(4) = extra;
  s.curve_edge_curve.conservativeResize(s.curve_edge_curve.size() + 4);
  s.curve_edge_curve.tail(4).setConstant(4);
  const auto m = test::grid_quad_mesh(3, 1.0);
  const auto a = feature_alignment(m.V, mesh_edges(all_faces(m.Q, {})), s, 4);
  CHECK(a.fraction_boundary == Approx(1.0));
  CHECK(a.length_feature == Approx(3.0 + std::sqrt(2.0)));
  CHECK(a.fraction_feature == Approx(3.0 / (3.0 + std::sqrt(2.0))));
  CHECK(a.fraction == Approx(15.0 / (15.0 + std::sqrt(2.0))));
}
