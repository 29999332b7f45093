#include <catch2/catch.hpp>
#include <string>

#include "grid_fixtures.hpp"
#include "specquad/core/errors.hpp"
#include "specquad/report/read_polygon_obj.hpp"
#include "specquad/report/snap_to_curves.hpp"
#include "specquad/testing/testing.hpp"

using namespace specquad::report;
using specquad::InvalidInput;
using specquad::testing::ScratchDir;
using specquad::testing::write_text;

namespace {

std::string error_of(const std::string& text) {
  ScratchDir dir("report-obj");
  write_text(dir / "m.obj", text);
  try {
    read_polygon_obj(dir / "m.obj");
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("an OBJ with quads, a triangle and a pentagon") {
  ScratchDir dir("report-obj");
  write_text(dir / "m.obj",
             "# test\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0 1.0\nvn 0 0 1\n"
             "o x\ng y\ns off\nf 1//1 2//1 3//1 4//1\nf 2/1 5 6 3\nf -1 -2 -3\n"
             "f 1 2 3 4 5\n");
  const PolygonObj m = read_polygon_obj(dir / "m.obj");
  CHECK(m.quads.V.rows() == 6);
  CHECK(m.quads.Q.rows() == 2);
  CHECK(m.quads.Q(1, 1) == 4);
  REQUIRE(m.non_quads.size() == 2);
  CHECK(m.non_quads[0] == std::vector<int>{5, 4, 3});
  CHECK(m.non_quads[1].size() == 5);
  CHECK(m.quads.vertex_curve.size() == 6);
}

TEST_CASE("bad OBJ files are rejected with file and line") {
  CHECK(error_of("").find("no faces") != std::string::npos);
  CHECK(
      error_of("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n").find("m.obj:4: vertex index out of range") !=
      std::string::npos);
  CHECK(error_of("v 0 0 x\n").find("m.obj:1: bad coordinate") != std::string::npos);
  CHECK(error_of("v 0 0 nan\n").find("m.obj:1: coordinate is NaN") != std::string::npos);
  CHECK(error_of("v 0 0 0\nv 1 0 0\nf 1 2\n").find("m.obj:3: face has fewer") != std::string::npos);
  CHECK(error_of("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 2\n").find("m.obj:4: face repeats") !=
        std::string::npos);
  CHECK(error_of("v 0 0 0\nf 0 1 1\n").find("m.obj:2: bad vertex index") != std::string::npos);
}

TEST_CASE("corners snap to the nearest mesh vertex") {
  Eigen::MatrixXd V(3, 3), in(2, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  in << 0.9, 0.1, 0, 0.1, 0.05, 0;
  Eigen::VectorXi corners(2);
  corners << 0, 1;
  const Eigen::VectorXi s = snap_corners(V, in, corners);
  REQUIRE(s.size() == 2);
  CHECK(s[0] == 0);
  CHECK(s[1] == 1);
}

TEST_CASE("quad vertices on an input curve take its id") {
  const auto s = test::grid_surface(4, 1.0);
  auto m = test::grid_quad_mesh(4, 1.0);
  m.V(test::grid_index(4, 2, 0), 1) = 0.001;  // within 1% of the mean edge (1): still on curve 0
  m.V(test::grid_index(4, 2, 4), 1) = 3.9;    // 0.1 off curve 2
  const Eigen::VectorXi c = snap_curve_vertices(m.V, mesh_edges(all_faces(m.Q, {})), s);
  CHECK(c[test::grid_index(4, 2, 0)] == 0);
  CHECK(c[test::grid_index(4, 2, 4)] == -1);
  CHECK(c[test::grid_index(4, 1, 1)] == -1);
  CHECK(c[test::grid_index(4, 4, 2)] == 1);
}
