#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "specquad/prep/small_parts.hpp"

using namespace specquad;

namespace {

/// A unit square of two triangles (open) and, apart, a regular tetrahedron of edge 1 (closed).
void square_and_tetrahedron(Eigen::MatrixXd& V, Eigen::MatrixXi& F) {
  V.resize(8, 3);
  V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0,  //
      5, 0, 0, 6, 0, 0, 5.5, std::sqrt(3.0) / 2, 0, 5.5, std::sqrt(3.0) / 6, std::sqrt(2.0 / 3.0);
  F.resize(6, 3);
  F << 0, 1, 2, 0, 2, 3,  //
      4, 6, 5, 4, 5, 7, 5, 6, 7, 6, 4, 7;
}

}  // namespace

TEST_CASE("mesh_parts: each connected part with its area, closedness and quads") {
  Eigen::MatrixXd V;
  Eigen::MatrixXi F;
  square_and_tetrahedron(V, F);
  const double lambda = -10.0;
  Eigen::VectorXd r = Eigen::VectorXd::Ones(8);
  r.tail(4).setConstant(2.0);  // the tetrahedron at twice the density
  const std::vector<prep::MeshPart> parts = prep::mesh_parts(V, F, r, lambda);
  REQUIRE(parts.size() == 2);
  const double tet_area = std::sqrt(3.0);  // four triangles of sqrt(3)/4
  CHECK(parts[0].index == 0);
  CHECK(parts[0].n_faces == 2);
  CHECK(parts[0].n_vertices == 4);
  CHECK_FALSE(parts[0].closed);
  CHECK(parts[0].area_fraction == Approx(1.0 / (1.0 + tet_area)));
  CHECK(parts[0].quads == Approx(10.0 * 1.0 / (std::numbers::pi * std::numbers::pi)));
  CHECK(parts[0].vertices == std::vector<int>{0, 1, 2, 3});
  CHECK(parts[1].n_faces == 4);
  CHECK(parts[1].closed);
  CHECK(parts[1].area_fraction == Approx(tet_area / (1.0 + tet_area)));
  CHECK(parts[1].quads == Approx(10.0 * 2.0 * tet_area / (std::numbers::pi * std::numbers::pi)));
  CHECK(prep::fewest_quads(parts[0]) == 1.0);
  CHECK(prep::fewest_quads(parts[1]) == 6.0);
}

TEST_CASE("mesh_parts: one part for a connected mesh") {
  Eigen::MatrixXd V;
  Eigen::MatrixXi F;
  square_and_tetrahedron(V, F);
  const Eigen::MatrixXi square = F.topRows(2);
  const std::vector<prep::MeshPart> parts =
      prep::mesh_parts(V, square, Eigen::VectorXd::Ones(8), -1.0);
  REQUIRE(parts.size() == 1);
  CHECK(parts[0].area_fraction == Approx(1.0));
  CHECK(parts[0].n_vertices == 4);  // the tetrahedron's vertices are on no face
}
