#include <catch2/catch.hpp>

#include "specquad/core/errors.hpp"
#include "specquad/quadmesh/quad_mesh.hpp"
#include "specquad/testing/testing.hpp"

using namespace specquad;

namespace {
quadmesh::QuadMesh two_quads() {
  quadmesh::QuadMesh m;
  m.V.resize(6, 3);
  m.V << 0, 0, 0, 1, 0, 0, 2, 0, 0, 0, 1, 0, 1, 1, 0, 2, 1, 0;
  m.Q.resize(2, 4);
  m.Q << 0, 1, 4, 3, 1, 2, 5, 4;
  m.curve_edges.resize(2, 2);
  m.curve_edges << 0, 1, 1, 2;
  m.curve_edge_curve.resize(2);
  m.curve_edge_curve << 0, 0;
  m.curve_kind = {quadmesh::CurveKind::Boundary};
  m.corners.resize(2);
  m.corners << 0, 2;
  m.vertex_curve = Eigen::VectorXi::Constant(6, -1);
  m.vertex_curve.head(3).setZero();
  return m;
}
}  // namespace

TEST_CASE("quad mesh arrays round-trip through a state", "[quadmesh]") {
  testing::ScratchDir dir("quadmesh");
  const quadmesh::QuadMesh m = two_quads();
  {
    store::StateWriter w(dir.path() / "quad", "subdivide");
    quadmesh::write_quad_arrays(m, w);
    w.commit();
  }
  const store::StateReader r(dir.path() / "quad");
  const quadmesh::QuadMesh back = quadmesh::read_quad_arrays(r);
  CHECK(back.V == m.V);
  CHECK(back.Q == m.Q);
  CHECK(back.curve_edges == m.curve_edges);
  CHECK(back.curve_edge_curve == m.curve_edge_curve);
  CHECK(back.curve_kind == m.curve_kind);
  CHECK(back.corners == m.corners);
  CHECK(back.vertex_curve == m.vertex_curve);
}

TEST_CASE("quad mesh validation names the broken array", "[quadmesh]") {
  quadmesh::QuadMesh m = two_quads();
  m.Q(1, 2) = 6;
  CHECK_THROWS_WITH(quadmesh::validate(m), Catch::Contains("Q has an index"));
  m = two_quads();
  m.curve_edge_curve(0) = 1;
  CHECK_THROWS_WITH(quadmesh::validate(m), Catch::Contains("curve_edge_curve"));
}
