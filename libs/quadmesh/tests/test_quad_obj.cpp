// OBJ export: header, counts, 1-based faces, coordinates that read back exactly.

#include <catch2/catch.hpp>

#include <cstdlib>

#include "grid_mesh.hpp"
#include "specquad/core/errors.hpp"
#include "specquad/quadmesh/quad_export.hpp"

using namespace specquad;
using namespace specquad::quadmesh::test;

TEST_CASE("obj of a grid: header, v and f lines, exact coordinates", "[quadmesh][export]") {
  const quadmesh::QuadMesh m = grid_mesh();
  const std::string obj = quadmesh::quad_obj(m);
  const auto lines = lines_of(obj);
  REQUIRE(lines.size() == 1 + 12 + 6);
  CHECK(lines[0] == "# specquad quad mesh: 12 vertices, 6 quads");
  for (int v = 0; v < 12; ++v) {
    const auto w = words_of(lines[1 + v]);
    REQUIRE(w.size() == 4);
    CHECK(w[0] == "v");
    for (int k = 0; k < 3; ++k) CHECK(std::strtod(w[1 + k].c_str(), nullptr) == m.V(v, k));
  }
  CHECK(lines[2] == "v 0.33333333333333331 0 0");
  CHECK(lines[13] == "f 1 2 6 5");
  CHECK(lines[18] == "f 7 8 12 11");
  CHECK(quadmesh::quad_obj(m) == obj);
}

TEST_CASE("obj refuses an invalid mesh", "[quadmesh][export]") {
  quadmesh::QuadMesh m = grid_mesh();
  m.Q(0, 0) = 12;
  CHECK_THROWS_AS(quadmesh::quad_obj(m), InvalidInput);
}

TEST_CASE("exporters refuse rows without columns", "[quadmesh][export]") {
  quadmesh::QuadMesh m = grid_mesh();
  m.Q.resize(6, 0);
  CHECK_THROWS_WITH(quadmesh::quad_ply(m), Catch::Contains("Q must have 4 columns"));
  m = grid_mesh();
  m.curve_edges.resize(10, 0);
  CHECK_THROWS_WITH(quadmesh::quad_msh(m), Catch::Contains("curve_edges must have 2 columns"));
  CHECK_THROWS_AS(quadmesh::quad_inp(m), InvalidInput);
}
