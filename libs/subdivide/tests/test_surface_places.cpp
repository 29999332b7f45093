#include <catch2/catch.hpp>

#include "grid_mesh.hpp"
#include "specquad/subdivide/surface_places.hpp"

using namespace specquad;

// The surface: grid_mesh.hpp's square [0, 3]^2 at z = 0, triangles 0-1-2 and 0-2-3 sharing the
// diagonal from (0, 0) to (3, 3).

TEST_CASE("surface places: faces and barycentric coordinates reproduce the vertices",
          "[subdivide]") {
  const subdivide::test::SquareTarget square;
  const spatial::TriangleQuery& s = square.surface;
  Eigen::MatrixXd V(3, 3);
  V << 2.4, 0.3, 0.0,  // in face 0
      0.3, 2.4, 0.0,   // in face 1
      0.9, 1.8, 0.25;  // above face 1
  const subdivide::SurfacePlaces p = subdivide::surface_places(s, V);
  CHECK(p.face(0) == 0);
  CHECK(p.face(1) == 1);
  CHECK(p.face(2) == 1);
  for (Eigen::Index v = 0; v < V.rows(); ++v) {
    CHECK(p.bary.row(v).sum() == Approx(1.0));
    CHECK(p.bary.row(v).minCoeff() >= 0.0);
    Eigen::Vector3d x = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) x += p.bary(v, k) * s.V().row(s.F()(p.face(v), k)).transpose();
    CHECK((x - Eigen::Vector3d(V(v, 0), V(v, 1), 0.0)).norm() < 1e-12);
  }
  CHECK(p.max_distance == Approx(0.25));
}

TEST_CASE("surface places: on a shared edge the lower face is kept, whatever the hint",
          "[subdivide]") {
  const subdivide::test::SquareTarget square;
  Eigen::MatrixXd V(1, 3);
  V << 1.5, 1.5, 0.0;  // on the diagonal, in both faces
  for (int hint : {0, 1}) {
    const subdivide::SurfacePlaces p =
        subdivide::surface_places(square.surface, V, Eigen::VectorXi::Constant(1, hint));
    CHECK(p.face(0) == 0);
    CHECK(p.max_distance == 0.0);
  }
}
